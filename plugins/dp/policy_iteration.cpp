#include "policy_iteration.hpp"

#include "policy_evaluation.hpp"

namespace rl::dp {

// S&B's boxed "Policy Iteration (using iterative policy evaluation)".
PolicyIterationRun policy_iteration(const Mdp& mdp, double gamma, double theta, uint64_t max_sweeps,
                                    std::vector<double>& v, std::vector<int64_t>& pi) {
  PolicyIterationRun run;
  for (;;) {
    // 2. Policy evaluation (warm-started from the previous policy's V).
    run.last_evaluation = evaluate_policy(mdp, pi, gamma, theta, max_sweeps, v);
    run.sweeps += run.last_evaluation.sweeps;
    if (!run.last_evaluation.converged) return run;

    // 3. Policy improvement: π(s) ← argmax_a Σ p(s', r | s, a) [r + γ V(s')].
    bool policy_stable = true;
    for (uint64_t s = 0; s < mdp.states; ++s) {
      const auto old_action = static_cast<uint64_t>(pi[s]);
      const uint64_t best = tabular::greedy_action(mdp, v, s, gamma);
      const double q_best = tabular::expected_return(mdp, v, s, best, gamma);
      const double q_old = tabular::expected_return(mdp, v, s, old_action, gamma);
      // Exercise 4.4: switch only to a strictly better action, so that a tie
      // between equally good actions cannot make the loop cycle for ever.
      if (q_best > q_old + tabular::tie_tolerance(q_best)) {
        pi[s] = static_cast<int64_t>(best);
        policy_stable = false;
      }
    }
    if (policy_stable) return run;
    ++run.improvements;
  }
}

PolicyIteration::PolicyIteration(const sdk::Params& params, const sdk::Space& observation,
                                 const sdk::Space& action, const sdk::Host& host, uint64_t)
    : PlanningAgent("policy_iteration", PlanningConfig::schema.read(params, "policy_iteration"),
                    observation, action, host) {
  const PolicyIterationRun run =
      policy_iteration(mdp_, params_.gamma, params_.tolerance, params_.max_iterations, v_, policy_);
  iterations_ = run.sweeps;
  improvements_ = run.improvements;
  if (!run.last_evaluation.converged)
    fail_to_converge(id_, "evaluating an intermediate policy", run.last_evaluation, params_);
  // The stable π is greedy for V; among equally good actions report the
  // lowest index, the same rule value_iteration follows.
  policy_ = tabular::greedy_policy(mdp_, v_, params_.gamma);
}

void PolicyIteration::save(sdk::ByteWriter& out) const {
  PlanningAgent::save(out);
  out.pod(improvements_);
}

void PolicyIteration::load(sdk::ByteReader& in) {
  PlanningAgent::load(in);
  in.pod(improvements_);
}

void PolicyIteration::training_metrics(std::vector<sdk::Metric>& out) const {
  PlanningAgent::training_metrics(out);
  out.push_back({"policy_improvements", static_cast<double>(improvements_)});
}

}  // namespace rl::dp
