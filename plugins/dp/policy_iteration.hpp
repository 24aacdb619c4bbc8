// Policy iteration (using iterative policy evaluation) for estimating
// π ≈ π* (S&B section 4.3).
#pragma once

#include "planning_agent.hpp"

namespace rl::dp {

struct PolicyIterationRun {
  uint64_t sweeps = 0;        // evaluation sweeps, all rounds together
  uint64_t improvements = 0;  // rounds that changed the policy
  Sweeps last_evaluation;     // the last evaluation (converged = false: it failed)
};

// Alternates evaluation of π (in place, until Δ < θ or `max_sweeps`) and
// greedy improvement until π is stable. Starts from the given v and π.
PolicyIterationRun policy_iteration(const Mdp& mdp, double gamma, double theta, uint64_t max_sweeps,
                                    std::vector<double>& v, std::vector<int64_t>& pi);

// The `policy_iteration` agent: plans from π(s) = 0, V(s) = 0, then acts
// greedily with respect to the final V (ties: lowest action index).
class PolicyIteration : public PlanningAgent {
 public:
  PolicyIteration(const sdk::Params& params, const sdk::Space& observation,
                  const sdk::Space& action, const sdk::Host& host, uint64_t seed);

  void save(sdk::ByteWriter& out) const override;
  void load(sdk::ByteReader& in) override;
  // iterations, policy_improvements.
  void training_metrics(std::vector<sdk::Metric>& out) const override;

 private:
  uint64_t improvements_ = 0;
};

}  // namespace rl::dp
