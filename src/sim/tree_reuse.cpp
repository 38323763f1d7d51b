#include "crossplan/sim/tree_reuse.hpp"

#include <optional>

#include "crossplan/model/tracked_set_change.hpp"

namespace crossplan::sim {

namespace {

using Solver = pomdp::AbtSolver<model::IntersectionModel>;

// The old edge keys the tree is advanced along across a change of the tracked set, in the new
// layout (a new vehicle's cell 0): those of the children of (root, a) that agree with `now` on
// the kept vehicles; if none does, as advance() matches (planner.match_cells), the nearest child
// on the kept vehicles' cells within the match distance (with drivers' speed factors the kept
// vehicles' predicted cells spread, and an exact cell was often missing, so the tree started
// empty at every change). nullopt: no child is near enough.
std::optional<model::ObservationKey> kept_vehicles_key(const Solver& solver, pomdp::Action a,
                                                       const model::TrackedSetChange& change,
                                                       const model::ObservationKey& now) {
  model::ObservationKey target = now;
  for (std::size_t k = 0; k < change.old_slots().size(); ++k) {
    if (change.old_slots()[k] < 0) {
      target.cells[k] = 0u;
    }
  }
  const auto& tree = solver.tree();
  const auto first = tree.belief(0).first_action;
  if (first == Solver::Tree::kNone) {
    return std::nullopt;
  }
  std::optional<model::ObservationKey> best;
  double best_distance = solver.config().match_distance;
  for (auto c = tree.action(first + static_cast<std::uint32_t>(a)).first_child;
       c != Solver::Tree::kNone; c = tree.belief(c).next_sibling) {
    const model::ObservationKey mapped = change.map_key(tree.key(c));
    const double d = solver.model().key_distance(mapped, target);
    if (d == 0.0) {
      return mapped;
    }
    if (d <= best_distance && (!best || d < best_distance)) {
      best = mapped;
      best_distance = d;
    }
  }
  return best;
}

TreeStep across_change(Solver& solver, pomdp::Action last_action,
                       const std::vector<std::string>& last_tracked, const model::Belief& belief) {
  const model::TrackedSetChange change(last_tracked, belief.tracked_ids());
  std::vector<model::State> posterior = belief.particles();
  const model::ObservationKey now = solver.model().observation_key(belief.observation());
  const std::optional<model::ObservationKey> kept =
      kept_vehicles_key(solver, last_action, change, now);
  std::size_t donor = 0;  // new vehicles' slots: the posterior's particles in turn
  const pomdp::RevisionResult r = solver.advance_remapped(
      last_action,
      [&](const model::ObservationKey& key) { return kept && change.map_key(key) == *kept; },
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
