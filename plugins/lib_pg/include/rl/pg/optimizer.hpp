// The step rule of a network's parameters: Adam (Kingma & Ba 2015), or plain
// stochastic gradient descent θ ← θ − α g as in Sutton & Barto's pseudocode,
// whose step shrinks with the gradient (with Adam it does not).
#pragma once

#include <rl/nn/adam.hpp>
#include <rl/sdk.hpp>

namespace rl::pg {

// The `optimizer` parameter's values, in the order of kStepRules ("adam", "sgd").
enum class StepRule { adam, sgd };

class Optimizer {
 public:
  Optimizer() = default;
  Optimizer(StepRule rule, nn::Index parameter_count, double alpha);

  // θ ← θ − α g (SGD) or Adam's step on g.
  void step(nn::VectorOut<double> theta, const nn::VectorIn<double>& g);

  void save(sdk::ByteWriter& out) const;
  void load(sdk::ByteReader& in);

 private:
  StepRule rule_ = StepRule::adam;
  double alpha_ = 1e-3;
  nn::Adam<double> adam_;
};

}  // namespace rl::pg
