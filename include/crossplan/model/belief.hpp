#pragma once
// The particle filter over the other vehicles' states (paper eq. 1; DESIGN.md § Data flow).
//
// n_par joint particles (IntersectionModel::State). Each tracked vehicle has its own weights: one
// update propagates every joint particle with the model's dynamics (the ego at its previous state
// with the acceleration it applied), then, per vehicle, multiplies its weights by the Gaussian
// likelihood of its measurement and resamples that vehicle's slot (systematic) when its effective
// sample size falls below ess_threshold * n_par. Per-vehicle weights keep one badly predicted
// vehicle from wiping out the others' estimates.
//   - A vehicle measured for the first time gets particles from its measurement: μ ~ P(i, μ),
//     p = ε_μ(position) + noise, v = measured speed + noise.
//   - Association (association.hpp): P(i, μ) is over the paths that pass the distance, heading
//     and lane gates; a measurement no path passes is not tracked. A particle whose path fails the
//     heading gate at its position, or the lane gate, gets weight 0, so no particle points against
//     its vehicle's measured heading by more than the gate (60° by default).
//   - Collapse: when every particle of a vehicle is implausible (best squared Mahalanobis
//     distance above collapse_mahalanobis2, or every one gated out) its slot is rebuilt from the
//     measurement; with rebuild_keeps_entry = 1 on the paths from the entry edges it was on
//     before (where the measurement fits one of them): a rebuilt vehicle keeps where it came from.
//   - Path floor: with path_floor > 0, a path the measurement fits now (it passes the
//     association's gates) keeps at least that probability, with particles drawn from the
//     measurement on it when it had less: one mispredicted step cannot make another path certain
//     (resampling dissolves a path below 1e-3), and the path's particles are where the car is,
//     not where its dynamics took them.
//   - Reaction to the ego: how another driver reacts to the ego (follows it, yields to it) is the
//     model's guess, and a driver who does not react as predicted is no evidence of its path.
//     With filter_ego_unaware_p = π > 0 each particle's prediction is the mixture (1 - π) ×
//     the model's + π × the same step with the ego left out (propagate_unaware_of_ego): the
//     weight is multiplied by the mixture's likelihood and the particle's next state drawn from
//     the component as it explains z. Otherwise a ring car that kept its speed while the ego crept
//     into its merge fitted only its exit before the merge (the model had it brake behind the ego
//     on every other path), P = 1 on that exit, and the ego merged ahead of it.
//   - A tracked vehicle that is not measured (or no longer selected) has left and is dropped.
//   - Intention on shared lanes: every particle keeps its μ (the paper's rule), so on lanes its
//     path shares with others (a kShare zone) the measurements weight the paths by how well
//     each predicts them: a car braking for a slow turn lane ahead raises P(turn) before the
//     split. Where the sharing paths predict the same dynamics (desired speeds equal within what
//     one measurement can resolve, tie_speed_mps) the update
//     keeps their odds (keep_tied_path_odds, before resampling, which dissolves paths of little
//     weight), so Monte Carlo noise cannot drift P(μ) to one branch. model.mix_shared_intentions =
//     1 restores the old rule: μ re-drawn ∝ q among those paths after every update, P at the prior
//     until the paths part.
//   - Resampling is within each μ (resample_slot): it keeps every path's particles and weight.
//     With ModelConfig::others_speed_factor_jitter_sd > 0 each further copy of a particle gets
//     its speed factor moved a little, so a vehicle's factors never all descend from one.
//   - Which vehicles (at most kMaxOthers): the vehicle directly ahead of the ego on its lanes
//     always; then by IntersectionModel::relevance (time until it reaches a conflict zone with the
//     ego's path, for its plausible paths), a tracked vehicle counting tracking_hysteresis_s
//     sooner than it is so the set stays stable. Vehicles of no relevance (driving away, queued
//     behind the ego) are not taken on; a tracked one that lost its relevance stays while a slot
//     is free, so that it leaves when a newcomer needs its slot (one tree reset, not two).
// The filter never holds NaN weights and never has an empty particle set.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "crossplan/core/rng.hpp"
#include "crossplan/model/intersection_model.hpp"
#include "crossplan/model/measurement.hpp"

