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
// Leaf heuristic (TAPIR's Tag heuristic, with shortest-path instead of Manhattan distance): the
// value of a pursuit in which the robot gains one cell on the opponent only when it stays
// (probability 0.2): d / 0.2 steps at -1, then +10, d being the shortest-path distance on the
// current map. The optimal value of the fully observed problem, V*(robot, opponent) (value
// iteration), is kept as fully_observed_value but is not the leaf value: it assumes the robot
// knows the opponent's cell at every step and corners it, so its average over a node's particles
// does not pay for not knowing where the opponent is (with it, Tag at 1,000 episodes per step
// returned -8.73 ± 0.51 against -6.78 ± 0.59; README § POMDP solver). Both are recomputed after
// every map change.
//
// Map changes (grid_changes.hpp, TAPIR's Tag change file): every cell of the 10x5 grid has an
// index, the 29 cells of the standard map first (0..28, the same as without changes), the 21
// walls after them; apply() makes cells blocked or free. TAPIR's (row, column) is (4 - y, x):
// its row 0 is the top of the room.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "crossplan/core/error.hpp"
#include "crossplan/pomdp/problems/grid_changes.hpp"
#include "crossplan/pomdp/revision.hpp"

#include "crossplan/core/rng.hpp"
#include "crossplan/pomdp/model.hpp"

namespace crossplan::pomdp::problems {

class Tag {
 public:
  static constexpr int kCells = 29;      // free cells of the standard map (indices 0..28)
  static constexpr int kGridCells = 50;  // every cell of the 10x5 grid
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
    for (int pass = 0; pass < 2; ++pass) {  // standard free cells first, then the walls
      for (int y = 0; y < kRows; ++y) {
        for (int x = 0; x < kColumns; ++x) {
          const bool standard = y < 2 || (x >= 5 && x <= 7);
          if (standard == (pass == 0)) {
            index_[y][x] = n;
            x_[n] = x;
            y_[n] = y;
            free_[n] = standard;
            ++n;
          }
        }
      }
    }
    rebuild();
  }

  // Applies one obstacle change (TAPIR's (row, column) = (4 - y, x)) and recomputes the moves
  // and V*. Throws core::Error if the rectangle leaves the grid.
  void apply(const GridChange& change) {
    for_each_cell(change, [&](int c) { free_[c] = !change.add; });
    rebuild();
  }

  // What `change` does to a state: kTransition if the robot or the opponent is in or next to a
  // changed cell (their moves changed), else kUnchanged. V* changes everywhere with the map;
  // leaf values of unaffected states are not revised (the heuristic is an estimate).
  StateChange affected(const GridChange& change, const State& s) const {
    bool near = false;
    for_each_cell(change, [&](int c) {
      const auto close = [&](int cell) {
        return std::abs(x_[cell] - x_[c]) + std::abs(y_[cell] - y_[c]) <= 1;
      };
      near = near || close(s.robot) || close(s.opponent);
    });
    return near ? StateChange::kTransition : StateChange::kUnchanged;
  }

  int num_actions() const { return 5; }
  static constexpr double discount() { return 0.95; }
  int cell_x(int c) const { return x_[c]; }
  int cell_y(int c) const { return y_[c]; }
  // The cell at (x, y), -1 if it is a wall (or an obstacle) now.
  int cell_at(int x, int y) const {
    return x < 0 || y < 0 || x >= kColumns || y >= kRows || !free_[index_[y][x]] ? -1
                                                                                 : index_[y][x];
  }
  // V*(robot, opponent) of the fully observed problem.
  double fully_observed_value(int robot, int opponent) const { return value_[robot][opponent]; }

  // Robot and opponent in two different random free cells (in one cell the robot would see it).
  State sample_initial_state(core::Rng& rng) const {
    const auto robot = free_list_[rng.below(static_cast<std::uint32_t>(free_count_))];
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
    return pursuit_[s.robot][s.opponent];
  }

  // The leaf heuristic (see the top) and the shortest-path distance it uses (moves through free
  // cells, see solve_pursuit; kGridCells if unreachable).
  double pursuit_value(int robot, int opponent) const { return pursuit_[robot][opponent]; }
  int distance(int a, int b) const { return distance_[a][b]; }
  static constexpr double kOpponentStayProbability = 0.2;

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

  // A uniformly drawn free cell other than `robot`.
  std::uint8_t other_cell(int robot, core::Rng& rng) const {
    const int others = free_[robot] ? free_count_ - 1 : free_count_;
    std::uint32_t i = rng.below(static_cast<std::uint32_t>(others));
    for (int k = 0; k < free_count_; ++k) {  // skip robot in the ordered free list
      if (free_list_[k] == robot) {
        return free_list_[i < static_cast<std::uint32_t>(k) ? i : i + 1];
      }
    }
    return free_list_[i];
  }

