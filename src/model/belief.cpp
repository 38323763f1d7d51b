// Belief: the per-vehicle-weighted particle filter over the other vehicles (belief.hpp).
#include "crossplan/model/belief.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "crossplan/core/error.hpp"
#include "crossplan/model/association.hpp"

namespace crossplan::model {
namespace {

bool finite(const core::Vec2& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y());
}

bool usable(const VehicleMeasurement& z) {
  return finite(z.position_m) && finite(z.velocity_mps) && finite(z.heading) &&
         std::isfinite(z.length_m) && std::isfinite(z.width_m) && std::isfinite(z.tau_s) &&
         std::isfinite(z.decel_mps2);
}

// The time headway a vehicle's particles carry (OtherVehicle::tau_s; 0 = ModelConfig::tau_s).
float headway_of(const VehicleMeasurement& z, const ModelConfig& config) {
  return config.others_tau_from_sumo == 1 && z.tau_s > 0.0 ? static_cast<float>(z.tau_s) : 0.0f;
}

// The comfortable deceleration a vehicle's particles carry (OtherVehicle::decel_mps2; 0 =
// |ModelConfig::others_a_min_mps2|).
float decel_of(const VehicleMeasurement& z, const ModelConfig& config) {
  return config.others_decel_from_sumo == 1 && z.decel_mps2 > 0.0 ? static_cast<float>(z.decel_mps2)
                                                                  : 0.0f;
}

// Index drawn from a discrete distribution (weights summing to ~1) by inverse CDF.
std::size_t draw(const std::vector<double>& weights, double u) {
  double cumulative = 0.0;
  std::size_t last = 0;
  for (std::size_t j = 0; j < weights.size(); ++j) {
    if (weights[j] <= 0.0) {
      continue;
    }
    cumulative += weights[j];
    last = j;
    if (u < cumulative) {
      return j;
    }
  }
  return last;
}

// Systematic resampling: indices of the particles at the points (offset + k) / n of the
// weights' CDF, offset in [0, 1).
void systematic_indices(const std::vector<double>& weights, double offset,
                        std::vector<std::size_t>& indices) {
  const std::size_t n = weights.size();
  indices.resize(n);
  double cumulative = weights.empty() ? 0.0 : weights[0];
  std::size_t j = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double u = (offset + static_cast<double>(k)) / static_cast<double>(n);
    while (u >= cumulative && j + 1 < n) {
      ++j;
      cumulative += weights[j];
    }
    indices[k] = j;
  }
}

}  // namespace

namespace {

template <class C>
bool by_relevance(const C& a, const C& b) {
  return a.relevance_s < b.relevance_s ||
         (a.relevance_s == b.relevance_s && a.ego_distance_m < b.ego_distance_m);
}

}  // namespace

Belief::Belief(const IntersectionModel& model, int num_particles)
    : model_(model), num_particles_(num_particles) {
  if (num_particles < 1) {
    throw core::Error("Belief: the number of particles is " + std::to_string(num_particles) +
                      ", needs >= 1");
  }
  particles_.resize(static_cast<std::size_t>(num_particles));
  scratch_vehicles_.resize(static_cast<std::size_t>(num_particles));
  scratch_.resize(static_cast<std::size_t>(num_particles));
}

struct Belief::Candidate {
  const VehicleMeasurement* z;
  IntersectionModel::Association association;
  double relevance_s;  // sooner is more relevant (tracked vehicles: minus the hysteresis)
  double lead_gap_m;   // kNoLead unless ahead of the ego on its lanes
  double ego_distance_m;
};

