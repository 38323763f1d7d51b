// AbtSolver mechanics: action selection, budgets, leaf values, tree reuse, replenishment,
// determinism, and configuration errors.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/support/thrown_message.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/pomdp/abt_solver.hpp"
#include "crossplan/pomdp/problems/tiger.hpp"
#include "pomdp/support/tabular_pomdp.hpp"

namespace crossplan::pomdp {
namespace {

using problems::Tiger;

// A deterministic multi-armed bandit: one state, action a pays rewards[a], one observation.
// Optionally an illegal action, a constant leaf heuristic and a terminal action.
struct Bandit {
  using State = int;
  using Observation = int;
  using ObservationKey = int;
  std::vector<double> rewards;
  int illegal = -1;
  int terminal_action = -1;

  int num_actions() const { return static_cast<int>(rewards.size()); }
  State sample_initial_state(core::Rng& /*rng*/) const { return 0; }
  StepResult<State, Observation> step(const State& s, Action a, core::Rng& /*rng*/) const {
    return {s, 0, rewards[static_cast<std::size_t>(a)], a == terminal_action};
  }
  ObservationKey observation_key(Observation o) const { return o; }
  bool is_legal(const State& /*s*/, Action a) const { return a != illegal; }
};

struct BanditWithHeuristic : Bandit {
  double leaf = 0.0;
  double heuristic_value(const State& /*s*/, core::Rng& /*rng*/) const { return leaf; }
};

// Every observation is new (a counter): each step creates a new belief node.
struct Chain {
  using State = int;
  using Observation = int;
  using ObservationKey = int;
  int num_actions() const { return 2; }
  State sample_initial_state(core::Rng& /*rng*/) const { return 0; }
  StepResult<State, Observation> step(const State& s, Action /*a*/, core::Rng& rng) const {
    return {s + 1, static_cast<int>(rng.below(1000000)), 1.0, false};
  }
  ObservationKey observation_key(Observation o) const { return o; }
};

// A model whose particle generator never succeeds; counts its calls.
struct NeverGenerates {
  using State = int;
  using Observation = int;
  using ObservationKey = int;
  mutable int calls = 0;
  int num_actions() const { return 2; }
  State sample_initial_state(core::Rng& /*rng*/) const { return 0; }
  StepResult<State, Observation> step(const State& s, Action /*a*/, core::Rng& /*rng*/) const {
    return {s, 0, 0.0, false};
  }
  ObservationKey observation_key(Observation o) const { return o; }
  std::optional<State> generate_particle(Action /*a*/, const Observation& /*o*/,
                                         core::Rng& /*rng*/) const {
    ++calls;
    return std::nullopt;
  }
};

// Action 1 pays more but is legal only in state 0; the root belief mixes states 0 and 1.
struct StateDependentLegality {
  using State = int;
  using Observation = int;
  using ObservationKey = int;
  int num_actions() const { return 2; }
  State sample_initial_state(core::Rng& rng) const { return static_cast<int>(rng.below(2)); }
  StepResult<State, Observation> step(const State& s, Action a, core::Rng& /*rng*/) const {
    return {s, 0, a == 1 ? 10.0 : 1.0, false};
  }
  ObservationKey observation_key(Observation o) const { return o; }
  bool is_legal(const State& s, Action a) const { return a == 0 || s == 0; }
};

static_assert(Model<Bandit> && HasLegality<Bandit> && !HasHeuristic<Bandit>);
static_assert(HasHeuristic<BanditWithHeuristic>);
static_assert(HasParticleGenerator<NeverGenerates> && !HasParticleGenerator<Tiger>);

SolverConfig base_config(int episodes, int horizon = 1) {
  SolverConfig config;
  config.episodes_per_step = episodes;
  config.horizon = horizon;
  config.ucb_c = 1.0;
  config.particles = 10;
  config.seed = 5;
  return config;
}

int total_visits(const PlanResult& result) {
  int sum = 0;
  for (const auto& st : result.actions) {
    sum += st.visits;
  }
  return sum;
}

TEST(AbtSolver, TriesEveryLegalActionOnceBeforeRepeatingAny) {
  Bandit bandit{{0.1, 0.9, 0.3, 0.2, 0.5}};
  bandit.illegal = 3;
  AbtSolver<Bandit> solver(bandit, base_config(4));
  const PlanResult result = solver.plan();
  for (const auto& st : result.actions) {
    EXPECT_EQ(st.visits, st.action == 3 ? 0 : 1) << "action " << st.action;
  }
  EXPECT_EQ(result.action, 1);
  EXPECT_DOUBLE_EQ(result.value, 0.9);
}

TEST(AbtSolver, ChosenActionIsLegalInEveryRootParticle) {
  const StateDependentLegality model;
  AbtSolver<StateDependentLegality> solver(model, base_config(200));
  const PlanResult mixed = solver.plan();
  EXPECT_GT(mixed.actions[1].visits, 0);
  EXPECT_GT(mixed.actions[1].q_value, mixed.actions[0].q_value);
  EXPECT_EQ(mixed.action, 0);
  solver.reset({0, 0, 0});
  EXPECT_EQ(solver.plan().action, 1);
}

TEST(AbtSolver, UntriedActionsComeInRandomOrder) {
  const Bandit bandit{{0.0, 0.0, 0.0, 0.0}};
  std::set<int> first_actions;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    SolverConfig config = base_config(1);
    config.seed = seed;
    AbtSolver<Bandit> solver(bandit, config);
    for (const auto& st : solver.plan().actions) {
      if (st.visits == 1) {
        first_actions.insert(st.action);
      }
    }
  }
  EXPECT_EQ(first_actions.size(), 4u);
}

// After the untried phase, selection is UCB1: compare the visit counts with a reference UCB1
// on the same deterministic rewards (ties -> lowest id, as documented).
TEST(AbtSolver, FollowsUcb1OnceAllActionsAreTried) {
  const std::vector<double> rewards = {0.2, 0.6, 0.5};
  constexpr double kC = 0.7;
  constexpr int kEpisodes = 3000;
  std::vector<double> sum(3, 0.0);
  std::vector<int> n(3, 0);
  for (int a = 0; a < 3; ++a) {
    sum[a] += rewards[a];
    n[a] = 1;
  }
  for (int t = 3; t < kEpisodes; ++t) {
    int best = 0;
    double best_score = -1e300;
    for (int a = 0; a < 3; ++a) {
      const double score = sum[a] / n[a] + kC * std::sqrt(std::log(static_cast<double>(t)) / n[a]);
      if (score > best_score) {
        best = a;
        best_score = score;
      }
    }
    sum[best] += rewards[best];
    ++n[best];
  }
  const Bandit bandit{rewards};
  SolverConfig config = base_config(kEpisodes);
  config.ucb_c = kC;
  AbtSolver<Bandit> solver(bandit, config);
  const PlanResult result = solver.plan();
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(result.actions[a].visits, n[a]) << "action " << a;
  }
  EXPECT_GT(n[2], 10);  // the reference really explores
}

