#pragma once
// A small POMDP given by explicit tables (test oracle support): a Model for AbtSolver, and its
// exact finite-horizon Q-values by recursion over beliefs (value iteration on the belief tree).

#include <cstdint>
#include <vector>

#include "crossplan/core/rng.hpp"
#include "crossplan/pomdp/model.hpp"

namespace crossplan::pomdp::testing {

struct TabularPomdp {
  int states = 0;
  int actions = 0;
  int observations = 0;
  std::vector<std::vector<std::vector<double>>> transition;   // [a][s][s']
  std::vector<std::vector<std::vector<double>>> observation;  // [a][s'][o]
  std::vector<std::vector<double>> reward;                    // [s][a]
  std::vector<double> initial;                                // [s]

  // A random POMDP (dense tables, rewards in [0, 1)) drawn from `seed`.
  static TabularPomdp random(int states, int actions, int observations, std::uint64_t seed);
  // Tiger as tables (listen / open left / open right; hear left / hear right / nothing).
  static TabularPomdp tiger(double accuracy = 0.85);

  // Exact Q(b, a) with `horizon` actions (a first, then optimal), discount γ, leaf value 0.
  std::vector<double> exact_q(const std::vector<double>& belief, int horizon,
                              double discount) const;
  // The belief after (a, o) (Bayes); empty if P(o | b, a) = 0.
  std::vector<double> update(const std::vector<double>& belief, int a, int o) const;
};

// TabularPomdp as an AbtSolver Model.
class TabularModel {
 public:
  using State = int;
  using Observation = int;
  using ObservationKey = int;

  explicit TabularModel(const TabularPomdp& pomdp) : p_(pomdp) {}

  int num_actions() const { return p_.actions; }
  State sample_initial_state(core::Rng& rng) const { return draw(p_.initial, rng); }
  StepResult<State, Observation> step(const State& s, Action a, core::Rng& rng) const {
    const int next = draw(p_.transition[a][s], rng);
    const int o = draw(p_.observation[a][next], rng);
    return {next, o, p_.reward[s][a], false};
  }
  ObservationKey observation_key(Observation o) const { return o; }

 private:
  static int draw(const std::vector<double>& p, core::Rng& rng) {
    double u = rng.uniform();
    for (int i = 0; i + 1 < static_cast<int>(p.size()); ++i) {
      u -= p[i];
      if (u < 0.0) {
        return i;
      }
    }
    return static_cast<int>(p.size()) - 1;
  }

  const TabularPomdp& p_;
};

}  // namespace crossplan::pomdp::testing
