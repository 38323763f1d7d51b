#pragma once
// Tag (Pineau, Gordon & Thrun 2003), a benchmark/test problem for AbtSolver; not part of the
// pomdp library proper.
//
// 29 cells: a 10x2 corridor (x 0..9, y 0..1) with a 3x3 room above x 5..7 (y 2..4). The robot
// knows its own cell; the opponent's is hidden. Actions: north, south, east, west (-1; blocked
// moves stay) and tag (+10 and terminal if in the opponent's cell, else -10). Each step the
// opponent moves away from the robot's current cell: along x with probability 0.4 (0.2 each way
// when in the same column), along y likewise, stays with 0.2; a blocked move stays. Then the
// robot moves. It observes its own cell and whether the opponent is in it. γ = 0.95.
//
// Legal actions (is_legal): tag only where the opponent is (known from the last observation).
// Leaf heuristic: the optimal value of the fully observed problem, V*(robot, opponent), computed
// once by value iteration in the constructor (an optimistic, QMDP-style estimate).

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "crossplan/core/rng.hpp"
#include "crossplan/pomdp/model.hpp"

namespace crossplan::pomdp::problems {

class Tag {
 public:
  static constexpr int kCells = 29;
  enum ActionId : Action { kNorth = 0, kSouth = 1, kEast = 2, kWest = 3, kTag = 4 };

  struct State {
    std::uint8_t robot = 0;
    std::uint8_t opponent = 0;
    bool operator==(const State&) const = default;
  };
  using Observation = int;     // robot cell * 2 + (opponent seen in it)
  using ObservationKey = int;  // the same

  // prune: tag is legal only in the opponent's cell (the robot observes whether it is there).
  explicit Tag(bool prune = true) : prune_(prune) {
    int n = 0;
    for (int y = 0; y < kRows; ++y) {
      for (int x = 0; x < kColumns; ++x) {
        const bool free = y < 2 || (x >= 5 && x <= 7);
        index_[y][x] = free ? n : -1;
        if (free) {
          x_[n] = x;
          y_[n] = y;
          ++n;
        }
      }
    }
    for (int c = 0; c < kCells; ++c) {
      for (int a = 0; a < 4; ++a) {
        move_[c][a] = static_cast<std::uint8_t>(neighbour(c, a));
      }
    }
    for (int r = 0; r < kCells; ++r) {
      for (int o = 0; o < kCells; ++o) {
        build_opponent_moves(r, o);
      }
    }
    solve_fully_observed();
  }

  int num_actions() const { return 5; }
  static constexpr double discount() { return 0.95; }
  int cell_x(int c) const { return x_[c]; }
  int cell_y(int c) const { return y_[c]; }
  // The cell at (x, y), -1 if it is a wall.
  int cell_at(int x, int y) const {
    return x < 0 || y < 0 || x >= kColumns || y >= kRows ? -1 : index_[y][x];
  }
  // V*(robot, opponent) of the fully observed problem.
  double fully_observed_value(int robot, int opponent) const { return value_[robot][opponent]; }

  // Robot and opponent in two different random cells (in one cell the robot would see it).
  State sample_initial_state(core::Rng& rng) const {
    const auto robot = static_cast<std::uint8_t>(rng.below(kCells));
    return State{robot, other_cell(robot, rng)};
  }

  // The robot knows its cell and that the opponent is elsewhere, nothing more.
  std::vector<State> initial_belief(const State& truth, int n, core::Rng& rng) const {
    std::vector<State> out;
    for (int i = 0; i < n; ++i) {
      out.push_back(State{truth.robot, other_cell(truth.robot, rng)});
    }
    return out;
  }

  StepResult<State, Observation> step(const State& s, Action a, core::Rng& rng) const {
    if (a == kTag && s.robot == s.opponent) {
      return {s, s.robot * 2 + 1, kTagReward, true};
    }
    State n = s;
    n.opponent = sample_opponent(s.robot, s.opponent, rng);
    if (a != kTag) {
      n.robot = move_[s.robot][a];
    }
    return {n, n.robot * 2 + (n.robot == n.opponent ? 1 : 0), a == kTag ? -kTagReward : -1.0,
            false};
  }

