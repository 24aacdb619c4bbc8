// The `lqr` agent: the classical baseline for the `driving` environment.
#pragma once

#include <rl/sdk.hpp>

#include "lqr_config.hpp"
#include "lqr_controller.hpp"

namespace rl::lqr {

// Q and R from `q` (5 numbers: the diagonal, or a 5x5 matrix) and `r` (2
// numbers or a 2x2 matrix); throws rl::sdk::invalid_argument for a wrong
// shape, an asymmetric or indefinite Q, or an R that is not positive definite.
LqrWeights weights_of(const Config& config);

class LqrAgent : public sdk::Agent {
 public:
  LqrAgent(const sdk::Params& params, const sdk::Space& observation, const sdk::Space& action,
           const sdk::Host& host, uint64_t seed);
  void act(std::span<const double> observation, bool explore, std::span<double> action) override;

  const LqrController& controller() const { return controller_; }

 private:
  LqrController controller_;
};

}  // namespace rl::lqr