TEST(AbtSolver, ZeroExplorationExploitsTheBestArm) {
  const Bandit bandit{{0.1, 0.5, 0.3}};
  SolverConfig config = base_config(100);
  config.ucb_c = 0.0;
  AbtSolver<Bandit> solver(bandit, config);
  const PlanResult result = solver.plan();
  EXPECT_EQ(result.actions[0].visits, 1);
  EXPECT_EQ(result.actions[1].visits, 98);
  EXPECT_EQ(result.actions[2].visits, 1);
}

TEST(AbtSolver, LeafHeuristicIsDiscountedAtTheHorizon) {
  BanditWithHeuristic bandit;
  bandit.rewards = {1.0, 2.0};
  bandit.leaf = 8.0;
  SolverConfig config = base_config(50, 1);
  config.discount = 0.5;
  AbtSolver<BanditWithHeuristic> solver(bandit, config);
  const PlanResult result = solver.plan();
  // Every episode: r_a + 0.5 * 8.
  EXPECT_EQ(result.action, 1);
  EXPECT_NEAR(result.actions[0].q_value, 5.0, 1e-12);
  EXPECT_NEAR(result.actions[1].q_value, 6.0, 1e-12);
}

TEST(AbtSolver, TerminalStatesEndEpisodesWithoutLeafValue) {
  BanditWithHeuristic bandit;
  bandit.rewards = {3.0, 1.0};
  bandit.terminal_action = 0;
  bandit.leaf = 10.0;
  AbtSolver<BanditWithHeuristic> solver(bandit, base_config(40, 1));
  const PlanResult result = solver.plan();
  EXPECT_NEAR(result.actions[0].q_value, 3.0, 1e-12);   // terminal: no leaf value
  EXPECT_NEAR(result.actions[1].q_value, 11.0, 1e-12);  // 1 + leaf 10
  EXPECT_EQ(result.action, 1);
}

