#include <cmath>
#include <rl/nn/categorical.hpp>
#include <rl/nn/gaussian.hpp>
#include <rl/nn/serialize.hpp>
#include <rl/pg/layers.hpp>
#include <rl/pg/stochastic_policy.hpp>
#include <string>

namespace rl::pg {

StochasticPolicy::StochasticPolicy(const sdk::Space& observation, const sdk::Space& action,
                                   const std::vector<int>& hidden, nn::Activation activation,
                                   double lr, StepRule rule, double log_std_init, sdk::Rng& rng)
    : discrete_(action.is_discrete()),
      net_(layer_sizes(static_cast<int>(observation.size()), hidden,
                       static_cast<int>(action.is_discrete() ? action.n() : action.size())),
           activation, nn::Activation::identity) {
  net_.initialize(rng);
  opt_ = Optimizer(rule, net_.parameter_count(), lr);
  if (!discrete_) {
    const auto d = static_cast<nn::Index>(action.size());
    log_std_ = Vec::Constant(d, log_std_init);
    log_std_grad_ = Vec::Zero(d);
    log_std_opt_ = Optimizer(rule, d, lr);
    low_ = Eigen::Map<const Vec>(action.low().data(), d);
    high_ = Eigen::Map<const Vec>(action.high().data(), d);
  }
}

const Vec& StochasticPolicy::probabilities(std::span<const double> observation) {
  const Eigen::Map<const Mat> s(observation.data(), net_.inputs(), 1);
  const auto z = net_.forward(s);
  probs_one_.resize(z.rows());
  nn::categorical::softmax<double>(z, probs_one_);
  return probs_one_;
}

void StochasticPolicy::act(std::span<const double> observation, bool explore, sdk::Rng& rng,
                           std::span<double> raw, std::span<double> action) {
  if (discrete_) {
    const Vec& pi = probabilities(observation);
    const int64_t a =
        explore ? nn::categorical::sample<double>(pi, rng) : nn::categorical::greedy<double>(pi);
    raw[0] = action[0] = static_cast<double>(a);
    return;
  }
  const Eigen::Map<const Mat> s(observation.data(), net_.inputs(), 1);
  const auto mu = net_.forward(s);
  Eigen::Map<Mat> u(raw.data(), mu.rows(), 1);
  if (explore)
    nn::gaussian::sample<double>(mu, log_std_, rng, u);  // u = μ + σ ε
  else
    u = mu;
  Eigen::Map<Mat> a(action.data(), mu.rows(), 1);
  nn::gaussian::clip<double>(u, low_, high_, a);
}

PolicyStepStats StochasticPolicy::update(const nn::MatrixIn<double>& states,
                                         const nn::MatrixIn<double>& raw,
                                         std::span<const double> weights, double entropy_coef) {
  const nn::Index n = states.cols();
  const double inv_n = 1.0 / static_cast<double>(n);
  PolicyStepStats stats;
  row_.resize(n);
  const auto z = net_.forward(states);
  if (discrete_) {
    probs_.resize(z.rows(), n);
    nn::categorical::softmax<double>(z, probs_);
    indices_.resize(static_cast<size_t>(n));
    for (nn::Index j = 0; j < n; ++j)
      indices_[static_cast<size_t>(j)] = static_cast<int64_t>(raw(0, j));
    nn::categorical::log_prob<double>(z, indices_, row_);
    for (nn::Index j = 0; j < n; ++j)
      stats.loss -= inv_n * weights[static_cast<size_t>(j)] * row_(j);
    // ∂L/∂z_j = −(w_j/n) (onehot(a_j) − π_j) − (β/n) ∂H_j/∂z_j
    dz_.resize(z.rows(), n);
    nn::categorical::log_prob_gradient<double>(probs_, indices_, dz_);
    for (nn::Index j = 0; j < n; ++j) dz_.col(j) *= -inv_n * weights[static_cast<size_t>(j)];
    nn::categorical::entropy<double>(probs_, row_);
    stats.entropy = row_.mean();
    if (entropy_coef != 0.0) {
      grad_part_.resize(z.rows(), n);
      nn::categorical::entropy_gradient<double>(probs_, grad_part_);
      dz_ -= (entropy_coef * inv_n) * grad_part_;
    }
  } else {
    const Mat log_std = log_std_.replicate(1, n);
    nn::gaussian::log_prob<double>(raw, z, log_std, row_);
    for (nn::Index j = 0; j < n; ++j)
      stats.loss -= inv_n * weights[static_cast<size_t>(j)] * row_(j);
    dz_.resize(z.rows(), n);
    grad_part_.resize(z.rows(), n);
    nn::gaussian::log_prob_gradient<double>(raw, z, log_std, dz_, grad_part_);
    // ∂L/∂μ_j = −(w_j/n) (u_j − μ_j)/σ²;  ∂L/∂log σ = Σ_j −(w_j/n) (((u_j − μ_j)/σ)² − 1) − β
    for (nn::Index j = 0; j < n; ++j) {
      const double c = -inv_n * weights[static_cast<size_t>(j)];
      dz_.col(j) *= c;
      grad_part_.col(j) *= c;
    }
    log_std_grad_ = grad_part_.rowwise().sum();
    log_std_grad_.array() -= entropy_coef;
    nn::gaussian::entropy<double>(log_std, row_);
    stats.entropy = row_.mean();
  }
  stats.loss -= entropy_coef * stats.entropy;
  net_.backward(dz_);
  opt_.step(net_.parameters(), net_.gradients());
  if (!discrete_) log_std_opt_.step(log_std_, log_std_grad_);
  return stats;
}

void StochasticPolicy::save(sdk::ByteWriter& out) const {
  net_.save(out);
  opt_.save(out);
  if (!discrete_) {
    nn::save_matrix(out, log_std_);
    log_std_opt_.save(out);
  }
}

void StochasticPolicy::load(sdk::ByteReader& in) {
  net_.load(in);
  opt_.load(in);
  if (!discrete_) {
    nn::load_matrix(in, log_std_, "the policy's log std");
    log_std_opt_.load(in);
  }
}

}  // namespace rl::pg
