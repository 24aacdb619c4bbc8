// Bellman backups over a known model p(s', r | s, a), for dynamic programming.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <rl/sdk.hpp>
#include <vector>

namespace rl::tabular {

using Mdp = sdk::TabularMdp;

// Checks that every (s, a) has outcomes, next states inside the model and
// probabilities that are non-negative and sum to 1; throws
// rl::sdk::invalid_argument naming `agent` and the first bad pair.
void validate_model(const char* agent, const Mdp& mdp);

// q(s, a) = Σ_{s', r} p(s', r | s, a) [r + γ v(s')]   (S&B eq. 4.6),
// with no bootstrap from an outcome that ends the episode (v(terminal) = 0).
inline double expected_return(const Mdp& mdp, const std::vector<double>& v, uint64_t s, uint64_t a,
                              double gamma) {
  double q = 0.0;
  for (const rl_model_outcome_t& o : mdp.at(s, a))
    q += o.probability * (o.reward + (o.terminal ? 0.0 : gamma * v[o.next_state]));
  return q;
}

// Two action values closer than this count as tied: evaluation stops at a
// tolerance, so values that are equal in exact arithmetic differ in the last
// digits.
inline double tie_tolerance(double q) { return 1e-9 * std::max(1.0, std::abs(q)); }

// argmax_a q(s, a) from v; (near-)ties go to the lowest action index.
uint64_t greedy_action(const Mdp& mdp, const std::vector<double>& v, uint64_t s, double gamma);

// max_a q(s, a) from v   (the backup of S&B eq. 4.10).
double best_return(const Mdp& mdp, const std::vector<double>& v, uint64_t s, double gamma);

// The greedy policy of every state.
std::vector<int64_t> greedy_policy(const Mdp& mdp, const std::vector<double>& v, double gamma);

}  // namespace rl::tabular
