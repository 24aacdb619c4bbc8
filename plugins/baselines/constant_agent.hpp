// The `constant` baseline: always the action given in its parameters.
#pragma once

#include <rl/sdk.hpp>
#include <vector>

namespace rl::baselines {

class ConstantAgent : public sdk::Agent {
 public:
  ConstantAgent(const sdk::Params& params, const sdk::Space& observation, const sdk::Space& action,
                const sdk::Host& host, uint64_t seed);
  void act(std::span<const double> observation, bool explore, std::span<double> action) override;

 private:
  std::vector<double> action_;
};

}  // namespace rl::baselines
