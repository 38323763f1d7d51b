// Tree reuse after the safety shield overrode the planner (Policy::overridden, model/shield.hpp):
// abt advances its tree with the action the ego applied, not the one it had chosen, and plans from
// a new tree after an acceleration outside the action set. Oracle: a solver driven by hand
// through the same steps (same seed, same belief) gives the same decision.
#include <gtest/gtest.h>

#include "crossplan/sim/controller.hpp"
#include "crossplan/sim/tree_reuse.hpp"
#include "sim/support/roundabout_fixture.hpp"

namespace crossplan::sim {
namespace {

using Fixture = testing::RoundaboutFixture;
using Solver = pomdp::AbtSolver<model::IntersectionModel>;

PlannerConfig small_planner() {
  PlannerConfig planner;
  planner.episodes = 400;
  planner.particles = 60;
  return planner;
}

// Two periods: the policy decides, the shield replaces its action by `applied` (-1: outside the
// set, accel -3.5), the policy decides again; the reference solver is advanced by hand with what
// was applied. Returns the policy's second decision and the reference's plan.
struct TwoPeriods {
  PolicyDecision first;
  PolicyDecision second;
  pomdp::PlanResult reference;
};

TwoPeriods run(const Fixture& f, int applied) {
  const PlannerConfig planner = small_planner();
  const std::size_t k = f.other_path();
  model::Belief belief(f.model, planner.particles);
  core::Rng rng(3);
  const std::unique_ptr<Policy> policy = make_policy("abt", {f.model, planner, 7});
  Solver reference(f.model, solver_config(planner, 7));
  TwoPeriods out;
  belief.update(10.0, 8.0, 0.0, {f.on_path("a", k, 20.0, 6.0)}, rng);
  out.first = policy->decide({10.0, 8.0, belief});
  reference.reset(belief.particles());
  EXPECT_EQ(reference.plan().action, out.first.action);
  const std::vector<std::string> tracked = belief.tracked_ids();
  policy->overridden(applied);
  const double accel = applied >= 0 ? f.model.action_accel_mps2(applied) : -3.5;
  belief.update(14.0, 8.0, accel, {f.on_path("a", k, 23.0, 6.0)}, rng);
  out.second = policy->decide({14.0, 8.0, belief});
  const std::optional<pomdp::Action> last =
      applied >= 0 ? std::optional<pomdp::Action>(applied) : std::nullopt;
  advance_tree(reference, TreeReuse::kRevise, last, tracked, belief);
  out.reference = reference.plan();
  return out;
}

TEST(ShieldOverride, TheTreeIsAdvancedWithTheAppliedAction) {
  const Fixture f = Fixture::make();
  for (const int applied : {0, 1, 2, 3}) {
    const TwoPeriods r = run(f, applied);
    EXPECT_FALSE(r.second.tree_reset) << applied;
    EXPECT_EQ(r.second.action, r.reference.action) << applied;
    EXPECT_DOUBLE_EQ(r.second.value, r.reference.value) << applied;
  }
}

TEST(ShieldOverride, AnAccelerationOutsideTheSetPlansFromANewTree) {
  const Fixture f = Fixture::make();
  const TwoPeriods r = run(f, -1);
  EXPECT_TRUE(r.second.tree_reset);
  EXPECT_FALSE(r.second.tree_empty_start);
  EXPECT_EQ(r.second.action, r.reference.action);
  EXPECT_DOUBLE_EQ(r.second.value, r.reference.value);
}

}  // namespace
}  // namespace crossplan::sim
