// What the DP agents share: they read the environment's model through the
// host, plan in their constructor (before the first episode), then act by the
// policy they planned. Values, policy and sweep count are their state.
#pragma once

#include <cstdint>
#include <rl/sdk.hpp>
#include <rl/tabular/bellman.hpp>
#include <span>
#include <vector>

#include "config.hpp"

namespace rl::dp {

using tabular::Mdp;

// Outcome of a run of sweeps.
struct Sweeps {
  uint64_t sweeps = 0;
  double delta = 0.0;  // the largest change in the last sweep
  bool converged = false;
};

// Throws rl::sdk::invalid_argument explaining that `what` did not converge.
[[noreturn]] void fail_to_converge(const char* agent, const char* what, const Sweeps& run,
                                   const PlanningParams& params);

class PlanningAgent : public sdk::Agent,
                      public sdk::Checkpointable,
                      public sdk::TrainingMetrics,
                      public sdk::TabularValues {
 public:
  // Follows the planned policy; explore makes no difference.
  void act(std::span<const double> observation, bool explore, std::span<double> action) override;

  void save(sdk::ByteWriter& out) const override;
  void load(sdk::ByteReader& in) override;
  // iterations: the sweeps over the state set that planning took.
  void training_metrics(std::vector<sdk::Metric>& out) const override;
  std::vector<double> state_values() const override { return v_; }
  std::vector<int64_t> greedy_actions() const override { return policy_; }

  const std::vector<double>& v() const { return v_; }
  const std::vector<int64_t>& policy() const { return policy_; }
  uint64_t iterations() const { return iterations_; }

 protected:
  // Checks `params` (read by the agent's schema) and the spaces, reads the
  // model (a clear error when there is none) and checks that it matches the
  // spaces.
  PlanningAgent(const char* id, const PlanningParams& params, const sdk::Space& observation,
                const sdk::Space& action, const sdk::Host& host);

  const char* id_;
  PlanningParams params_;
  Mdp mdp_;
  std::vector<double> v_;
  std::vector<int64_t> policy_;
  uint64_t iterations_ = 0;
};

}  // namespace rl::dp