std::vector<Belief::Candidate> Belief::select(const std::vector<VehicleMeasurement>& measurements,
                                              double ego_p_m, double ego_v_mps) {
  const ModelConfig& config = model_.config();
  constexpr double kPlausible = 0.01;        // paths below this probability do not make it relevant
  constexpr double kKeepIrrelevant_s = 1e9;  // ranks after every relevant vehicle
  const PathPose ego_pose = model_.table(model_.ego_path()).pose(ego_p_m);
  const core::Vec2 ego_xy(ego_pose.x_m, ego_pose.y_m);
  std::vector<Candidate> candidates;
  for (const auto& z : measurements) {
    if (!usable(z)) {
      ++stats_.ignored;
      continue;
    }
    Candidate c{&z, model_.associate(z), kNoLead, kNoLead, (z.position_m - ego_xy).norm()};
    if (config.track_by_relevance == 0) {
      // The old rule: every associated vehicle, nearest first.
      const auto& p = c.association.intention;
      if (std::any_of(p.begin(), p.end(), [](double x) { return x > 0.0; })) {
        c.relevance_s = 0.0;
        candidates.push_back(std::move(c));
      } else {
        ++stats_.ignored;
      }
      continue;
    }
    const bool tracked = std::find(ids_.begin(), ids_.end(), z.id) != ids_.end();
    // A tracked vehicle's paths are its posterior's (sharper than the first-sight prior) where
    // the association still allows them.
    const auto& first_sight = c.association.intention;
    const double half_length = 0.5 * (z.length_m > 0.0 ? z.length_m : config.default_length_m);
    const double speed = z.velocity_mps.norm();
    const auto rate = [&](const std::vector<double>& intention) {
      for (std::size_t j = 0; j < intention.size(); ++j) {
        if (intention[j] < kPlausible || first_sight[j] <= 0.0) {
          continue;
        }
        const auto r = model_.relevance(static_cast<int>(j), c.association.p_m[j], half_length,
                                        speed, ego_p_m, ego_v_mps);
        c.relevance_s = std::min(c.relevance_s, r.time_s);
        c.lead_gap_m = std::min(c.lead_gap_m, r.gap_m);
      }
    };
    if (tracked) {
      rate(intention_probabilities(z.id));
    }
    if (c.relevance_s == kNoLead) {
      rate(first_sight);
    }
    const bool associated =
        std::any_of(first_sight.begin(), first_sight.end(), [](double x) { return x > 0.0; });
    if (c.relevance_s == kNoLead && tracked && associated) {
      // No longer relevant but still in view: kept while a slot is free, so that it leaves
      // the tracked set together with a newcomer's arrival (one tree reset, not two).
      c.relevance_s = kKeepIrrelevant_s;
    }
    if (c.relevance_s == kNoLead) {
      ++stats_.ignored;  // off every path, or of no relevance to the ego
      continue;
    }
    if (tracked) {
      c.relevance_s -= config.tracking_hysteresis_s;
    }
    candidates.push_back(std::move(c));
  }
  // The vehicle directly ahead of the ego first, then the most relevant.
  const auto leader = std::min_element(
      candidates.begin(), candidates.end(),
      [](const Candidate& a, const Candidate& b) { return a.lead_gap_m < b.lead_gap_m; });
  if (leader != candidates.end() && leader->lead_gap_m != kNoLead) {
    std::rotate(candidates.begin(), leader, leader + 1);
  }
  const auto rest = candidates.begin() + (candidates.empty() ? 0 : 1);
  if (!candidates.empty() && candidates.front().lead_gap_m == kNoLead) {
    std::stable_sort(candidates.begin(), candidates.end(), by_relevance<Candidate>);
  } else if (rest < candidates.end()) {
    std::stable_sort(rest, candidates.end(), by_relevance<Candidate>);
  }
  if (candidates.size() > static_cast<std::size_t>(kMaxOthers)) {
    stats_.ignored += static_cast<int>(candidates.size()) - kMaxOthers;
    candidates.resize(static_cast<std::size_t>(kMaxOthers));
  }
  return candidates;
}

