#include "deterministic_policy.hpp"

#include <cmath>
#include <rl/pg/layers.hpp>
#include <string>

namespace rl::pg {

DeterministicPolicy::DeterministicPolicy(const sdk::Space& observation, const sdk::Space& action,
                                         const std::vector<int>& hidden, nn::Activation activation,
                                         double lr, StepRule rule, sdk::Rng& rng)
    : net_(layer_sizes(static_cast<int>(observation.size()), hidden,
                       static_cast<int>(action.size())),
           activation, nn::Activation::tanh) {
  for (size_t i = 0; i < action.size(); ++i) {
    if (!std::isfinite(action.low()[i]) || !std::isfinite(action.high()[i]))
      throw sdk::invalid_argument(
          "actor_critic: a deterministic policy maps into a bounded box, "
          "and action dimension " +
          std::to_string(i) + " is unbounded");
    low_.push_back(action.low()[i]);
    half_range_.push_back(0.5 * (action.high()[i] - action.low()[i]));
  }
  net_.initialize(rng);
  opt_ = Optimizer(rule, net_.parameter_count(), lr);
  dy_.resize(net_.outputs(), 1);
}

void DeterministicPolicy::act(std::span<const double> s, std::span<double> a) {
  const Eigen::Map<const nn::Matrix<double>> x(s.data(), net_.inputs(), 1);
  const auto y = net_.forward(x);
  for (size_t i = 0; i < a.size(); ++i)
    a[i] = low_[i] + (y(static_cast<nn::Index>(i), 0) + 1.0) * half_range_[i];
}

void DeterministicPolicy::update(std::span<const double> s, std::span<const double> dq_da) {
  const Eigen::Map<const nn::Matrix<double>> x(s.data(), net_.inputs(), 1);
  net_.forward(x);
  // Descend L = −Q(s, μ(s)): ∂L/∂y = −∇_a Q · ∂a/∂y = −∇_a Q (high − low)/2;
  // the tanh's derivative is applied by the network's backward pass.
  for (size_t i = 0; i < dq_da.size(); ++i)
    dy_(static_cast<nn::Index>(i), 0) = -dq_da[i] * half_range_[i];
  net_.backward(dy_);
  opt_.step(net_.parameters(), net_.gradients());
}

void DeterministicPolicy::save(sdk::ByteWriter& out) const {
  net_.save(out);
  opt_.save(out);
}

void DeterministicPolicy::load(sdk::ByteReader& in) {
  net_.load(in);
  opt_.load(in);
}

}  // namespace rl::pg
