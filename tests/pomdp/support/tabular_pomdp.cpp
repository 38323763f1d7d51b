#include "pomdp/support/tabular_pomdp.hpp"

#include <algorithm>

namespace crossplan::pomdp::testing {
namespace {

std::vector<double> random_distribution(int n, core::Rng& rng) {
  std::vector<double> p(static_cast<std::size_t>(n));
  double sum = 0.0;
  for (double& v : p) {
    v = 0.05 + rng.uniform();
    sum += v;
  }
  for (double& v : p) {
    v /= sum;
  }
  return p;
}

}  // namespace

TabularPomdp TabularPomdp::random(int states, int actions, int observations, std::uint64_t seed) {
  core::Rng rng(seed);
  TabularPomdp p;
  p.states = states;
  p.actions = actions;
  p.observations = observations;
  p.transition.resize(static_cast<std::size_t>(actions));
  p.observation.resize(static_cast<std::size_t>(actions));
  for (int a = 0; a < actions; ++a) {
    for (int s = 0; s < states; ++s) {
      p.transition[a].push_back(random_distribution(states, rng));
      p.observation[a].push_back(random_distribution(observations, rng));
    }
  }
  p.reward.assign(static_cast<std::size_t>(states), std::vector<double>(actions));
  for (auto& row : p.reward) {
    for (double& r : row) {
      r = rng.uniform();
    }
  }
  p.initial = random_distribution(states, rng);
  return p;
}

TabularPomdp TabularPomdp::tiger(double accuracy) {
  // States: 0 tiger left, 1 tiger right. Actions: listen, open left, open right.
  // Observations: hear left, hear right, nothing.
  TabularPomdp p;
  p.states = 2;
  p.actions = 3;
  p.observations = 3;
  p.transition = {{{1, 0}, {0, 1}}, {{0.5, 0.5}, {0.5, 0.5}}, {{0.5, 0.5}, {0.5, 0.5}}};
  p.observation = {{{accuracy, 1 - accuracy, 0}, {1 - accuracy, accuracy, 0}},
                   {{0, 0, 1}, {0, 0, 1}},
                   {{0, 0, 1}, {0, 0, 1}}};
  p.reward = {{-1, -100, 10}, {-1, 10, -100}};
  p.initial = {0.5, 0.5};
  return p;
}

std::vector<double> TabularPomdp::update(const std::vector<double>& belief, int a, int o) const {
  std::vector<double> next(static_cast<std::size_t>(states), 0.0);
  double total = 0.0;
  for (int s = 0; s < states; ++s) {
    for (int n = 0; n < states; ++n) {
      const double w = belief[s] * transition[a][s][n] * observation[a][n][o];
      next[n] += w;
      total += w;
    }
  }
  if (total <= 0.0) {
    return {};
  }
  for (double& v : next) {
    v /= total;
  }
  return next;
}

std::vector<double> TabularPomdp::exact_q(const std::vector<double>& belief, int horizon,
                                          double discount) const {
  std::vector<double> q(static_cast<std::size_t>(actions), 0.0);
  for (int a = 0; a < actions; ++a) {
    for (int s = 0; s < states; ++s) {
      q[a] += belief[s] * reward[s][a];
    }
    if (horizon <= 1) {
      continue;
    }
    for (int o = 0; o < observations; ++o) {
      double p_o = 0.0;
      for (int s = 0; s < states; ++s) {
        for (int n = 0; n < states; ++n) {
          p_o += belief[s] * transition[a][s][n] * observation[a][n][o];
        }
      }
      if (p_o <= 0.0) {
        continue;
      }
      const auto next_q = exact_q(update(belief, a, o), horizon - 1, discount);
      q[a] += discount * p_o * *std::max_element(next_q.begin(), next_q.end());
    }
  }
  return q;
}

}  // namespace crossplan::pomdp::testing
