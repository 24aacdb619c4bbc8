// The step rule of a network's parameters: Adam (Kingma & Ba 2015), or plain
// stochastic gradient descent θ ← θ − α g as in Sutton & Barto's pseudocode,
// whose step shrinks with the gradient (with Adam it does not).
#pragma once

#include <rl/nn/adam.hpp>
#include <rl/sdk.hpp>
#include <string>

namespace rl::pg {

enum class StepRule { adam, sgd };

// "adam" or "sgd"; anything else is refused naming `parameter`.
StepRule step_rule_named(const std::string& name, const char* parameter = "optimizer");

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
