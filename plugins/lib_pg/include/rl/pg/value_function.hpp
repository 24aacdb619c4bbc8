// A learned state-value function v̂(s, w): an MLP from the observation to one
// number, fitted by (semi-)gradient steps on ½ (target − v̂(s, w))² with Adam
// (S&B eq. 9.7 with a batch of targets: Monte Carlo returns for REINFORCE's
// baseline, TD targets for the actor-critic).
#pragma once

#include <rl/nn/adam.hpp>
#include <rl/nn/mlp.hpp>
#include <rl/pg/optimizer.hpp>
#include <rl/sdk.hpp>
#include <span>
#include <vector>

namespace rl::pg {

class ValueFunction {
 public:
  ValueFunction(int inputs, const std::vector<int>& hidden, nn::Activation activation, double lr,
                StepRule rule, sdk::Rng& rng);

  // v̂(s) of one observation.
  double value(std::span<const double> observation);
  // v̂ of a batch (inputs × n), written into out (n).
  void values(const nn::MatrixIn<double>& states, std::span<double> out);

  // One Adam step on (1/2n) Σ_j (target_j − v̂(s_j))², the targets held fixed
  // (semi-gradient). Returns that loss before the step.
  double update(const nn::MatrixIn<double>& states, std::span<const double> targets);

  nn::Mlp<double>& network() { return net_; }

  void save(sdk::ByteWriter& out) const;
  void load(sdk::ByteReader& in);

 private:
  nn::Mlp<double> net_;
  Optimizer opt_;
  nn::Matrix<double> dv_;
};

}  // namespace rl::pg