void Belief::update(double ego_p_m, double ego_v_mps, double applied_accel_mps2,
                    const std::vector<VehicleMeasurement>& measurements, core::Rng& rng) {
  if (!std::isfinite(ego_p_m) || !std::isfinite(ego_v_mps) || !std::isfinite(applied_accel_mps2)) {
    throw core::Error("Belief::update: the ego state (p = " + std::to_string(ego_p_m) +
                      ", v = " + std::to_string(ego_v_mps) +
                      ", a = " + std::to_string(applied_accel_mps2) + ") is not finite");
  }
  stats_ = UpdateStats{};
  const ModelConfig& config = model_.config();
  const std::size_t n = particles_.size();
  const std::vector<Candidate> candidates = select(measurements, ego_p_m, ego_v_mps);
  // Predict: every joint particle one step on, the ego at its previous state and applied accel;
  // with filter_ego_unaware_p > 0 also each one's alternative with the others unaware of the ego
  // (the same noise draws, so a vehicle the ego does not influence gets the same state).
  const bool unaware = config.filter_ego_unaware_p > 0.0;
  unaware_.assign(unaware ? n : 0, {});
  if (has_ego_) {
    for (std::size_t k = 0; k < n; ++k) {
      auto& s = particles_[k];
      s.ego_p_m = ego_p_m_;
      s.ego_v_mps = ego_v_mps_;
      s.crashed = false;
      core::Rng same_noise = rng;
      if (unaware) {
        unaware_[k] = model_.propagate_unaware_of_ego(s, applied_accel_mps2, same_noise).others;
      }
      s = model_.propagate(s, applied_accel_mps2, rng);
    }
  } else if (unaware) {
    for (std::size_t k = 0; k < n; ++k) {
      unaware_[k] = particles_[k].others;
    }
  }

  // New slot order: tracked vehicles still measured keep their relative order, then new ones.
  std::vector<int> old_slot;  // per new slot: the previous slot, or -1 (new vehicle)
  std::vector<const Candidate*> slot_candidate;
  std::vector<std::string> new_ids;
  for (std::size_t k = 0; k < ids_.size(); ++k) {
    const auto it = std::find_if(candidates.begin(), candidates.end(),
                                 [&](const Candidate& c) { return c.z->id == ids_[k]; });
    if (it == candidates.end()) {
      ++stats_.dropped;
      continue;
    }
    old_slot.push_back(static_cast<int>(k));
    slot_candidate.push_back(&*it);
    new_ids.push_back(ids_[k]);
  }
  for (const auto& c : candidates) {
    if (std::find(new_ids.begin(), new_ids.end(), c.z->id) == new_ids.end()) {
      old_slot.push_back(-1);
      slot_candidate.push_back(&c);
      new_ids.push_back(c.z->id);
      ++stats_.added;
    }
  }
  const int slots = static_cast<int>(new_ids.size());
  std::vector<std::vector<double>> new_weights(static_cast<std::size_t>(slots));
  const auto reorder = [&](std::array<OtherVehicle, kMaxOthers>& vehicles) {
    std::array<OtherVehicle, kMaxOthers> others{};
    for (int k = 0; k < slots; ++k) {
      if (old_slot[static_cast<std::size_t>(k)] >= 0) {
        others[static_cast<std::size_t>(k)] =
            vehicles[static_cast<std::size_t>(old_slot[static_cast<std::size_t>(k)])];
      }
    }
    vehicles = others;
  };
  for (auto& others : unaware_) {
    reorder(others);
  }
  for (auto& s : particles_) {
    reorder(s.others);
    s.num_others = slots;
    s.ego_p_m = ego_p_m;
    s.ego_v_mps = ego_v_mps;
    s.crashed = false;
  }
  for (int k = 0; k < slots; ++k) {
    const int old = old_slot[static_cast<std::size_t>(k)];
    new_weights[static_cast<std::size_t>(k)] =
        old >= 0 ? std::move(weights_[static_cast<std::size_t>(old)])
                 : std::vector<double>(n, 1.0 / static_cast<double>(n));
  }
  weights_ = std::move(new_weights);
  ids_ = std::move(new_ids);

  // Correct, per vehicle.
  observation_ = IntersectionModel::Observation{};
  observation_.num_others = slots;
  for (int k = 0; k < slots; ++k) {
    const Candidate& c = *slot_candidate[static_cast<std::size_t>(k)];
    const VehicleMeasurement& z = *c.z;
    const float length =
        static_cast<float>(z.length_m > 0.0 ? z.length_m : config.default_length_m);
    const float width = static_cast<float>(z.width_m > 0.0 ? z.width_m : config.default_width_m);
    if (old_slot[static_cast<std::size_t>(k)] < 0) {
      initialise_slot(k, z, c.association, rng);
    } else {
      const float tau = headway_of(z, config);
      const float decel = decel_of(z, config);
      for (auto& s : particles_) {
        s.others[static_cast<std::size_t>(k)].length_m = length;
        s.others[static_cast<std::size_t>(k)].width_m = width;
        s.others[static_cast<std::size_t>(k)].tau_s = tau;
        s.others[static_cast<std::size_t>(k)].decel_mps2 = decel;
      }
      path_masses(k, masses_before_);
      if (!weight_slot(k, z, rng)) {
        initialise_slot(k, z, rebuild_association(c.association, masses_before_), rng);
        ++stats_.rebuilt;
      } else {
        // With tie_path_odds = 1 the tied paths' odds come back before resampling, which
        // dissolves paths of little weight: Monte Carlo noise alone must not make a path the car
        // can still take vanish. 0: after it (the old order).
        const bool keep_ties = config.mix_shared_intentions == 0;
        const bool ties_first = config.tie_path_odds == 1;
        if (keep_ties && ties_first) {
          keep_tied_path_odds(k, masses_before_);
        }
        keep_path_floor(k, z, c.association, rng);
        if (resample_slot(k, rng.uniform(), rng)) {
          ++stats_.resampled;
        }
        if (keep_ties && !ties_first) {
          keep_tied_path_odds(k, masses_before_);
        }
      }
    }
    if (config.mix_shared_intentions == 1) {
      mix_shared_intentions(k, rng);
    }
    VehicleObservation& o = observation_.others[static_cast<std::size_t>(k)];
    const double h = z.heading.norm();
    o.x_m = static_cast<float>(z.position_m.x());
    o.y_m = static_cast<float>(z.position_m.y());
    o.vx_mps = static_cast<float>(z.velocity_mps.x());
    o.vy_mps = static_cast<float>(z.velocity_mps.y());
    o.hx = static_cast<float>(h > 0.0 ? z.heading.x() / h : 1.0);
    o.hy = static_cast<float>(h > 0.0 ? z.heading.y() / h : 0.0);
    o.present = true;
  }
  has_ego_ = true;
  ego_p_m_ = ego_p_m;
  ego_v_mps_ = ego_v_mps;
}

