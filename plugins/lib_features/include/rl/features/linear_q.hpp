// rl/features/linear_q.hpp — a linear action-value function over state
// features, stacked per discrete action: q̂(s, a, w) = w_a · x(s), where w is
// |A| blocks of d weights (S&B §10.1 with x(s, a) = x(s) in block a, zeros
// elsewhere).
#pragma once

#include <rl/features/feature_vector.hpp>
#include <rl/sdk/random.hpp>
#include <vector>

namespace rl::features {

class LinearQ {
 public:
  LinearQ(size_t d, size_t actions, double initial_weight);

  size_t dimension() const { return d_; }
  size_t actions() const { return actions_; }

  // q̂(s, a, w) = w_a · x(s)
  double q(const FeatureVector& x, size_t a) const { return x.dot(w_, a * d_); }
  // max_a q̂(s, a, w)
  double max_q(const FeatureVector& x) const;
  // argmax_a q̂(s, a, w), ties broken uniformly at random with `rng`.
  size_t greedy(const FeatureVector& x, sdk::Rng& rng) const;
  // w_a ← w_a + step · x(s), i.e. a step along ∇_w q̂(s, a, w) = x(s, a).
  void add(const FeatureVector& x, size_t a, double step) {
    if (rate_.empty())
      x.add_to(w_, step, a * d_);
    else
      x.add_to(w_, step, rate_, a * d_);
  }
  // Per-feature factors on the step (d entries; empty: all 1), e.g. the
  // α_i = α / ‖c_i‖ of the Fourier basis.
  void set_feature_rates(std::vector<double> rate) { rate_ = std::move(rate); }

  std::vector<double>& weights() { return w_; }
  const std::vector<double>& weights() const { return w_; }

 private:
  size_t d_, actions_;
  std::vector<double> w_;
  std::vector<double> rate_;
};

}  // namespace rl::features
