#pragma once
// The ABT tree between two planning periods (issue 12; planner.reuse). After the filter update,
// before plan():
//   - same tracked vehicles: AbtSolver::advance with the applied action, the belief's
//     observation and its posterior; with reuse = revise, stored episodes whose vehicles drive on
//     a path the posterior no longer holds are then deleted (AbtSolver::revise; ImpossiblePaths);
//   - tracked set changed: with reuse = revise, AbtSolver::advance_remapped across the change
//     (model/tracked_set_change.hpp: removed vehicles' slots dropped and the episodes they took
//     part in re-simulated from there; new vehicles sampled from the posterior, the kept episodes
//     re-simulated from the new root); with reuse = rebuild (the old behaviour) a new tree;
//   - first period, or nothing kept: a new tree from the posterior.
// The step reports honestly whether planning starts from an empty tree: besides an explicit new
// tree (reset), advance and advance_remapped can keep no stored episode (the observation's key
// matches no child of the applied action, or every kept episode was deleted); that is an empty
// start (TreeStep::empty_start). summary.json counts both in tree_resets, the latter also in
// tree_empty_starts.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "crossplan/model/belief.hpp"
#include "crossplan/model/intersection_model.hpp"
#include "crossplan/pomdp/abt_solver.hpp"
#include "crossplan/sim/planner_config.hpp"

namespace crossplan::sim {

struct TreeStep {
  bool reset = false;              // a new tree (counted in tree_resets)
  bool empty_start = false;        // reuse tried, but the new root holds no stored episode
  bool approximate_match = false;  // advanced to the nearest child (no child had the key)
  bool revised = false;            // advance_remapped across a tracked-set change
  std::size_t episodes_kept = 0;   // stored episodes through the new root (kept or deleted)
  std::size_t episodes_revised = 0;
  std::size_t episodes_deleted = 0;
};

// `last_action`: the action applied since the previous period (nullopt on the first);
// `last_tracked`: the belief's tracked ids then.
TreeStep advance_tree(pomdp::AbtSolver<model::IntersectionModel>& solver, TreeReuse reuse,
                      std::optional<pomdp::Action> last_action,
                      const std::vector<std::string>& last_tracked, const model::Belief& belief);

}  // namespace crossplan::sim
