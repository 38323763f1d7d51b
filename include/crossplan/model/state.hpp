#pragma once
// Value types of the intersection POMDP: state, observation and the observation's discrete key
// (DESIGN.md § The POMDP). Fixed capacity, no heap: the solver copies them in its hot loop.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace crossplan::model {

// At most this many other vehicles are part of a state. The Belief keeps the kMaxOthers
// measured vehicles nearest to the ego and ignores the rest while they are farther away.
inline constexpr int kMaxOthers = 8;

// One other vehicle: s_i = [p_i, v_i, μ_i] plus its box. p is the arc length of the box centre
// along path μ (PathSet index), v the longitudinal speed (>= 0).
struct OtherVehicle {
  double p_m = 0.0;
  double v_mps = 0.0;
  std::int32_t path = 0;
  float length_m = 5.0f;
  float width_m = 1.8f;
  // Its IDM's time headway τ (s): the driver's own (ModelConfig::others_tau_from_sumo); 0 =
  // ModelConfig::tau_s.
  float tau_s = 0.0f;
  // Its driver's factor on the lanes' speed limits (SUMO's speedFactor): its IDM's desired speed
  // is IntersectionModel::others_v_des(path, p, speed_factor): the lanes' limits times the factor,
  // the stop envelope before a minor link unscaled (ModelConfig::others_speed_factor_sd).
  float speed_factor = 1.0f;
  // Its comfortable deceleration (m/s², > 0) in the courtesy cost: the driver's own
  // (ModelConfig::others_decel_from_sumo); 0 = |ModelConfig::others_a_min_mps2|.
  float decel_mps2 = 0.0f;
  // false once the vehicle has driven past the end of its path: it has left the area and no
  // longer takes part in leads, crashes or observations.
  bool active = true;
  // Where it has priority over the ego (a merge or crossing the ego must yield at), its driver
  // ignores the ego: it does not follow it into the merge nor wait for it in the crossing, as
  // SUMO's drivers ignore a yielding foe not yet in their way (and replayed ones the ego
  // altogether); ahead on its own or shared lanes, or where the ego has priority, it reacts as
  // usual (ModelConfig::others_unaware_of_ego_p: drawn per particle at first sight).
  bool unaware_of_ego = false;
};

struct State {
  double ego_p_m = 0.0;         // arc length of the ego's box centre along the ego path
  double ego_v_mps = 0.0;       // ego speed (>= 0)
  std::int32_t num_others = 0;  // others[0 .. num_others) are used
  bool crashed = false;         // the ego's box overlapped another one (terminal)
  // Σ over the ego's followers of (their deceleration beyond the comfortable one)², (m/s²)², in
  // the step that led to this state (ModelConfig::r_courtesy; 0 in a belief's states).
  double courtesy_excess2 = 0.0;
  std::array<OtherVehicle, kMaxOthers> others{};
};

// What the ego observes of one other vehicle: z_i = [φ_μ(p), v ψ_μ(p), ψ_μ(p)] + ζ (world frame).
struct VehicleObservation {
  float x_m = 0.0f;
  float y_m = 0.0f;
  float vx_mps = 0.0f;
  float vy_mps = 0.0f;
  float hx = 1.0f;  // unit heading
  float hy = 0.0f;
  bool present = false;  // false: the vehicle has left the area (inactive)
};

// One observation: one entry per slot of State::others, in the same order.
struct Observation {
  std::int32_t num_others = 0;
  std::array<VehicleObservation, kMaxOthers> others{};
};

// Discrete key of an Observation: per slot a packed (grid x cell, grid y cell, speed bin); 0 for
// an absent vehicle. Equal observations in the same cells share a child in the tree.
struct ObservationKey {
  std::int32_t num_others = 0;
  std::array<std::uint32_t, kMaxOthers> cells{};
  bool operator==(const ObservationKey&) const = default;
};

}  // namespace crossplan::model

template <>
struct std::hash<crossplan::model::ObservationKey> {
  std::size_t operator()(const crossplan::model::ObservationKey& key) const noexcept {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL ^ static_cast<std::uint64_t>(key.num_others);
    for (int i = 0; i < key.num_others; ++i) {
      h ^= key.cells[static_cast<std::size_t>(i)] + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    }
    h ^= h >> 31;
    h *= 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 29;
    return static_cast<std::size_t>(h);
  }
};
