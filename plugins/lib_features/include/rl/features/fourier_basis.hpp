// rl/features/fourier_basis.hpp — the Fourier cosine basis (Konidaris,
// Osentoski & Thomas 2011; S&B 9.5.2).
#pragma once

#include <rl/features/box_normalizer.hpp>
#include <rl/features/feature_vector.hpp>
#include <vector>

namespace rl::features {

// x_i(s) = cos(π c_i · u) (S&B eq. 9.18) over the normalised inputs
// u ∈ [0, 1]^k, for every c_i ∈ {0, …, n}^k: (n + 1)^k features, the first
// the constant 1. Order as in all_exponents().
class FourierBasis : public Features {
 public:
  FourierBasis(BoxNormalizer normalizer, uint32_t order);
  size_t dimension() const override { return c_.size(); }
  void compute(std::span<const double> s, FeatureVector& x) const override;
  // ‖c_i‖₂, for the per-feature step sizes α_i = α / ‖c_i‖ Konidaris et al.
  // suggest (α for c = 0).
  double frequency_norm(size_t i) const;
  // The factors 1 / ‖c_i‖ (1 for c = 0) of those step sizes, one per feature.
  std::vector<double> step_rates() const;

 private:
  BoxNormalizer normalizer_;
  std::vector<std::vector<uint32_t>> c_;
  mutable std::vector<double> u_;
};

}  // namespace rl::features
