#pragma once
// What a POMDP must provide to be solved by AbtSolver (DESIGN.md § ABT). Value types only; the
// solver calls these through templates, never through virtual functions.
//
// [Essential]
//   using State = ...;            copyable value type
//   using Observation = ...;      what step() emits (may be continuous)
//   using ObservationKey = ...;   discrete key for branching; == and std::hash<ObservationKey>
//   int num_actions() const;      actions are 0 .. num_actions()-1
//   StepResult<State, Observation> step(const State&, Action, core::Rng&) const;
//   ObservationKey observation_key(const Observation&) const;
//   State sample_initial_state(core::Rng&) const;   one particle of the initial belief
// [Optional] (detected at compile time; the default in brackets)
//   bool is_legal(const State&, Action) const;       [every action is legal]
//                                                    should depend only on what the agent knows
//                                                    (equal for all particles of a belief); the
//                                                    solver's chosen action is one legal in every
//                                                    root particle when there is such a tried one
//   double heuristic_value(const State&, core::Rng&) const;
//                                                    [0] value estimate of a non-terminal leaf
//   std::optional<State> generate_particle(Action, const Observation&, core::Rng&) const;
//                                                    [none] a state consistent with a real
//                                                    observation, for replenishing a belief
//   double key_distance(const ObservationKey&, const ObservationKey&) const;
//                                                    [keys match only when equal] how far apart
//                                                    two keys are in the key's own units (>= 0,
//                                                    0 for equal keys, +infinity for keys that
//                                                    cannot stand for each other): approximate
//                                                    observation matching at advance()
//                                                    (SolverConfig::match_distance)

#include <concepts>
#include <cstddef>
#include <functional>
#include <optional>

#include "crossplan/core/rng.hpp"

namespace crossplan::pomdp {

using Action = int;

template <class State, class Observation>
struct StepResult {
  State next_state;
  Observation observation;
  double reward = 0.0;
  bool terminal = false;
};

template <class M>
concept Model = requires(const M& m, const typename M::State& s, Action a, core::Rng& rng,
                         const typename M::Observation& o, const typename M::ObservationKey& k) {
  requires std::copyable<typename M::State>;
  requires std::copyable<typename M::Observation>;
  requires std::equality_comparable<typename M::ObservationKey>;
  { std::hash<typename M::ObservationKey>{}(k) } -> std::convertible_to<std::size_t>;
  { m.num_actions() } -> std::convertible_to<int>;
  { m.step(s, a, rng) } -> std::same_as<StepResult<typename M::State, typename M::Observation>>;
  { m.observation_key(o) } -> std::same_as<typename M::ObservationKey>;
  { m.sample_initial_state(rng) } -> std::same_as<typename M::State>;
};

template <class M>
concept HasLegality = requires(const M& m, const typename M::State& s, Action a) {
  { m.is_legal(s, a) } -> std::convertible_to<bool>;
};

template <class M>
concept HasHeuristic = requires(const M& m, const typename M::State& s, core::Rng& rng) {
  { m.heuristic_value(s, rng) } -> std::convertible_to<double>;
};

template <class M>
concept HasParticleGenerator = requires(const M& m, Action a, const typename M::Observation& o,
                                        core::Rng& rng) {
  { m.generate_particle(a, o, rng) } -> std::same_as<std::optional<typename M::State>>;
};

template <class M>
concept HasKeyDistance = requires(const M& m, const typename M::ObservationKey& k) {
  { m.key_distance(k, k) } -> std::convertible_to<double>;
};

}  // namespace crossplan::pomdp
