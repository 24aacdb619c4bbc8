// The ε-greedy policy derived from q (S&B section 2.2, 5.4, 6.4):
//   π(a|s) = 1 − ε + ε/|A|  for the greedy action,  ε/|A|  for every other.
// It is ε-soft, so it serves on-policy Monte Carlo control as well as TD.
#pragma once

#include <cstdint>
#include <rl/sdk/random.hpp>
#include <rl/tabular/q_table.hpp>

namespace rl::tabular {

// Samples from π(·|s): one draw decides between exploring and exploiting,
// a second (only when exploring) picks a uniform action.
inline uint64_t epsilon_greedy(const QTable& q, uint64_t s, double epsilon, sdk::Rng& rng) {
  if (rng.uniform() < epsilon) return rng.below(q.actions());
  return q.greedy(s);
}

// Σ_a π(a|s) q(s, a) = (1 − ε) max_a q(s, a) + ε · mean_a q(s, a)
// (the expectation in S&B eq. 6.9).
inline double epsilon_greedy_expectation(const QTable& q, uint64_t s, double epsilon) {
  const double* row = q.row(s);
  double sum = 0.0;
  for (uint64_t a = 0; a < q.actions(); ++a) sum += row[a];
  return (1.0 - epsilon) * q.max(s) + epsilon * sum / static_cast<double>(q.actions());
}

}  // namespace rl::tabular