namespace crossplan::model {

class Belief {
 public:
  // `model` is referenced: it must outlive the belief. num_particles >= 1 else core::Error.
  Belief(const IntersectionModel& model, int num_particles);

  // One filter step. ego_p_m / ego_v_mps: the ego's state now (arc length along the ego path,
  // speed); applied_accel_mps2: the acceleration the ego applied since the previous update
  // (ignored on the first). measurements: the other vehicles now (not the ego); Δt since the
  // previous update is the model's dt_s.
  void update(double ego_p_m, double ego_v_mps, double applied_accel_mps2,
              const std::vector<VehicleMeasurement>& measurements, core::Rng& rng);

  // Equally weighted joint states for the solver's root (ego included): the weighted particles
  // resampled deterministically (systematic, fixed offset) where weights are not uniform.
  std::vector<IntersectionModel::State> particles() const;

  // The latest measurements of the tracked vehicles as an Observation in slot order (what
  // AbtSolver::advance needs to find the matching child).
  const IntersectionModel::Observation& observation() const { return observation_; }

  // Posterior P(μ | z_1..k) per path of a tracked vehicle; core::Error if `id` is not tracked.
  std::vector<double> intention_probabilities(std::string_view id) const;
  // Tracked vehicle ids in slot order (slot k = State::others[k]).
  const std::vector<std::string>& tracked_ids() const { return ids_; }
  int num_particles() const { return num_particles_; }

  // What the last update did (for logs).
  struct UpdateStats {
    int added = 0;      // vehicles seen for the first time
    int dropped = 0;    // tracked vehicles no longer measured
    int ignored = 0;    // measurements no path passes, of no relevance, or beyond capacity
    int resampled = 0;  // vehicles whose slot was resampled
    int rebuilt = 0;    // vehicles whose weights collapsed
  };
  const UpdateStats& last_update() const { return stats_; }