  int neighbour(int c, int dir) const {
    const int n = cell_at(x_[c] + kDx[dir], y_[c] + kDy[dir]);
    return n < 0 ? c : n;
  }

  template <class F>
  void for_each_cell(const GridChange& change, F&& f) const {
    if (change.row1 >= kRows || change.column1 >= kColumns) {
      throw core::Error("Tag change: rectangle (" + std::to_string(change.row0) + ", " +
                        std::to_string(change.column0) + ") (" + std::to_string(change.row1) +
                        ", " + std::to_string(change.column1) + ") leaves the 5x10 grid");
    }
    for (int row = change.row0; row <= change.row1; ++row) {
      for (int column = change.column0; column <= change.column1; ++column) {
        f(index_[kRows - 1 - row][column]);
      }
    }
  }

  // Free list, moves, opponent moves and V* of the current map.
  void rebuild() {
    free_count_ = 0;
    for (int c = 0; c < kGridCells; ++c) {
      if (free_[c]) {
        free_list_[free_count_++] = static_cast<std::uint8_t>(c);
      }
    }
    if (free_count_ < 2) {
      throw core::Error("Tag: the map needs at least two free cells");
    }
    for (int c = 0; c < kGridCells; ++c) {
      for (int a = 0; a < 4; ++a) {
        move_[c][a] = static_cast<std::uint8_t>(neighbour(c, a));
      }
    }
    for (int r = 0; r < kGridCells; ++r) {
      for (int o = 0; o < kGridCells; ++o) {
        build_opponent_moves(r, o);
      }
    }
    solve_fully_observed();
    solve_pursuit();
  }

  // distance_ by breadth-first search over the moves (they lead into free cells only, so an
  // agent inside an obstacle may step out of it but none walks through one); a target inside an
  // obstacle is one step beyond its nearest free neighbour. Then pursuit_.
  void solve_pursuit() {
    for (int from = 0; from < kGridCells; ++from) {
      std::array<int, kGridCells> queue{};
      distance_[from].fill(kGridCells);
      distance_[from][from] = 0;
      int head = 0;
      int tail = 0;
      queue[tail++] = from;
      while (head < tail) {
        const int c = queue[head++];
        for (int a = 0; a < 4; ++a) {
          const int n = move_[c][a];
          if (distance_[from][n] > distance_[from][c] + 1) {
            distance_[from][n] = distance_[from][c] + 1;
            queue[tail++] = n;
          }
        }
      }
      for (int to = 0; to < kGridCells; ++to) {
        for (int a = 0; !free_[to] && a < 4; ++a) {
          distance_[from][to] = std::min(distance_[from][to], distance_[from][move_[to][a]] + 1);
        }
      }
      for (int to = 0; to < kGridCells; ++to) {
        const double steps = distance_[from][to] / kOpponentStayProbability;
        const double reach = std::pow(discount(), steps);
        pursuit_[from][to] = -(1.0 - reach) / (1.0 - discount()) + reach * kTagReward;
      }
    }
  }

  void build_opponent_moves(int r, int o) {
    std::array<double, kGridCells> p{};
    p[o] += kOpponentStayProbability;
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
    m = OpponentMoves{};
    double total = 0.0;
    for (int c = 0; c < kGridCells; ++c) {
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

  // Value iteration on the fully observed problem (every robot and opponent cell, also inside an
  // obstacle, which an agent may leave) to a 1e-10 fixed point.
  void solve_fully_observed() {
    for (auto& row : value_) {
      row.fill(0.0);
    }
    for (double change = 1.0; change > 1e-10;) {
      change = 0.0;
      for (int r = 0; r < kGridCells; ++r) {
        for (int o = 0; o < kGridCells; ++o) {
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
  std::array<int, kGridCells> x_{};
  std::array<int, kGridCells> y_{};
  std::array<bool, kGridCells> free_{};
  std::array<std::uint8_t, kGridCells> free_list_{};  // the free cells in index order
  int free_count_ = 0;
  std::array<std::array<std::uint8_t, 4>, kGridCells> move_{};
  std::array<std::array<OpponentMoves, kGridCells>, kGridCells> opponent_{};
  std::array<std::array<double, kGridCells>, kGridCells> value_{};
  std::array<std::array<int, kGridCells>, kGridCells> distance_{};
  std::array<std::array<double, kGridCells>, kGridCells> pursuit_{};
};

}  // namespace crossplan::pomdp::problems