TEST(AbtSolver, BudgetIsTheEpisodeCount) {
  const Tiger tiger;
  SolverConfig config = base_config(1234, 4);
  config.deadline_ms = 1e9;  // both budgets: the episode count binds
  AbtSolver<Tiger> solver(tiger, config);
  const PlanResult first = solver.plan();
  EXPECT_EQ(first.episodes, 1234);
  EXPECT_EQ(total_visits(first), 1234);
  const PlanResult second = solver.plan();
  EXPECT_EQ(second.episodes, 1234);
  EXPECT_EQ(total_visits(second), 2468);  // the tree accumulates
  EXPECT_GT(second.belief_nodes, 1u);
  EXPECT_EQ(second.belief_nodes, solver.tree_size());
}

TEST(AbtSolver, DeadlineOnlyBudgetRunsAtLeastOneEpisode) {
  const Tiger tiger;
  SolverConfig config = base_config(0, 4);
  config.deadline_ms = 1.0;
  AbtSolver<Tiger> solver(tiger, config);
  const PlanResult result = solver.plan();
  EXPECT_GE(result.episodes, 1);
  EXPECT_EQ(total_visits(result), result.episodes);
}

TEST(AbtSolver, NodeExpansionCreatesAtMostOneNodePerEpisode) {
  const Chain chain;
  SolverConfig config = base_config(500, 10);
  config.mode = EpisodeMode::kNodeExpansion;
  AbtSolver<Chain> expanding(chain, config);
  EXPECT_EQ(expanding.plan().belief_nodes, 501u);
  config.mode = EpisodeMode::kFullDepth;
  AbtSolver<Chain> full(chain, config);
  EXPECT_EQ(full.plan().belief_nodes, 5001u);
}

TEST(AbtSolver, TreeReuseKeepsTheChildStatistics) {
  const Tiger tiger;
  SolverConfig config = base_config(5000, 4);
  config.ucb_c = 100.0;
  AbtSolver<Tiger> solver(tiger, config);
  solver.plan();
  const std::size_t size_before = solver.tree_size();
  const auto child = solver.child_statistics(Tiger::kListen, Tiger::kHearLeft);
  ASSERT_TRUE(child.has_value());
  EXPECT_GT((*child)[Tiger::kListen].visits, 100);
  solver.advance(Tiger::kListen, Tiger::kHearLeft);
  const auto root = solver.root_statistics();
  ASSERT_EQ(root.size(), child->size());
  // The same episodes (their Q̂ change: they are continued to the full horizon, see below).
  for (std::size_t a = 0; a < root.size(); ++a) {
    EXPECT_EQ(root[a].visits, (*child)[a].visits);
  }
  // (The kept subtree has grown by one level: its episodes were continued to depth N.)
  EXPECT_NE(solver.tree_size(), size_before);
  EXPECT_GT(solver.tree_size(), 1u);
  // The kept subtree grows on: the next plan adds exactly its episodes.
  int before = 0;
  for (const auto& st : root) {
    before += st.visits;
  }
  EXPECT_EQ(total_visits(solver.plan()), before + 5000);
}

// A corridor: one state sequence, one observation, reward -1 per step, leaf value -10: every
// episode of horizon N returns exactly -(1 - γ^N) / (1 - γ) + γ^N (-10), whatever it does.
struct Corridor {
  using State = int;
  using Observation = int;
  using ObservationKey = int;
  int num_actions() const { return 2; }
  State sample_initial_state(core::Rng& /*rng*/) const { return 0; }
  StepResult<State, Observation> step(const State& s, Action /*a*/, core::Rng& /*rng*/) const {
    return {s + 1, 0, -1.0, false};
  }
  ObservationKey observation_key(Observation o) const { return o; }
  double heuristic_value(const State& /*s*/, core::Rng& /*rng*/) const { return -10.0; }
};

// Issue 8 item 3: after advance, the kept episodes covered only N - 1 steps from the new root
// (reused Q̂ biased upwards here by one step's cost); they are continued to depth N.
TEST(AbtSolver, ReusedStatisticsCoverTheSameHorizonAsFreshOnes) {
  const Corridor corridor;
  SolverConfig config = base_config(400, 5);
  config.discount = 0.9;
  const double g5 = std::pow(0.9, 5);
  const double exact = -(1.0 - g5) / (1.0 - 0.9) + g5 * -10.0;
  AbtSolver<Corridor> solver(corridor, config);
  const PlanResult fresh = solver.plan();
  for (const auto& st : fresh.actions) {
    EXPECT_NEAR(st.q_value, exact, 1e-9) << "action " << st.action;
  }
  for (int step = 0; step < 3; ++step) {
    solver.advance(fresh.action, 0);
    for (const auto& st : solver.root_statistics()) {
      ASSERT_GT(st.visits, 0);
      EXPECT_NEAR(st.q_value, exact, 1e-9) << "kept, step " << step << ", action " << st.action;
    }
    for (const auto& st : solver.plan().actions) {
      EXPECT_NEAR(st.q_value, exact, 1e-9) << "replanned, step " << step;
    }
  }
}