void Belief::draw_from_measurement(OtherVehicle& v, int path, double projected_m,
                                   const VehicleMeasurement& z, core::Rng& rng) const {
  const ModelConfig& config = model_.config();
  const double sd_p = config.init_position_std_m > 0.0 ? config.init_position_std_m
                                                       : std::sqrt(config.r_position_m2);
  const double sd_v = config.init_speed_std_mps > 0.0 ? config.init_speed_std_mps
                                                      : std::sqrt(config.r_velocity_m2ps2);
  const double sd_f = config.others_speed_factor_sd;
  v.path = static_cast<std::int32_t>(path);
  v.p_m = std::clamp(projected_m + sd_p * rng.normal(), 0.0, model_.table(path).length_m());
  v.v_mps = std::max(0.0, z.velocity_mps.norm() + sd_v * rng.normal());
  v.length_m = static_cast<float>(z.length_m > 0.0 ? z.length_m : config.default_length_m);
  v.width_m = static_cast<float>(z.width_m > 0.0 ? z.width_m : config.default_width_m);
  v.tau_s = headway_of(z, config);
  v.decel_mps2 = decel_of(z, config);
  v.speed_factor =
      sd_f > 0.0 ? static_cast<float>(1.0 + sd_f * std::clamp(rng.normal(), -2.0, 2.0)) : 1.0f;
  v.active = true;
  const double p_unaware = config.others_unaware_of_ego_p;
  v.unaware_of_ego = p_unaware > 0.0 && rng.uniform() < p_unaware;
}

void Belief::initialise_slot(int slot, const VehicleMeasurement& z,
                             const IntersectionModel::Association& association, core::Rng& rng) {
  for (auto& s : particles_) {
    const std::size_t mu = draw(association.intention, rng.uniform());
    draw_from_measurement(s.others[static_cast<std::size_t>(slot)], static_cast<int>(mu),
                          association.p_m[mu], z, rng);
  }
  auto& w = weights_[static_cast<std::size_t>(slot)];
  w.assign(particles_.size(), 1.0 / static_cast<double>(particles_.size()));
}

