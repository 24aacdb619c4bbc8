#include "q_function.hpp"

#include <rl/pg/layers.hpp>

namespace rl::pg {

QFunction::QFunction(const sdk::Space& observation, const sdk::Space& action,
                     const std::vector<int>& hidden, nn::Activation activation, double lr,
                     StepRule rule, sdk::Rng& rng)
    : discrete_(action.is_discrete()),
      observation_size_(static_cast<int>(observation.size())),
      action_size_(static_cast<int>(action.size())),
      net_(discrete_ ? layer_sizes(observation_size_, hidden, static_cast<int>(action.n()))
                     : layer_sizes(observation_size_ + action_size_, hidden, 1),
           activation, nn::Activation::identity) {
  net_.initialize(rng);
  opt_ = Optimizer(rule, net_.parameter_count(), lr);
  x_.resize(net_.inputs(), 1);
}

const nn::Matrix<double>& QFunction::input(std::span<const double> s, std::span<const double> a) {
  for (int i = 0; i < observation_size_; ++i) x_(i, 0) = s[static_cast<size_t>(i)];
  if (!discrete_)
    for (int i = 0; i < action_size_; ++i) x_(observation_size_ + i, 0) = a[static_cast<size_t>(i)];
  return x_;
}

double QFunction::value(std::span<const double> s, std::span<const double> a) {
  const auto q = net_.forward(input(s, a));
  return discrete_ ? q(static_cast<nn::Index>(a[0]), 0) : q(0, 0);
}

const nn::Vector<double>& QFunction::values(std::span<const double> s) {
  q_all_ = net_.forward(input(s, {}));
  return q_all_;
}

void QFunction::action_gradient(std::span<const double> s, std::span<const double> a,
                                std::span<double> grad) {
  net_.forward(input(s, a));
  dy_.setOnes(1, 1);
  net_.backward(dy_, nn::Backward::inputs);
  const auto dx = net_.input_gradient();
  for (int i = 0; i < action_size_; ++i)
    grad[static_cast<size_t>(i)] = dx(observation_size_ + i, 0);
}

double QFunction::update(std::span<const double> s, std::span<const double> a, double target) {
  const Eigen::Map<const nn::Matrix<double>> S(s.data(), observation_size_, 1);
  const Eigen::Map<const nn::Matrix<double>> A(a.data(), discrete_ ? 1 : action_size_, 1);
  return update(S, A, {&target, 1});
}

double QFunction::update(const nn::MatrixIn<double>& states, const nn::MatrixIn<double>& actions,
                         std::span<const double> targets) {
  const nn::Index n = states.cols();
  xb_.resize(net_.inputs(), n);
  xb_.topRows(observation_size_) = states;
  if (!discrete_) xb_.bottomRows(action_size_) = actions;
  const auto q = net_.forward(xb_);
  // ∂/∂q̂ of (1/2n) Σ_j (q̂(s_j, a_j) − target_j)²; the other actions' outputs get no gradient.
  dy_.setZero(q.rows(), n);
  double loss = 0.0;
  for (nn::Index j = 0; j < n; ++j) {
    const double error = q(row(actions, j), j) - targets[static_cast<size_t>(j)];
    loss += 0.5 * error * error / static_cast<double>(n);
    dy_(row(actions, j), j) = error / static_cast<double>(n);
  }
  net_.backward(dy_);
  opt_.step(net_.parameters(), net_.gradients());
  return loss;
}

void QFunction::save(sdk::ByteWriter& out) const {
  net_.save(out);
  opt_.save(out);
}

void QFunction::load(sdk::ByteReader& in) {
  net_.load(in);
  opt_.load(in);
}

}  // namespace rl::pg