  ObservationKey observation_key(Observation o) const { return o; }

  bool is_legal(const State& s, Action a) const {
    return !prune_ || a != kTag || s.robot == s.opponent;
  }

  double heuristic_value(const State& s, core::Rng& /*rng*/) const {
    return value_[s.robot][s.opponent];
  }

 private:
  static constexpr int kColumns = 10;
  static constexpr int kRows = 5;
  static constexpr double kTagReward = 10.0;
  static constexpr int kDx[4] = {0, 0, 1, -1};  // N, S, E, W
  static constexpr int kDy[4] = {1, -1, 0, 0};

  struct OpponentMoves {
    int count = 0;
    std::array<std::uint8_t, 5> cell{};
    std::array<double, 5> cumulative{};
    std::array<double, 5> probability{};
  };

  static std::uint8_t other_cell(int robot, core::Rng& rng) {
    const auto c = static_cast<int>(rng.below(kCells - 1));
    return static_cast<std::uint8_t>(c < robot ? c : c + 1);
  }

  int neighbour(int c, int dir) const {
    const int n = cell_at(x_[c] + kDx[dir], y_[c] + kDy[dir]);
    return n < 0 ? c : n;
  }

  void build_opponent_moves(int r, int o) {
    std::array<double, kCells> p{};
    p[o] += 0.2;
    const auto axis = [&](int robot_coord, int opp_coord, int toward_plus, int toward_minus) {
      if (opp_coord == robot_coord) {
        p[neighbour(o, toward_plus)] += 0.2;
        p[neighbour(o, toward_minus)] += 0.2;
      } else {
        p[neighbour(o, opp_coord > robot_coord ? toward_plus : toward_minus)] += 0.4;
      }
    };
    axis(x_[r], x_[o], 2, 3);
    axis(y_[r], y_[o], 0, 1);
    OpponentMoves& m = opponent_[r][o];
    double total = 0.0;
    for (int c = 0; c < kCells; ++c) {
      if (p[c] > 0.0) {
        total += p[c];
        m.cell[m.count] = static_cast<std::uint8_t>(c);
        m.probability[m.count] = p[c];
        m.cumulative[m.count] = total;
        ++m.count;
      }
    }
    m.cumulative[m.count - 1] = 1.0;
  }

  std::uint8_t sample_opponent(int r, int o, core::Rng& rng) const {
    const OpponentMoves& m = opponent_[r][o];
    const double u = rng.uniform();
    int i = 0;
    while (u >= m.cumulative[i]) {
      ++i;
    }
    return m.cell[i];
  }

  // Value iteration on the fully observed problem (841 states) to a 1e-10 fixed point.
  void solve_fully_observed() {
    for (auto& row : value_) {
      row.fill(0.0);
    }
    for (double change = 1.0; change > 1e-10;) {
      change = 0.0;
      for (int r = 0; r < kCells; ++r) {
        for (int o = 0; o < kCells; ++o) {
          const OpponentMoves& m = opponent_[r][o];
          double best = r == o ? kTagReward : -1e300;
          for (int a = 0; a < 5; ++a) {
            if (a == kTag && r == o) {
              continue;
            }
            const int next_r = a == kTag ? r : move_[r][a];
            double expected = 0.0;
            for (int i = 0; i < m.count; ++i) {
              expected += m.probability[i] * value_[next_r][m.cell[i]];
            }
            best = std::max(best, (a == kTag ? -kTagReward : -1.0) + discount() * expected);
          }
          change = std::max(change, std::abs(best - value_[r][o]));
          value_[r][o] = best;
        }
      }
    }
  }

  bool prune_;
  std::array<std::array<int, kColumns>, kRows> index_{};
  std::array<int, kCells> x_{};
  std::array<int, kCells> y_{};
  std::array<std::array<std::uint8_t, 4>, kCells> move_{};
  std::array<std::array<OpponentMoves, kCells>, kCells> opponent_{};
  std::array<std::array<double, kCells>, kCells> value_{};
};

}  // namespace crossplan::pomdp::problems