IntersectionModel::Association Belief::rebuild_association(
    const IntersectionModel::Association& association, const std::vector<double>& masses) const {
  if (model_.config().rebuild_keeps_entry == 0) {
    return association;
  }
  const auto& paths = model_.path_set().paths;
  const auto from_a_known_entry = [&](std::size_t j) {
    for (std::size_t i = 0; i < masses.size(); ++i) {
      if (masses[i] > 0.0 && paths[i].from_edge == paths[j].from_edge) {
        return true;
      }
    }
    return false;
  };
  IntersectionModel::Association kept = association;
  double sum = 0.0;
  for (std::size_t j = 0; j < kept.intention.size(); ++j) {
    if (kept.intention[j] > 0.0 && !from_a_known_entry(j)) {
      kept.intention[j] = 0.0;
    }
    sum += kept.intention[j];
  }
  if (!(sum > 0.0)) {
    return association;  // it fits no path from where it came: what it is now decides
  }
  for (double& x : kept.intention) {
    x /= sum;
  }
  return kept;
}

double Belief::distance2(const OtherVehicle& v, const VehicleMeasurement& z,
                         const core::Vec2& direction, double gate_cos) const {
  if (!v.active || lane_mask_[static_cast<std::size_t>(v.path)] == 0) {
    return std::numeric_limits<double>::infinity();
  }
  const PathPose pose = model_.body_pose(v.path, v.p_m, static_cast<double>(v.length_m));
  if (!passes_heading_gate(direction, pose.hx, pose.hy, gate_cos)) {
    return std::numeric_limits<double>::infinity();
  }
  const double d2 = model_.mahalanobis2(z, v);
  return std::isfinite(d2) ? d2 : std::numeric_limits<double>::infinity();
}

bool Belief::weight_slot(int slot, const VehicleMeasurement& z, core::Rng& rng) {
  const ModelConfig& config = model_.config();
  const std::size_t n = particles_.size();
  const auto index = static_cast<std::size_t>(slot);
  auto& w = weights_[index];
  // Association gates (association.hpp): a particle on a path the measured lane rules out, or
  // pointing against the measured heading, is impossible.
  lane_gate(model_.path_set(), config, z, lane_mask_);
  const core::Vec2 direction = measured_direction(z);
  const double gate_cos = heading_gate_cos(config);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // With the alternative unaware of the ego (Reaction to the ego): its distance where it differs.
  const bool unaware = !unaware_.empty();
  unaware_d2_.assign(unaware ? n : 0, kInf);
  double best = kInf;
  for (std::size_t k = 0; k < n; ++k) {
    const OtherVehicle& v = particles_[k].others[index];
    scratch_[k] = w[k] > 0.0 ? distance2(v, z, direction, gate_cos) : kInf;
    best = std::min(best, scratch_[k]);
    if (unaware && w[k] > 0.0) {
      const OtherVehicle& u = unaware_[k][index];
      if (u.p_m != v.p_m || u.v_mps != v.v_mps || u.active != v.active) {
        unaware_d2_[k] = distance2(u, z, direction, gate_cos);
        best = std::min(best, unaware_d2_[k]);
      }
    }
  }
  if (!(best <= config.collapse_mahalanobis2)) {
    return false;
  }
  const double p_unaware = config.filter_ego_unaware_p;
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double seen = std::isfinite(scratch_[k]) ? std::exp(-0.5 * (scratch_[k] - best)) : 0.0;
    double likelihood = seen;
    if (unaware && std::isfinite(unaware_d2_[k])) {
      // The mixture, and the particle's next state drawn from it as it explains z.
      const double alone = p_unaware * std::exp(-0.5 * (unaware_d2_[k] - best));
      likelihood = (1.0 - p_unaware) * seen + alone;
      if (likelihood > 0.0 && rng.uniform() * likelihood < alone) {
        particles_[k].others[index] = unaware_[k][index];
      }
    }
    w[k] = likelihood > 0.0 ? w[k] * likelihood : 0.0;
    sum += w[k];
  }
  if (!(sum > 0.0) || !std::isfinite(sum)) {
    return false;
  }
  for (double& x : w) {
    x /= sum;
  }
  return true;
}

void Belief::stratified_indices(int slot, const std::vector<double>& w, double offset,
                                std::vector<std::size_t>& indices) const {
  const std::size_t n = particles_.size();
  const auto index = static_cast<std::size_t>(slot);
  // The particles ordered by path (stable): systematic resampling over this order keeps every
  // path's share of the particles within 1 / n of its weight.
  std::vector<std::size_t>& order = order_;
  order.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    order[k] = k;
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return particles_[a].others[index].path < particles_[b].others[index].path;
  });
  std::vector<double>& sorted = sorted_;
  sorted.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    sorted[k] = w[order[k]];
  }
  systematic_indices(sorted, offset, indices);
  for (auto& i : indices) {
    i = order[i];
  }
}