 private:
  // Particles of one slot drawn from the measurement (μ ~ intention); uniform weights.
  void initialise_slot(int slot, const VehicleMeasurement& z,
                       const IntersectionModel::Association& association, core::Rng& rng);
  // Bayes update of one slot's weights (no resampling); false when they collapsed (the caller
  // rebuilds).
  bool weight_slot(int slot, const VehicleMeasurement& z, core::Rng& rng);
  // Squared Mahalanobis distance of one particle's vehicle to z; +inf when it fails the lane
  // gate (lane_mask_, set by weight_slot) or the heading gate, or is inactive.
  double distance2(const OtherVehicle& v, const VehicleMeasurement& z, const core::Vec2& direction,
                   double gate_cos) const;
  // The association a collapsed vehicle is rebuilt from: with rebuild_keeps_entry = 1 only its
  // paths from the entry edges of the paths it had mass on before (masses, per path), unless
  // none of those fits z.
  IntersectionModel::Association rebuild_association(
      const IntersectionModel::Association& association, const std::vector<double>& masses) const;
  // Systematic indices over one slot's weights with the particles ordered by path.
  void stratified_indices(int slot, const std::vector<double>& w, double offset,
                          std::vector<std::size_t>& indices) const;
  // Re-draws μ of every particle of a slot that is on lanes its path shares with others (all
  // shared paths are indistinguishable there; the draw is ∝ q, the first-sight prior).
  // ModelConfig::mix_shared_intentions = 1 only.
  void mix_shared_intentions(int slot, core::Rng& rng);
  // Total weight of a slot's particles per path (index = path).
  void path_masses(int slot, std::vector<double>& masses) const;
  // After a weight update: paths that share the lanes where the particles are and predict the
  // same dynamics there (equal others_v_des) get back their odds from before the update, since
  // the measurement is equally likely under each (only Monte Carlo noise told them apart, and
  // over many updates it would drift P(μ) to one branch). Their group's total is kept.
  void keep_tied_path_odds(int slot, const std::vector<double>& before);
  // Before resampling (ModelConfig::path_floor; nothing when 0): every path that z fits now
  // (association) and whose mass is below path_floor gets round(path_floor n_par) particles
  // drawn from z on it, together weighing path_floor, in place of the lightest particles; the
  // others' weights shrink in proportion.
  void keep_path_floor(int slot, const VehicleMeasurement& z,
                       const IntersectionModel::Association& association, core::Rng& rng);
  // One particle's vehicle drawn from z on `path` at its projection projected_m (the spread of
  // ModelConfig::init_*_std, the driver's speed factor drawn).
  void draw_from_measurement(OtherVehicle& v, int path, double projected_m,
                             const VehicleMeasurement& z, core::Rng& rng) const;
  // The largest difference of desired speeds (m/s) around v_des_mps that no one measurement can
  // resolve (tie_speed_mps in belief.cpp): the paths' splines through the same lanes put a slow
  // lane's start a few cm apart, so their v_des ramps before it differ by ~0.005 m/s, and an
  // exact comparison let Monte Carlo noise pick one branch there (generated roundabout3 net 2
  // seed 2: P = 1 on the exit at the ego's arm, 45 m before the ring).
  double tie_speed_mps(double v_des_mps) const;
  // Resampling of one slot's vehicle, within each of its paths (classes): when a class's
  // effective sample size fell below ess_threshold times its particle count, systematic within
  // every class, each keeping its total weight spread evenly over its particles (so resampling
  // never moves P(μ)); a class below 1e-3 gives its particles to the others ∝ their weight.
  // Every further copy of a particle gets its speed factor jittered
  // (ModelConfig::others_speed_factor_jitter_sd). Returns whether it resampled.
  bool resample_slot(int slot, double offset, core::Rng& rng);
  // A further copy's speed factor moved by N(0, others_speed_factor_jitter_sd²), clamped to the
  // prior's range; unchanged when either sd is 0.
  void jitter_speed_factor(OtherVehicle& v, core::Rng& rng) const;
  struct Candidate;
  // The measurements to track this step, in the order above (see "Which vehicles").
  std::vector<Candidate> select(const std::vector<VehicleMeasurement>& measurements, double ego_p_m,
                                double ego_v_mps);

  const IntersectionModel& model_;
  int num_particles_ = 0;
  std::vector<IntersectionModel::State> particles_;
  std::vector<std::vector<double>> weights_;  // [slot][particle], normalised
  std::vector<std::string> ids_;              // [slot]
  std::vector<double> scratch_;
  std::vector<std::size_t> indices_;
  mutable std::vector<std::size_t> order_;  // scratch of stratified_indices
  mutable std::vector<double> sorted_;      // scratch of stratified_indices
  std::vector<char> lane_mask_;
  std::vector<double> masses_before_;  // scratch of update: path masses before weighting
  std::vector<std::size_t> tie_root_;  // scratch of keep_tied_path_odds
  std::vector<OtherVehicle> scratch_vehicles_;
  // Per particle: the others' next states unaware of the ego (filter_ego_unaware_p > 0), in slot
  // order, and one slot's distances of them to its measurement (+inf where the same).
  std::vector<std::array<OtherVehicle, kMaxOthers>> unaware_;
  std::vector<double> unaware_d2_;
  std::vector<double> floor_masses_;  // scratch of keep_path_floor
  std::vector<int> floor_paths_;      // scratch of keep_path_floor
  IntersectionModel::Observation observation_;
  bool has_ego_ = false;
  double ego_p_m_ = 0.0;
  double ego_v_mps_ = 0.0;
  UpdateStats stats_;
};

}  // namespace crossplan::model
