#include <rl/pg/layers.hpp>
#include <rl/pg/value_function.hpp>
#include <string>

namespace rl::pg {

ValueFunction::ValueFunction(int inputs, const std::vector<int>& hidden, nn::Activation activation,
                             double lr, StepRule rule, sdk::Rng& rng)
    : net_(layer_sizes(inputs, hidden, 1), activation, nn::Activation::identity) {
  net_.initialize(rng);
  opt_ = Optimizer(rule, net_.parameter_count(), lr);
}

double ValueFunction::value(std::span<const double> observation) {
  const Eigen::Map<const nn::Matrix<double>> s(observation.data(), net_.inputs(), 1);
  return net_.forward(s)(0, 0);
}

void ValueFunction::values(const nn::MatrixIn<double>& states, std::span<double> out) {
  const auto v = net_.forward(states);
  for (nn::Index j = 0; j < v.cols(); ++j) out[static_cast<size_t>(j)] = v(0, j);
}

double ValueFunction::update(const nn::MatrixIn<double>& states, std::span<const double> targets) {
  const nn::Index n = states.cols();
  const auto v = net_.forward(states);
  dv_.resize(1, n);
  double loss = 0.0;
  for (nn::Index j = 0; j < n; ++j) {
    const double error = v(0, j) - targets[static_cast<size_t>(j)];
    loss += 0.5 * error * error / static_cast<double>(n);
    dv_(0, j) = error / static_cast<double>(n);  // ∂/∂v̂ of (1/2n)(v̂ − target)²
  }
  net_.backward(dv_);
  opt_.step(net_.parameters(), net_.gradients());
  return loss;
}

void ValueFunction::save(sdk::ByteWriter& out) const {
  net_.save(out);
  opt_.save(out);
}

void ValueFunction::load(sdk::ByteReader& in) {
  net_.load(in);
  opt_.load(in);
}

}  // namespace rl::pg
