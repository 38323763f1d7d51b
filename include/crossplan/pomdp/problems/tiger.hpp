#pragma once
// Tiger (Kaelbling, Littman & Cassandra 1998), a benchmark/test problem for AbtSolver; not part
// of the pomdp library proper (header-only, used by tests/pomdp and `crossplan bench-pomdp`).
//
// A tiger is behind the left or the right door. Listen: -1, hear the tiger's side with
// probability 0.85. Open a door: +10 if the tiger is behind the other one, -100 if behind it;
// then the problem restarts (tiger placed uniformly, an uninformative observation). Never
// terminal; γ = 0.95 is the usual discount.

#include <cstdint>
#include <vector>

#include "crossplan/core/rng.hpp"
#include "crossplan/pomdp/model.hpp"

namespace crossplan::pomdp::problems {

class Tiger {
 public:
  enum ActionId : Action { kListen = 0, kOpenLeft = 1, kOpenRight = 2 };
  enum Growl : int { kHearLeft = 0, kHearRight = 1, kNothing = 2 };

  struct State {
    bool tiger_left = true;
    bool operator==(const State&) const = default;
  };
  using Observation = int;     // Growl
  using ObservationKey = int;  // the same

  explicit Tiger(double accuracy = 0.85) : accuracy_(accuracy) {}

  int num_actions() const { return 3; }
  static constexpr double discount() { return 0.95; }
  double accuracy() const { return accuracy_; }

  State sample_initial_state(core::Rng& rng) const { return State{rng.bernoulli(0.5)}; }

  // No knowledge at the start: the uniform prior.
  std::vector<State> initial_belief(const State& /*truth*/, int n, core::Rng& rng) const {
    std::vector<State> out;
    for (int i = 0; i < n; ++i) {
      out.push_back(sample_initial_state(rng));
    }
    return out;
  }

  StepResult<State, Observation> step(const State& s, Action a, core::Rng& rng) const {
    if (a == kListen) {
      const bool correct = rng.bernoulli(accuracy_);
      const bool hear_left = correct ? s.tiger_left : !s.tiger_left;
      return {s, hear_left ? kHearLeft : kHearRight, -1.0, false};
    }
    const bool opened_tiger = (a == kOpenLeft) == s.tiger_left;
    return {sample_initial_state(rng), kNothing, opened_tiger ? -100.0 : 10.0, false};
  }

  ObservationKey observation_key(Observation o) const { return o; }

 private:
  double accuracy_;
};

}  // namespace crossplan::pomdp::problems
