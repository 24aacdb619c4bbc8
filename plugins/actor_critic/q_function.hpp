// A learned action-value function q̂(s, a, w). For discrete actions an MLP
// from the observation to one value per action, q̂(s, ·); for a box an MLP
// from (s, a) to one number, so that ∇_a q̂(s, a) exists for the
// deterministic policy gradient. Fitted by semi-gradient steps on
// ½ (target − q̂(s, a, w))² with Adam (S&B eq. 10.1, one transition at a time).
#pragma once

#include <rl/nn/adam.hpp>
#include <rl/nn/mlp.hpp>
#include <rl/pg/optimizer.hpp>
#include <rl/sdk.hpp>
#include <span>
#include <vector>

namespace rl::pg {

class QFunction {
 public:
  QFunction(const sdk::Space& observation, const sdk::Space& action, const std::vector<int>& hidden,
            nn::Activation activation, double lr, StepRule rule, sdk::Rng& rng);

  bool discrete() const { return discrete_; }

  // q̂(s, a) for an environment action a (an index, or a point of the box).
  double value(std::span<const double> s, std::span<const double> a);
  // q̂(s, ·) for every action (discrete only), valid until the next call.
  const nn::Vector<double>& values(std::span<const double> s);
  // ∇_a q̂(s, a) (box only), written into grad (action size).
  void action_gradient(std::span<const double> s, std::span<const double> a,
                       std::span<double> grad);

  // One Adam step on ½ (target − q̂(s, a))², target held fixed; returns that loss.
  double update(std::span<const double> s, std::span<const double> a, double target);
  // One step on (1/2n) Σ_j (target_j − q̂(s_j, a_j))² over a batch (states:
  // observation × n, actions: action size × n, an index row if discrete); returns that loss.
  double update(const nn::MatrixIn<double>& states, const nn::MatrixIn<double>& actions,
                std::span<const double> targets);

  void save(sdk::ByteWriter& out) const;
  void load(sdk::ByteReader& in);

 private:
  // The network's input column: s, or (s, a) for a box.
  const nn::Matrix<double>& input(std::span<const double> s, std::span<const double> a);
  // Row of action column j's value in the network's output.
  nn::Index row(const nn::MatrixIn<double>& actions, nn::Index j) const {
    return discrete_ ? static_cast<nn::Index>(actions(0, j)) : 0;
  }

  bool discrete_;
  int observation_size_, action_size_;
  nn::Mlp<double> net_;
  Optimizer opt_;
  nn::Matrix<double> x_, xb_, dy_;  // input column, batch input, ∂L/∂q̂
  nn::Vector<double> q_all_;
};

}  // namespace rl::pg
