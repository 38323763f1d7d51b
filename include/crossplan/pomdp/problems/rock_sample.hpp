#pragma once
// RockSample(7,8) (Smith & Simmons 2004), the standard layout, a benchmark/test problem for
// AbtSolver; not part of the pomdp library proper.
//
// A rover on a 7x7 grid (x east, y north) starts at (0,3); 8 rocks at fixed cells are good or bad
// (uniform, independent). Actions: north, east, south, west, sample, check rock i. Moving east
// from x = 6 exits the grid: +10, terminal. Sampling on a rock: +10 if good, -10 if bad; the rock
// becomes bad. Checking rock i returns good/bad, correct with probability (1 + η)/2,
// η = 2^(-d/20) for the Euclidean distance d to the rock. γ = 0.95.
//
// Legal actions (is_legal): moves that stay on the grid (or exit east), sample only on an
// unsampled rock, check only unsampled rocks. The state also carries what the rover has learnt
// (log-likelihood ratio of each rock's checks, sampled flags): a function of the action-
// observation history, hence equal in all particles of one belief node (as in POMCP's
// RockSample). The leaf heuristic uses only that knowledge to decide and the true rocks to score:
// it is the discounted return of the policy "repeatedly walk to the nearest unsampled rock
// believed good (log-likelihood ratio > 0), sample it; then walk east to the exit".
//
// Map changes (grid_changes.hpp, TAPIR's RockSample(7,8) change file): apply() makes cells
// obstacles (a move into one leaves the rover in place) or free again. TAPIR's (row, column) is
// (x, y) here: with that reading no obstacle of TAPIR's schedule covers a rock. The heuristic
// ignores obstacles.

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include <string>

#include "crossplan/core/error.hpp"
#include "crossplan/core/rng.hpp"
#include "crossplan/pomdp/model.hpp"
#include "crossplan/pomdp/problems/grid_changes.hpp"
#include "crossplan/pomdp/revision.hpp"

namespace crossplan::pomdp::problems {

class RockSample {
 public:
  static constexpr int kSize = 7;
  static constexpr int kRocks = 8;
  enum ActionId : Action { kNorth = 0, kEast = 1, kSouth = 2, kWest = 3, kSample = 4, kCheck0 = 5 };
  enum Sensed : int { kNone = 0, kGood = 1, kBad = 2 };

  struct State {
    std::int8_t x = 0;
    std::int8_t y = 3;
    std::uint8_t good = 0;                 // bit i: rock i is good (hidden)
    std::uint8_t sampled = 0;              // bit i: rock i was sampled (known)
    std::array<float, kRocks> evidence{};  // log P(checks | good) / P(checks | bad) (known)
    bool operator==(const State&) const = default;
  };
  using Observation = int;     // Sensed
  using ObservationKey = int;  // the same

  // prune: restrict the legal actions by the rover's knowledge (see is_legal); the thresholds
  // are log-likelihood ratios: the heuristic visits rocks above visit_evidence and samples
  // without a check above direct_evidence; |evidence| >= known_evidence counts as known.
  explicit RockSample(bool prune = true, float visit_evidence = -1.0f, float direct_evidence = 3.0f,
                      float known_evidence = 3.0f)
      : prune_(prune),
        visit_evidence_(visit_evidence),
        direct_evidence_(direct_evidence),
        known_evidence_(known_evidence) {
    rock_at_.fill(-1);
    for (int i = 0; i < kRocks; ++i) {
      rock_at_[cell(kRockX[i], kRockY[i])] = i;
    }
    double g = 1.0;
    for (double& p : pow_discount_) {
      p = g;
      g *= discount();
    }
    for (int x = 0; x < kSize; ++x) {
      for (int y = 0; y < kSize; ++y) {
        for (int i = 0; i < kRocks; ++i) {
          const double d = std::hypot(x - kRockX[i], y - kRockY[i]);
          const double eta = std::exp2(-d / kHalfEfficiencyDistance);
          Sensor& s = sensor_[cell(x, y)][i];
          s.p_correct = 0.5 * (1.0 + eta);
          s.evidence = d == 0.0 ? kCertain : static_cast<float>(std::log((1 + eta) / (1 - eta)));
        }
      }
    }
  }

