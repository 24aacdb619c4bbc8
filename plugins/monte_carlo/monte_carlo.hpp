// On-policy first-visit MC control (for ε-soft policies), estimating π ≈ π*
// (S&B section 5.4); every-visit when first_visit = false.
#pragma once

#include <rl/tabular/control_agent.hpp>
#include <vector>

#include "config.hpp"

namespace rl::mc {

class MonteCarlo final : public tabular::ControlAgent {
 public:
  MonteCarlo(const sdk::Params& params, const sdk::Space& observation, const sdk::Space& action,
             const sdk::Host& host, uint64_t seed);

  void begin_episode(bool training) override;
  // Records S_t, A_t, R_{t+1}; learning waits for the episode's end.
  void observe_discrete(const sdk::DiscreteTransition& transition) override;
  // Updates q from the returns of the episode just generated (unless the
  // host aborted it). An episode cut short (truncated or time limit) is
  // learned from too: its returns stop where it stopped.
  void end_episode(rl_episode_end_t reason) override;

 private:
  MonteCarlo(const Config& config, const sdk::Space& observation, const sdk::Space& action,
             const sdk::Host& host, uint64_t seed);

  struct Step {
    uint64_t sa;    // S_t · |A| + A_t
    double reward;  // R_{t+1}
  };
  void learn_from_episode();

  bool first_visit_;
  std::vector<Step> episode_;
  std::vector<uint64_t> first_t_;  // the first t at which each pair occurs in this episode
  std::vector<uint64_t> seen_in_;  // the episode (by stamp_) that first_t_ refers to
  uint64_t stamp_ = 0;
};

}  // namespace rl::mc
