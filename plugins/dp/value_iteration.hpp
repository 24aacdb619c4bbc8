// Value iteration, for estimating π ≈ π* (S&B section 4.4).
#pragma once

#include "planning_agent.hpp"

namespace rl::dp {

// Sweeps V(s) ← max_a Σ_{s',r} p(s', r | s, a) [r + γ V(s')] (S&B eq. 4.10)
// in place until a sweep changes no value by θ or more, or `max_sweeps`.
Sweeps value_iteration(const Mdp& mdp, double gamma, double theta, uint64_t max_sweeps,
                       std::vector<double>& v);

// The `value_iteration` agent: plans, then acts greedily with respect to V
// (ties: lowest action index).
class ValueIteration : public PlanningAgent {
 public:
  ValueIteration(const sdk::Params& params, const sdk::Space& observation, const sdk::Space& action,
                 const sdk::Host& host, uint64_t seed);
};

}  // namespace rl::dp