  // Applies one obstacle change ((row, column) = (x, y)); throws core::Error if the rectangle
  // leaves the grid.
  void apply(const GridChange& change) {
    for_each_cell(change, [&](int x, int y) {
      const std::uint64_t bit = std::uint64_t{1} << cell(x, y);
      obstacles_ = change.add ? (obstacles_ | bit) : (obstacles_ & ~bit);
    });
  }
  bool is_obstacle(int x, int y) const { return obstacles_ >> cell(x, y) & 1; }

  // What `change` does to a state: kTransition if the rover is in or next to a changed cell (its
  // moves changed), else kUnchanged.
  StateChange affected(const GridChange& change, const State& s) const {
    bool near = false;
    for_each_cell(change,
                  [&](int x, int y) { near = near || std::abs(s.x - x) + std::abs(s.y - y) <= 1; });
    return near ? StateChange::kTransition : StateChange::kUnchanged;
  }

  int num_actions() const { return kCheck0 + kRocks; }
  static constexpr int rock_x(int i) { return kRockX[i]; }
  static constexpr int rock_y(int i) { return kRockY[i]; }
  static constexpr double discount() { return 0.95; }

  State sample_initial_state(core::Rng& rng) const {
    State s;
    s.good = static_cast<std::uint8_t>(rng.next() & 0xFF);
    return s;
  }

  // The rover knows its start and nothing about the rocks: the prior.
  std::vector<State> initial_belief(const State& /*truth*/, int n, core::Rng& rng) const {
    std::vector<State> out;
    for (int i = 0; i < n; ++i) {
      out.push_back(sample_initial_state(rng));
    }
    return out;
  }

  bool is_legal(const State& s, Action a) const {
    if (!prune_) {
      return on_grid_legal(s, a);
    }
    // Pruned by what the rover knows (identical in all particles of a belief node): moves only
    // towards a rock that may be good (or east, to the exit); no sampling of a rock known bad;
    // no checking of a rock already known either way.
    switch (a) {
      case kNorth:
      case kSouth:
      case kWest:
        return on_grid_legal(s, a) && worth_moving(s, a);
      case kEast:
        return true;
      case kSample: {
        const int r = rock_at_[cell(s.x, s.y)];
        return r >= 0 && !(s.sampled >> r & 1) && s.evidence[r] > -known_evidence_;
      }
      default: {
        const int r = a - kCheck0;
        return !(s.sampled >> r & 1) && std::abs(s.evidence[r]) < known_evidence_;
      }
    }
  }

  StepResult<State, Observation> step(const State& s, Action a, core::Rng& rng) const {
    StepResult<State, Observation> out{s, kNone, 0.0, false};
    State& n = out.next_state;
    switch (a) {
      case kNorth:
        move_to(n, n.x, std::min(n.y + 1, kSize - 1));
        break;
      case kEast:
        if (n.x == kSize - 1) {
          out.reward = kExitReward;
          out.terminal = true;
        } else {
          move_to(n, n.x + 1, n.y);
        }
        break;
      case kSouth:
        move_to(n, n.x, std::max(n.y - 1, 0));
        break;
      case kWest:
        move_to(n, std::max(n.x - 1, 0), n.y);
        break;
      case kSample: {
        const int r = rock_at_[cell(n.x, n.y)];
        if (r < 0 || (n.sampled >> r & 1)) {
          out.reward = -kRockReward;  // an illegal sample: nothing there
          break;
        }
        out.reward = (n.good >> r & 1) ? kRockReward : -kRockReward;
        n.good = static_cast<std::uint8_t>(n.good & ~(1u << r));
        n.sampled = static_cast<std::uint8_t>(n.sampled | (1u << r));
        break;
      }
      default: {
        const int r = a - kCheck0;
        const Sensor& sensor = sensor_[cell(n.x, n.y)][r];
        const bool good = n.good >> r & 1;
        const bool says_good = rng.bernoulli(sensor.p_correct) ? good : !good;
        out.observation = says_good ? kGood : kBad;
        n.evidence[r] += says_good ? sensor.evidence : -sensor.evidence;
        break;
      }
    }
    return out;
  }

  ObservationKey observation_key(Observation o) const { return o; }