void Belief::path_masses(int slot, std::vector<double>& masses) const {
  const auto index = static_cast<std::size_t>(slot);
  const auto& w = weights_[index];
  masses.assign(static_cast<std::size_t>(model_.num_paths()), 0.0);
  for (std::size_t k = 0; k < particles_.size(); ++k) {
    const OtherVehicle& v = particles_[k].others[index];
    if (v.active) {
      masses[static_cast<std::size_t>(v.path)] += w[k];
    }
  }
}

double Belief::tie_speed_mps(double v_des_mps) const {
  // The IDM's free-road term a_max (1 - (v / v_des)^δ) changes by at most a_max δ / v_des per
  // m/s of v_des (at v = v_des), so over one step the predicted speeds of two paths whose v_des
  // differ by Δ differ by at most a_max δ Δt Δ / v_des: tied while that is a tenth of the
  // velocity measurement's standard deviation or less.
  constexpr double kFraction = 0.1;
  const ModelConfig& c = model_.config();
  const double sd_v = std::sqrt(c.r_velocity_m2ps2);
  const double per_mps = c.others_a_max_mps2 * c.delta * c.dt_s / std::max(v_des_mps, 1.0);
  return per_mps > 0.0 ? kFraction * sd_v / per_mps : 0.0;
}

void Belief::keep_tied_path_odds(int slot, const std::vector<double>& before) {
  constexpr int kCapacity = 16;
  const auto index = static_cast<std::size_t>(slot);
  auto& w = weights_[index];
  const auto m = static_cast<std::size_t>(model_.num_paths());
  // Union-find over paths: tied where a particle's path and a path sharing its lane there have
  // the same desired speed (the same predicted dynamics, so z cannot tell them apart).
  std::vector<std::size_t>& root = tie_root_;
  root.resize(m);
  for (std::size_t j = 0; j < m; ++j) {
    root[j] = j;
  }
  const auto find = [&](std::size_t j) {
    while (root[j] != j) {
      j = root[j] = root[root[j]];
    }
    return j;
  };
  int paths[kCapacity];
  double p_on[kCapacity];
  bool any_tie = false;
  for (std::size_t k = 0; k < particles_.size(); ++k) {
    const OtherVehicle& v = particles_[k].others[index];
    if (!v.active || !(w[k] > 0.0)) {
      continue;
    }
    const int n = model_.indistinguishable_paths(v.path, v.p_m, paths, p_on, kCapacity);
    const double v_des = model_.others_v_des(v.path, v.p_m);
    const double exact = 1e-9 * (1.0 + v_des);
    const double tolerance =
        model_.config().tie_path_odds == 1 ? std::max(exact, tie_speed_mps(v_des)) : exact;
    for (int j = 1; j < n; ++j) {
      if (std::abs(model_.others_v_des(paths[j], p_on[j]) - v_des) <= tolerance) {
        root[find(static_cast<std::size_t>(v.path))] = find(static_cast<std::size_t>(paths[j]));
        any_tie = true;
      }
    }
  }
  if (!any_tie) {
    return;
  }
  // Within each tied group: the group's total as the measurement weighted it, split among its
  // paths in their odds before the update.
  std::vector<double> after;
  path_masses(slot, after);
  std::vector<double> group_before(m, 0.0);
  std::vector<double> group_after(m, 0.0);
  for (std::size_t j = 0; j < m; ++j) {
    group_before[find(j)] += before[j];
    group_after[find(j)] += after[j];
  }
  std::vector<double> factor(m, 1.0);
  for (std::size_t j = 0; j < m; ++j) {
    const std::size_t g = find(j);
    if (after[j] > 0.0 && group_before[g] > 0.0) {
      factor[j] = group_after[g] * before[j] / group_before[g] / after[j];
    }
  }
  double sum = 0.0;
  for (std::size_t k = 0; k < particles_.size(); ++k) {
    const OtherVehicle& v = particles_[k].others[index];
    if (v.active) {
      w[k] *= factor[static_cast<std::size_t>(v.path)];
    }
    sum += w[k];
  }
  if (sum > 0.0 && std::isfinite(sum)) {
    for (double& x : w) {
      x /= sum;
    }
  }
}

