#include "value_iteration.hpp"

#include <cmath>

namespace rl::dp {

// S&B's boxed "Value Iteration, for estimating π ≈ π*", in place (Gauss–Seidel).
Sweeps value_iteration(const Mdp& mdp, double gamma, double theta, uint64_t max_sweeps,
                       std::vector<double>& v) {
  Sweeps run;
  while (run.sweeps < max_sweeps) {
    double delta = 0.0;
    for (uint64_t s = 0; s < mdp.states; ++s) {
      const double old = v[s];
      v[s] = tabular::best_return(mdp, v, s, gamma);  // eq. 4.10
      delta = std::max(delta, std::abs(old - v[s]));
    }
    ++run.sweeps;
    run.delta = delta;
    if (delta < theta) {
      run.converged = true;
      break;
    }
    if (!std::isfinite(delta)) break;
  }
  return run;
}

ValueIteration::ValueIteration(const sdk::Params& params, const sdk::Space& observation,
                               const sdk::Space& action, const sdk::Host& host, uint64_t)
    : PlanningAgent("value_iteration", PlanningConfig::schema.read(params, "value_iteration"),
                    observation, action, host) {
  const Sweeps run =
      value_iteration(mdp_, params_.gamma, params_.tolerance, params_.max_iterations, v_);
  iterations_ = run.sweeps;
  if (!run.converged) fail_to_converge(id_, "value iteration", run, params_);
  // Output a deterministic policy π(s) = argmax_a Σ p [r + γ V(s')].
  policy_ = tabular::greedy_policy(mdp_, v_, params_.gamma);
}

}  // namespace rl::dp