  // Discounted return of the knowledge-based greedy policy described at the top.
  double heuristic_value(const State& s, core::Rng& /*rng*/) const {
    int x = s.x;
    int y = s.y;
    unsigned todo = 0;
    for (int i = 0; i < kRocks; ++i) {
      if (!(s.sampled >> i & 1) && s.evidence[i] > visit_evidence_) {
        todo |= 1u << i;
      }
    }
    double value = 0.0;
    double g = 1.0;  // γ^t at the current time t
    while (todo != 0) {
      int best = -1;
      int best_d = 0;
      for (int i = 0; i < kRocks; ++i) {
        if (todo >> i & 1) {
          const int d = std::abs(x - kRockX[i]) + std::abs(y - kRockY[i]);
          if (best < 0 || d < best_d) {
            best = i;
            best_d = d;
          }
        }
      }
      g *= pow_discount_[static_cast<std::size_t>(best_d)];
      const bool good = s.good >> best & 1;
      if (s.evidence[best] > direct_evidence_) {
        value += g * (good ? kRockReward : -kRockReward);  // sample right away
        g *= discount();
      } else {
        g *= discount();  // check at distance 0 (exact), sample only if good
        if (good) {
          value += g * kRockReward;
          g *= discount();
        }
      }
      x = kRockX[best];
      y = kRockY[best];
      todo &= ~(1u << best);
    }
    // kSize - x moves east, the last one exits.
    return value + g * pow_discount_[static_cast<std::size_t>(kSize - 1 - x)] * kExitReward;
  }

 private:
  // Moves the rover to (x, y) unless that cell is an obstacle (then it stays).
  void move_to(State& s, int x, int y) const {
    if (!(obstacles_ >> cell(x, y) & 1)) {
      s.x = static_cast<std::int8_t>(x);
      s.y = static_cast<std::int8_t>(y);
    }
  }

  template <class F>
  static void for_each_cell(const GridChange& change, F&& f) {
    if (change.row1 >= kSize || change.column1 >= kSize) {
      throw core::Error("RockSample change: rectangle (" + std::to_string(change.row0) + ", " +
                        std::to_string(change.column0) + ") (" + std::to_string(change.row1) +
                        ", " + std::to_string(change.column1) + ") leaves the 7x7 grid");
    }
    for (int x = change.row0; x <= change.row1; ++x) {
      for (int y = change.column0; y <= change.column1; ++y) {
        f(x, y);
      }
    }
  }

  bool on_grid_legal(const State& s, Action a) const {
    switch (a) {
      case kNorth:
        return s.y < kSize - 1;
      case kEast:
        return true;
      case kSouth:
        return s.y > 0;
      case kWest:
        return s.x > 0;
      case kSample: {
        const int r = rock_at_[cell(s.x, s.y)];
        return r >= 0 && !(s.sampled >> r & 1);
      }
      default:
        return !(s.sampled >> (a - kCheck0) & 1);
    }
  }

  // Is there an unsampled rock, not known bad, strictly in direction `a` (north/south/west)?
  bool worth_moving(const State& s, Action a) const {
    for (int i = 0; i < kRocks; ++i) {
      if ((s.sampled >> i & 1) || s.evidence[i] <= -known_evidence_) {
        continue;
      }
      if ((a == kNorth && kRockY[i] > s.y) || (a == kSouth && kRockY[i] < s.y) ||
          (a == kWest && kRockX[i] < s.x)) {
        return true;
      }
    }
    return false;
  }

  static constexpr int kRockX[kRocks] = {2, 0, 3, 6, 2, 3, 5, 1};
  static constexpr int kRockY[kRocks] = {0, 1, 1, 3, 4, 4, 5, 6};
  static constexpr double kHalfEfficiencyDistance = 20.0;
  static constexpr double kRockReward = 10.0;
  static constexpr double kExitReward = 10.0;
  static constexpr float kCertain = 1e6f;

  struct Sensor {
    double p_correct = 0.5;
    float evidence = 0.0f;  // log-likelihood ratio of one "good" reading
  };

  static constexpr int cell(int x, int y) { return x * kSize + y; }

  std::array<int, kSize * kSize> rock_at_{};      // rock index per cell, -1 = none
  std::array<double, 4 * kSize> pow_discount_{};  // γ^k
  std::uint64_t obstacles_ = 0;                   // bit cell(x, y): an obstacle
  bool prune_;
  float visit_evidence_;
  float direct_evidence_;
  float known_evidence_;
  std::array<std::array<Sensor, kRocks>, kSize * kSize> sensor_{};
};

}  // namespace crossplan::pomdp::problems
