#include "crossplan/sim/tree_reuse.hpp"

#include "crossplan/model/tracked_set_change.hpp"

namespace crossplan::sim {

namespace {

using Solver = pomdp::AbtSolver<model::IntersectionModel>;

TreeStep across_change(Solver& solver, pomdp::Action last_action,
                       const std::vector<std::string>& last_tracked, const model::Belief& belief) {
  const model::TrackedSetChange change(last_tracked, belief.tracked_ids());
  std::vector<model::State> posterior = belief.particles();
  const model::ObservationKey now = solver.model().observation_key(belief.observation());
  std::size_t donor = 0;  // new vehicles' slots: the posterior's particles in turn
  const pomdp::RevisionResult r = solver.advance_remapped(
      last_action, [&](const model::ObservationKey& key) { return change.matches(key, now); },
      [&](const model::State& s) {
        return change.map_state(s, posterior[donor++ % posterior.size()]);
      },
      [&](const model::ObservationKey& key) { return change.map_key(key); },
      [&](const model::State& s) { return change.change(s); }, posterior);
  TreeStep step;
  step.revised = true;
  step.episodes_kept = r.episodes_checked;
  step.episodes_revised = r.episodes_revised;
  step.episodes_deleted = r.episodes_deleted;
  return step;
}

}  // namespace

TreeStep advance_tree(Solver& solver, TreeReuse reuse, std::optional<pomdp::Action> last_action,
                      const std::vector<std::string>& last_tracked, const model::Belief& belief) {
  TreeStep step;
  if (!last_action) {
    solver.reset(belief.particles());
    step.reset = true;
  } else if (belief.tracked_ids() == last_tracked) {
    solver.advance(*last_action, belief.observation(), belief.particles());
    step.approximate_match = solver.last_match().found && !solver.last_match().exact;
    if (reuse == TreeReuse::kRevise) {
      const model::ImpossiblePaths impossible(solver.root_particles());
      step.episodes_deleted =
          solver.revise([&](const model::State& s) { return impossible.change(s); })
              .episodes_deleted;
    }
  } else if (reuse == TreeReuse::kRevise) {
    step = across_change(solver, *last_action, last_tracked, belief);
  } else {
    solver.reset(belief.particles());
    step.reset = true;
  }
  // The root's visits count the stored episodes that take an action there.
  step.empty_start = !step.reset && solver.tree().belief(0).visits == 0;
  return step;
}

}  // namespace crossplan::sim