void Belief::keep_path_floor(int slot, const VehicleMeasurement& z,
                             const IntersectionModel::Association& association, core::Rng& rng) {
  const double floor = model_.config().path_floor;
  if (!(floor > 0.0)) {
    return;
  }
  const std::size_t n = particles_.size();
  const auto per_path = static_cast<std::size_t>(std::max(1.0, std::round(floor * n)));
  std::vector<double>& masses = floor_masses_;
  path_masses(slot, masses);
  std::vector<int>& low = floor_paths_;  // paths z fits now whose mass is below the floor
  low.clear();
  for (std::size_t j = 0; j < masses.size(); ++j) {
    if (association.intention[j] > 0.0 && masses[j] < floor) {
      low.push_back(static_cast<int>(j));
    }
  }
  const double raised = floor * static_cast<double>(low.size());
  if (low.empty() || !(raised < 0.5) || 2 * per_path * low.size() > n) {
    return;  // nothing below the floor, or too many paths for it
  }
  // The lightest particles make way for per_path particles from z on each such path.
  const auto index = static_cast<std::size_t>(slot);
  auto& w = weights_[index];
  std::vector<std::size_t>& order = order_;
  order.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    order[k] = k;
  }
  const std::size_t replaced = per_path * low.size();
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(replaced),
                    order.end(), [&](std::size_t a, std::size_t b) { return w[a] < w[b]; });
  double kept = 1.0;
  for (std::size_t r = 0; r < replaced; ++r) {
    kept -= w[order[r]];
  }
  if (!(kept > 0.0)) {
    return;
  }
  const double scale = (1.0 - raised) / kept;
  for (double& x : w) {
    x *= scale;
  }
  for (std::size_t r = 0; r < replaced; ++r) {
    const int path = low[r / per_path];
    const std::size_t k = order[r];
    draw_from_measurement(particles_[k].others[index], path,
                          association.p_m[static_cast<std::size_t>(path)], z, rng);
    w[k] = floor / static_cast<double>(per_path);
  }
}

void Belief::mix_shared_intentions(int slot, core::Rng& rng) {
  constexpr int kCapacity = 16;
  int paths[kCapacity];
  double p_on[kCapacity];
  double weight[kCapacity];
  const auto& q = model_.path_set().overlap_coefficient;
  for (auto& s : particles_) {
    OtherVehicle& v = s.others[static_cast<std::size_t>(slot)];
    if (!v.active) {
      continue;
    }
    const int n = model_.indistinguishable_paths(v.path, v.p_m, paths, p_on, kCapacity);
    if (n < 2) {
      continue;
    }
    double total = 0.0;
    for (int j = 0; j < n; ++j) {
      weight[j] = q[static_cast<std::size_t>(paths[j])];
      total += weight[j];
    }
    if (!(total > 0.0)) {
      continue;
    }
    double u = rng.uniform() * total;
    int pick = n - 1;
    for (int j = 0; j < n; ++j) {
      if (u < weight[j]) {
        pick = j;
        break;
      }
      u -= weight[j];
    }
    v.path = paths[pick];
    v.p_m = p_on[pick];
  }
}

void Belief::jitter_speed_factor(OtherVehicle& v, core::Rng& rng) const {
  const ModelConfig& config = model_.config();
  const double sd = config.others_speed_factor_jitter_sd;
  if (!(sd > 0.0) || !(config.others_speed_factor_sd > 0.0)) {
    return;
  }
  const double bound = 2.0 * config.others_speed_factor_sd;  // the prior's clamp
  const double f = static_cast<double>(v.speed_factor) + sd * rng.normal();
  v.speed_factor = static_cast<float>(std::clamp(f, 1.0 - bound, 1.0 + bound));
}

