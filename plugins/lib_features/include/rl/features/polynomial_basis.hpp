// rl/features/polynomial_basis.hpp — the polynomial basis of S&B 9.5.1.
#pragma once

#include <rl/features/box_normalizer.hpp>
#include <rl/features/feature_vector.hpp>
#include <vector>

namespace rl::features {

// x_i(s) = Π_j u_j^{c_ij} (S&B eq. 9.17) over the normalised inputs
// u ∈ [0, 1]^k, for every c_i ∈ {0, …, n}^k: (n + 1)^k features, the first
// (c = 0) the constant 1. Order as in all_exponents().
class PolynomialBasis : public Features {
 public:
  PolynomialBasis(BoxNormalizer normalizer, uint32_t order);
  size_t dimension() const override { return c_.size(); }
  void compute(std::span<const double> s, FeatureVector& x) const override;

 private:
  BoxNormalizer normalizer_;
  std::vector<std::vector<uint32_t>> c_;
  mutable std::vector<double> u_;
};

}  // namespace rl::features