TEST(AbtSolver, AdvanceWithAPosteriorKeepsTheTreeAndTakesTheParticles) {
  const Tiger tiger;
  SolverConfig config = base_config(3000, 4);
  config.ucb_c = 100.0;
  AbtSolver<Tiger> solver(tiger, config);
  solver.plan();
  const auto child = solver.child_statistics(Tiger::kListen, Tiger::kHearLeft);
  ASSERT_TRUE(child.has_value());
  const std::vector<Tiger::State> posterior(7, Tiger::State{true});
  EXPECT_EQ(solver.advance(Tiger::kListen, Tiger::kHearLeft, posterior), BeliefStatus::kOk);
  EXPECT_EQ(solver.root_particles(), posterior);
  EXPECT_EQ(solver.root_statistics()[Tiger::kListen].visits, (*child)[Tiger::kListen].visits);
  EXPECT_EQ(solver.advance(Tiger::kListen, Tiger::kHearLeft, {}), BeliefStatus::kEmpty);
}

TEST(AbtSolver, AdvanceToAnUnknownChildStartsAFreshTree) {
  const Tiger tiger;
  AbtSolver<Tiger> solver(tiger, base_config(50, 4));
  solver.plan();
  EXPECT_FALSE(solver.child_statistics(Tiger::kOpenLeft, Tiger::kHearLeft).has_value());
  const std::vector<Tiger::State> posterior(3, Tiger::State{false});
  EXPECT_EQ(solver.advance(Tiger::kOpenLeft, Tiger::kHearLeft, posterior), BeliefStatus::kOk);
  EXPECT_EQ(solver.tree_size(), 1u);
  for (const auto& st : solver.root_statistics()) {
    EXPECT_EQ(st.visits, 0);
  }
  EXPECT_EQ(solver.plan().episodes, 50);
}

TEST(AbtSolver, ReplenishesByRejectionToThePosterior) {
  const Tiger tiger;
  SolverConfig config = base_config(3, 2);
  config.particles = 4000;
  config.replenish_attempts = 100000;
  AbtSolver<Tiger> solver(tiger, config);
  solver.plan();
  EXPECT_EQ(solver.advance(Tiger::kListen, Tiger::kHearLeft), BeliefStatus::kReplenished);
  const auto& particles = solver.root_particles();
  ASSERT_EQ(particles.size(), 4000u);
  int left = 0;
  for (const auto& p : particles) {
    left += p.tiger_left ? 1 : 0;
  }
  // Posterior P(left | hear left) = 0.85; binomial sd 0.0056.
  EXPECT_NEAR(left / 4000.0, 0.85, 0.03);
}

TEST(AbtSolver, EnoughParticlesNeedNoReplenishment) {
  const Tiger tiger;
  SolverConfig config = base_config(3000, 3);
  config.particles = 50;
  AbtSolver<Tiger> solver(tiger, config);
  solver.plan();
  EXPECT_EQ(solver.advance(Tiger::kListen, Tiger::kHearRight), BeliefStatus::kOk);
  EXPECT_GE(solver.root_particles().size(), 50u);
}

TEST(AbtSolver, NodeParticleCapKeepsTheFirstArrivals) {
  const Tiger tiger;
  SolverConfig config = base_config(2000, 3);
  config.particles = 3;
  AbtSolver<Tiger> unlimited(tiger, config);
  unlimited.plan();
  unlimited.advance(Tiger::kListen, Tiger::kHearLeft);
  EXPECT_GT(unlimited.root_particles().size(), 100u);
  config.max_node_particles = 5;
  AbtSolver<Tiger> capped(tiger, config);
  capped.plan();
  EXPECT_EQ(capped.advance(Tiger::kListen, Tiger::kHearLeft), BeliefStatus::kOk);
  EXPECT_EQ(capped.root_particles().size(), 5u);
}

