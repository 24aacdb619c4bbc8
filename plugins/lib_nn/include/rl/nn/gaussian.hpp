// rl/nn/gaussian.hpp — a diagonal Gaussian policy head for box actions, and
// the maps from its samples u into the action box (tanh squashing or clipping).
//
// u ~ N(μ, diag σ²) with σ = exp(log σ). For a state-dependent log-std the
// network outputs both μ and log σ (d × n each); for a free log-std pass
// `log_std.replicate(1, n)` and sum the gradient over the batch
// (`d_log_std.rowwise().sum()`). Every function works column-wise on a batch.
#pragma once

#include <cmath>
#include <numbers>
#include <rl/nn/types.hpp>
#include <rl/sdk/random.hpp>

namespace rl::nn::gaussian {

// u = μ + σ ε, ε ~ N(0, I).
template <class T>
void sample(const MatrixIn<T>& mu, const MatrixIn<T>& log_std, sdk::Rng& rng, MatrixOut<T> u) {
  for (Index j = 0; j < mu.cols(); ++j)
    for (Index i = 0; i < mu.rows(); ++i)
      u(i, j) = mu(i, j) + std::exp(log_std(i, j)) * static_cast<T>(rng.normal());
}

// log N(u | μ, σ²) = −½ Σ_i ((u_i − μ_i)/σ_i)² − Σ_i log σ_i − (d/2) log 2π.
template <class T>
void log_prob(const MatrixIn<T>& u, const MatrixIn<T>& mu, const MatrixIn<T>& log_std,
              RowVectorOut<T> out) {
  const T half_log_2pi = T(0.5) * std::log(T(2) * std::numbers::pi_v<T>);
  for (Index j = 0; j < u.cols(); ++j) {
    T sum = 0;
    for (Index i = 0; i < u.rows(); ++i) {
      const T z = (u(i, j) - mu(i, j)) * std::exp(-log_std(i, j));
      sum += -T(0.5) * z * z - log_std(i, j) - half_log_2pi;
    }
    out(j) = sum;
  }
}

// ∂ log N/∂μ = (u − μ)/σ²,  ∂ log N/∂ log σ = ((u − μ)/σ)² − 1  (u held fixed).
template <class T>
void log_prob_gradient(const MatrixIn<T>& u, const MatrixIn<T>& mu, const MatrixIn<T>& log_std,
                       MatrixOut<T> d_mu, MatrixOut<T> d_log_std) {
  for (Index j = 0; j < u.cols(); ++j)
    for (Index i = 0; i < u.rows(); ++i) {
      const T inv_var = std::exp(T(-2) * log_std(i, j));
      const T diff = u(i, j) - mu(i, j);
      d_mu(i, j) = diff * inv_var;
      d_log_std(i, j) = diff * diff * inv_var - T(1);
    }
}

// Entropy of the diagonal Gaussian per column: Σ_i (log σ_i + ½ log 2πe);
// its gradient with respect to each log σ_i is 1.
template <class T>
void entropy(const MatrixIn<T>& log_std, RowVectorOut<T> out) {
  const T c = T(0.5) * std::log(T(2) * std::numbers::pi_v<T> * std::numbers::e_v<T>);
  out = (log_std.colwise().sum().array() + c * static_cast<T>(log_std.rows())).matrix();
}

// a = low + (tanh u + 1)(high − low)/2: the tanh-squashed action in the box.
template <class T>
void squash(const MatrixIn<T>& u, const VectorIn<T>& low, const VectorIn<T>& high, MatrixOut<T> a) {
  for (Index j = 0; j < u.cols(); ++j)
    for (Index i = 0; i < u.rows(); ++i)
      a(i, j) = low(i) + (std::tanh(u(i, j)) + T(1)) * T(0.5) * (high(i) - low(i));
}

// log |det ∂a/∂u| = Σ_i log((1 − tanh² u_i)(high_i − low_i)/2), so that
// log π(a) = log N(u) − log |det ∂a/∂u| (Haarnoja et al. 2018, eq. 21). Uses
// log(1 − tanh² u) = 2 (log 2 − u − softplus(−2u)) to stay finite for large |u|.
template <class T>
void squash_log_det(const MatrixIn<T>& u, const VectorIn<T>& low, const VectorIn<T>& high,
                    RowVectorOut<T> out) {
  const T log2 = std::log(T(2));
  for (Index j = 0; j < u.cols(); ++j) {
    T sum = 0;
    for (Index i = 0; i < u.rows(); ++i) {
      const T x = T(-2) * u(i, j);
      const T softplus = x > T(0) ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x));
      sum += T(2) * (log2 - u(i, j) - softplus) + std::log(T(0.5) * (high(i) - low(i)));
    }
    out(j) = sum;
  }
}

// ∂/∂u_i log |det ∂a/∂u| = −2 tanh u_i (for reparameterised gradients).
template <class T>
void squash_log_det_gradient(const MatrixIn<T>& u, MatrixOut<T> grad) {
  grad = (T(-2) * u.array().tanh()).matrix();
}

// a = min(max(u, low), high): the clipped action (u's log-density is used as is).
template <class T>
void clip(const MatrixIn<T>& u, const VectorIn<T>& low, const VectorIn<T>& high, MatrixOut<T> a) {
  for (Index j = 0; j < u.cols(); ++j) a.col(j) = u.col(j).cwiseMax(low).cwiseMin(high);
}

}  // namespace rl::nn::gaussian
