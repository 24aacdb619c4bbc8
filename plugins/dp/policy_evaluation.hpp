// Iterative policy evaluation, for estimating V ≈ v_π (S&B section 4.1).
#pragma once

#include "planning_agent.hpp"

namespace rl::dp {

// Sweeps V(s) ← Σ_{s',r} p(s', r | s, π(s)) [r + γ V(s')] (S&B eq. 4.5, a
// deterministic π) in place, until a sweep changes no value by θ or more, or
// `max_sweeps` sweeps are done. `v` holds the initial estimate (V(terminal)
// stays untouched because terminal outcomes never bootstrap).
Sweeps evaluate_policy(const Mdp& mdp, const std::vector<int64_t>& pi, double gamma, double theta,
                       uint64_t max_sweeps, std::vector<double>& v);

// The `policy_evaluation` agent: evaluates the policy given as `policy`
// (one action per state) and acts by it.
class PolicyEvaluation : public PlanningAgent {
 public:
  PolicyEvaluation(const sdk::Params& params, const sdk::Space& observation,
                   const sdk::Space& action, const sdk::Host& host, uint64_t seed);

 private:
  PolicyEvaluation(const EvaluationConfig& config, const sdk::Space& observation,
                   const sdk::Space& action, const sdk::Host& host);
};

}  // namespace rl::dp
