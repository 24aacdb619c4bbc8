#include "policy_evaluation.hpp"

#include <cmath>
#include <optional>
#include <string>

namespace rl::dp {

// S&B's boxed "Iterative Policy Evaluation, for estimating V ≈ v_π", with a
// single array updated in place (Gauss–Seidel), as in the box.
Sweeps evaluate_policy(const Mdp& mdp, const std::vector<int64_t>& pi, double gamma, double theta,
                       uint64_t max_sweeps, std::vector<double>& v) {
  Sweeps run;
  while (run.sweeps < max_sweeps) {
    double delta = 0.0;
    for (uint64_t s = 0; s < mdp.states; ++s) {
      const double old = v[s];
      v[s] = tabular::expected_return(mdp, v, s, static_cast<uint64_t>(pi[s]), gamma);  // eq. 4.5
      delta = std::max(delta, std::abs(old - v[s]));
    }
    ++run.sweeps;
    run.delta = delta;
    if (delta < theta) {
      run.converged = true;
      break;
    }
    if (!std::isfinite(delta)) break;  // diverged past the range of double
  }
  return run;
}

namespace {

std::vector<int64_t> checked_policy(const std::optional<std::vector<int64_t>>& policy,
                                    uint64_t states, uint64_t actions) {
  if (!policy)
    throw sdk::invalid_argument(
        "policy_evaluation: the parameter 'policy' is required: one action "
        "per state, policy = [a0, a1, ...] with " +
        std::to_string(states) + " actions in [0, " + std::to_string(actions - 1) + "]");
  const std::vector<int64_t>& pi = *policy;
  if (pi.size() != states)
    throw sdk::invalid_argument("policy_evaluation: 'policy' has " + std::to_string(pi.size()) +
                                " entries; the environment has " + std::to_string(states) +
                                " states and needs one action per state");
  for (size_t s = 0; s < pi.size(); ++s)
    if (pi[s] < 0 || static_cast<uint64_t>(pi[s]) >= actions)
      throw sdk::invalid_argument("policy_evaluation: 'policy' gives action " +
                                  std::to_string(pi[s]) + " for state " + std::to_string(s) +
                                  "; actions lie in [0, " + std::to_string(actions - 1) + "]");
  return pi;
}

}  // namespace

PolicyEvaluation::PolicyEvaluation(const sdk::Params& params, const sdk::Space& observation,
                                   const sdk::Space& action, const sdk::Host& host, uint64_t)
    : PolicyEvaluation(EvaluationConfig::schema.read(params, "policy_evaluation"), observation,
                       action, host) {}

PolicyEvaluation::PolicyEvaluation(const EvaluationConfig& config, const sdk::Space& observation,
                                   const sdk::Space& action, const sdk::Host& host)
    : PlanningAgent("policy_evaluation", config, observation, action, host) {
  policy_ = checked_policy(config.policy, mdp_.states, mdp_.actions);
  const Sweeps run =
      evaluate_policy(mdp_, policy_, params_.gamma, params_.tolerance, params_.max_iterations, v_);
  iterations_ = run.sweeps;
  if (!run.converged) fail_to_converge(id_, "evaluating the given policy", run, params_);
}

}  // namespace rl::dp
