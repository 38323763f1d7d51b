#pragma once
// Test oracle: every (b, a) and belief-node statistic of an AbtSolver recomputed from its live
// stored episodes (mean backup sums; the max parts: tests/pomdp/max_backup_test.cpp).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "crossplan/pomdp/abt_solver.hpp"

namespace crossplan::pomdp::testing {

template <class Solver>
void expect_statistics_match_episodes(const Solver& solver, double discount) {
  const auto& tree = solver.tree();
  const auto& store = solver.episodes();
  std::vector<double> sums(tree.action_count(), 0.0);
  std::vector<unsigned> counts(tree.action_count(), 0);
  std::vector<unsigned> node_visits(tree.size(), 0);
  for (std::size_t e = 0; e < store.episode_count(); ++e) {
    const Episode& ep = store.episode(e);
    if (ep.end == EpisodeEnd::kDeleted) {
      continue;
    }
    double value = ep.leaf_value;
    for (std::uint32_t i = ep.size - 1; i-- > 0;) {
      const auto& entry = store.entry(ep, i);
      ASSERT_GE(entry.action, 0);
      value = entry.reward + discount * value;
      const auto id =
          tree.belief(entry.node).first_action + static_cast<std::uint32_t>(entry.action);
      sums[id] += value;
      ++counts[id];
      ++node_visits[entry.node];
    }
    ASSERT_EQ(store.entry(ep, ep.size - 1).action, -1);
  }
  for (std::uint32_t id = 0; id < tree.action_count(); ++id) {
    ASSERT_EQ(tree.action(id).visits, counts[id]) << "action node " << id;
    ASSERT_NEAR(tree.action(id).return_sum, sums[id], 1e-9 * (1.0 + std::abs(sums[id])))
        << "action node " << id;
  }
  for (std::uint32_t node = 0; node < tree.size(); ++node) {
    ASSERT_EQ(tree.belief(node).visits, node_visits[node]) << "belief node " << node;
  }
}

}  // namespace crossplan::pomdp::testing