bool Belief::resample_slot(int slot, double offset, core::Rng& rng) {
  constexpr double kDissolve = 1e-3;  // a path less likely than this gives up its particles
  const ModelConfig& config = model_.config();
  const std::size_t n = particles_.size();
  const auto index = static_cast<std::size_t>(slot);
  auto& w = weights_[index];
  auto path_of = [&](std::size_t k) { return particles_[k].others[index].path; };
  order_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    order_[k] = k;
  }
  std::stable_sort(order_.begin(), order_.end(),
                   [&](std::size_t a, std::size_t b) { return path_of(a) < path_of(b); });
  // Classes (runs of one path in order_): total weight, sum of squares, particle count.
  struct Class {
    std::size_t begin, end;
    double weight, sum_sq;
    std::size_t target;
  };
  std::vector<Class> classes;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = w[order_[i]];
    if (i == 0 || path_of(order_[i]) != path_of(order_[i - 1])) {
      classes.push_back({i, i, 0.0, 0.0, 0});
    }
    Class& c = classes.back();
    c.end = i + 1;
    c.weight += x;
    c.sum_sq += x * x;
  }
  double live = 0.0;
  bool needed = false;
  std::size_t freed = 0;
  for (const Class& c : classes) {
    const double count = static_cast<double>(c.end - c.begin);
    if (c.weight < kDissolve) {
      freed += c.end - c.begin;
      continue;
    }
    live += c.weight;
    needed = needed || c.weight * c.weight < config.ess_threshold * count * c.sum_sq;
  }
  if (!(live > 0.0)) {
    return false;  // cannot happen for normalised weights with fewer than 1000 paths
  }
  if (!needed && freed == 0) {
    return false;
  }
  // Each live class keeps its particles and gets a share of the freed ones ∝ its weight.
  std::size_t given = 0;
  double cumulative = 0.0;
  for (Class& c : classes) {
    if (c.weight < kDissolve) {
      continue;
    }
    cumulative += c.weight / live;
    const auto upto =
        static_cast<std::size_t>(std::floor(cumulative * static_cast<double>(freed) + 0.5));
    c.target = (c.end - c.begin) + (std::min(upto, freed) - given);
    given = std::min(upto, freed);
  }
  // Systematic resampling within each live class; its weight spread evenly over its particles.
  std::size_t out = 0;
  for (const Class& c : classes) {
    if (c.target == 0) {
      continue;
    }
    const double per = c.weight / live / static_cast<double>(c.target);
    std::size_t i = c.begin;
    std::size_t previous = c.end;  // no copy yet
    double cdf = w[order_[i]] / c.weight;
    for (std::size_t k = 0; k < c.target; ++k) {
      const double u = (offset + static_cast<double>(k)) / static_cast<double>(c.target);
      while (u >= cdf && i + 1 < c.end) {
        ++i;
        cdf += w[order_[i]] / c.weight;
      }
      scratch_vehicles_[out] = particles_[order_[i]].others[index];
      if (k > 0 && i == previous) {
        jitter_speed_factor(scratch_vehicles_[out], rng);
      }
      previous = i;
      scratch_[out] = per;
      ++out;
    }
  }
  CROSSPLAN_ASSERT(out == n, "Belief: resampling lost particles");
  for (std::size_t k = 0; k < n; ++k) {
    particles_[k].others[index] = scratch_vehicles_[k];
    w[k] = scratch_[k];
  }
  return true;
}

std::vector<IntersectionModel::State> Belief::particles() const {
  std::vector<IntersectionModel::State> out = particles_;
  std::vector<std::size_t> indices;
  for (std::size_t slot = 0; slot < weights_.size(); ++slot) {
    const auto& w = weights_[slot];
    const auto [lo, hi] = std::minmax_element(w.begin(), w.end());
    if (*hi - *lo <= 1e-12 * *hi) {
      continue;
    }
    stratified_indices(static_cast<int>(slot), w, 0.5, indices);
    for (std::size_t k = 0; k < out.size(); ++k) {
      out[k].others[slot] = particles_[indices[k]].others[slot];
    }
  }
  return out;
}

std::vector<double> Belief::intention_probabilities(std::string_view id) const {
  const auto it = std::find(ids_.begin(), ids_.end(), id);
  if (it == ids_.end()) {
    throw core::Error("Belief: vehicle '" + std::string(id) + "' is not tracked");
  }
  const auto slot = static_cast<std::size_t>(it - ids_.begin());
  std::vector<double> out(static_cast<std::size_t>(model_.num_paths()), 0.0);
  const auto& w = weights_[slot];
  double sum = 0.0;
  for (std::size_t k = 0; k < particles_.size(); ++k) {
    out[static_cast<std::size_t>(particles_[k].others[slot].path)] += w[k];
    sum += w[k];
  }
  for (double& x : out) {
    x /= sum;
  }
  return out;
}

}  // namespace crossplan::model
