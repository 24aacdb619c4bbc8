// rl/nn/categorical.hpp — a softmax (categorical) policy head for discrete
// actions: π(a|s) = exp z_a / Σ_b exp z_b, with z the network's logits.
// Every function works column-wise on a batch (actions × n).
#pragma once

#include <cmath>
#include <cstdint>
#include <rl/nn/types.hpp>
#include <rl/sdk/random.hpp>
#include <span>

namespace rl::nn::categorical {

// π = softmax(z) column by column, shifted by max z for stability.
template <class T>
void softmax(const MatrixIn<T>& logits, MatrixOut<T> probs) {
  for (Index j = 0; j < logits.cols(); ++j) {
    const T shift = logits.col(j).maxCoeff();
    probs.col(j) = (logits.col(j).array() - shift).exp().matrix();
    probs.col(j) /= probs.col(j).sum();
  }
}

// log π(a|s) = z_a − log Σ_b exp z_b for each column j and its action a_j.
template <class T>
void log_prob(const MatrixIn<T>& logits, std::span<const int64_t> actions, RowVectorOut<T> out) {
  for (Index j = 0; j < logits.cols(); ++j) {
    const T shift = logits.col(j).maxCoeff();
    const T log_z = shift + std::log((logits.col(j).array() - shift).exp().sum());
    out(j) = logits(actions[static_cast<size_t>(j)], j) - log_z;
  }
}

// ∇_z log π(a|s) = onehot(a) − π (Sutton & Barto eq. 13.9 with softmax preferences).
template <class T>
void log_prob_gradient(const MatrixIn<T>& probs, std::span<const int64_t> actions,
                       MatrixOut<T> grad) {
  grad = -probs;
  for (Index j = 0; j < probs.cols(); ++j) grad(actions[static_cast<size_t>(j)], j) += T(1);
}

// H(π) = −Σ_a π_a log π_a per column.
template <class T>
void entropy(const MatrixIn<T>& probs, RowVectorOut<T> out) {
  for (Index j = 0; j < probs.cols(); ++j) {
    T h = 0;
    for (Index i = 0; i < probs.rows(); ++i)
      if (probs(i, j) > T(0)) h -= probs(i, j) * std::log(probs(i, j));
    out(j) = h;
  }
}

// ∂H/∂z_i = −π_i (log π_i + H).
template <class T>
void entropy_gradient(const MatrixIn<T>& probs, MatrixOut<T> grad) {
  for (Index j = 0; j < probs.cols(); ++j) {
    T h = 0;
    for (Index i = 0; i < probs.rows(); ++i)
      if (probs(i, j) > T(0)) h -= probs(i, j) * std::log(probs(i, j));
    for (Index i = 0; i < probs.rows(); ++i)
      grad(i, j) = probs(i, j) > T(0) ? -probs(i, j) * (std::log(probs(i, j)) + h) : T(0);
  }
}

// One draw a ~ π from a probability vector (inverse CDF on one uniform).
template <class T>
int64_t sample(const VectorIn<T>& probs, sdk::Rng& rng) {
  const double u = rng.uniform();
  double cumulative = 0.0;
  for (Index i = 0; i < probs.size(); ++i) {
    cumulative += static_cast<double>(probs(i));
    if (u < cumulative) return static_cast<int64_t>(i);
  }
  return static_cast<int64_t>(probs.size() - 1);  // rounding: u ≥ Σ π
}

// argmax_a π(a|s), lowest index on ties.
template <class T>
int64_t greedy(const VectorIn<T>& probs_or_logits) {
  Index best = 0;
  probs_or_logits.maxCoeff(&best);
  return static_cast<int64_t>(best);
}

}  // namespace rl::nn::categorical