TEST(AbtSolver, ImpossibleObservationEndsWithAnEmptyBelief) {
  const Tiger tiger;
  SolverConfig config = base_config(200, 3);
  config.replenish_attempts = 5000;
  AbtSolver<Tiger> solver(tiger, config);
  solver.plan();
  // Listening never yields "nothing": rejection must give up after its attempts.
  EXPECT_EQ(solver.advance(Tiger::kListen, Tiger::kNothing), BeliefStatus::kEmpty);
  EXPECT_TRUE(solver.root_particles().empty());
  EXPECT_STREQ(to_string(BeliefStatus::kEmpty), "empty");
  EXPECT_THROW(solver.plan(), core::Error);
  // The caller can supply a belief and go on.
  solver.set_root_particles({Tiger::State{true}, Tiger::State{false}});
  EXPECT_EQ(solver.plan().episodes, 200);
}

TEST(AbtSolver, GeneratorAttemptsAreBounded) {
  const NeverGenerates model;
  SolverConfig config = base_config(10, 2);
  config.replenish_attempts = 777;
  AbtSolver<NeverGenerates> solver(model, config);
  solver.plan();
  EXPECT_EQ(solver.advance(0, 1), BeliefStatus::kEmpty);
  EXPECT_EQ(model.calls, 777);
}

TEST(AbtSolver, DeterministicForASeed) {
  const auto tables = testing::TabularPomdp::random(3, 3, 3, 99);
  const testing::TabularModel model(tables);
  SolverConfig config = base_config(3000, 4);
  config.particles = 100;
  const auto run = [&](std::uint64_t seed) {
    config.seed = seed;
    AbtSolver<testing::TabularModel> solver(model, config);
    std::vector<ActionStatistics> all;
    for (int step = 0; step < 3; ++step) {
      const PlanResult r = solver.plan();
      all.insert(all.end(), r.actions.begin(), r.actions.end());
      solver.advance(r.action, step % 3);
    }
    return all;
  };
  const auto a = run(1);
  const auto b = run(1);
  const auto c = run(2);
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].visits, b[i].visits);
    EXPECT_EQ(a[i].q_value, b[i].q_value);
    differs = differs || a[i].visits != c[i].visits || a[i].q_value != c[i].q_value;
  }
  EXPECT_TRUE(differs);
}

TEST(AbtSolver, RejectsBadActionsAndModels) {
  const Tiger tiger;
  AbtSolver<Tiger> solver(tiger, base_config(10, 2));
  EXPECT_THROW(solver.advance(3, Tiger::kHearLeft), core::Error);
  EXPECT_THROW(solver.advance(-1, Tiger::kHearLeft), core::Error);
  const Bandit empty{{}};
  EXPECT_THROW(AbtSolver<Bandit>(empty, base_config(10)), core::Error);
}

std::string error_of(const SolverConfig& config) {
  return test_support::thrown_message([&] { validate(config); });
}

TEST(SolverConfig, ValidateNamesTheBadField) {
  EXPECT_EQ(error_of(SolverConfig{}), "");
  const auto with = [](auto change) {
    SolverConfig c;
    change(c);
    return error_of(c);
  };
  EXPECT_NE(with([](SolverConfig& c) { c.episodes_per_step = -1; }).find("episodes_per_step"),
            std::string::npos);
  EXPECT_NE(with([](SolverConfig& c) { c.episodes_per_step = 0; }).find("no budget"),
            std::string::npos);
  EXPECT_EQ(with([](SolverConfig& c) {
              c.episodes_per_step = 0;
              c.deadline_ms = 10;
            }),
            "");
  EXPECT_NE(with([](SolverConfig& c) { c.deadline_ms = -1; }).find("deadline_ms"),
            std::string::npos);
  EXPECT_NE(with([](SolverConfig& c) { c.horizon = 0; }).find("horizon"), std::string::npos);
  EXPECT_NE(with([](SolverConfig& c) { c.ucb_c = -2; }).find("ucb_c"), std::string::npos);
  EXPECT_NE(with([](SolverConfig& c) { c.discount = 0; }).find("discount"), std::string::npos);
  EXPECT_NE(with([](SolverConfig& c) { c.discount = 1.5; }).find("discount"), std::string::npos);
  EXPECT_NE(with([](SolverConfig& c) { c.particles = 0; }).find("particles"), std::string::npos);
  EXPECT_NE(with([](SolverConfig& c) { c.replenish_attempts = -1; }).find("replenish_attempts"),
            std::string::npos);
  EXPECT_NE(with([](SolverConfig& c) { c.max_node_particles = -1; }).find("max_node_particles"),
            std::string::npos);
  const Tiger tiger;
  SolverConfig bad;
  bad.horizon = 0;
  EXPECT_THROW(AbtSolver<Tiger>(tiger, bad), core::Error);
}

}  // namespace
}  // namespace crossplan::pomdp
