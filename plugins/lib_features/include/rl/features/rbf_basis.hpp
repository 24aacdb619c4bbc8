// rl/features/rbf_basis.hpp — Gaussian radial basis functions (S&B 9.5.5).
#pragma once

#include <rl/features/box_normalizer.hpp>
#include <rl/features/feature_vector.hpp>
#include <vector>

namespace rl::features {

// x_i(s) = exp(−‖u − c_i‖² / (2σ²)) (S&B §9.5.5) over the normalised
// inputs u ∈ [0, 1]^k, with centres c_i on a regular grid of `centers` points
// per dimension (0, 1/(m−1), …, 1; a single centre sits at 0.5) and width σ
// in normalised units: centers^k features. Order as in all_exponents(), with
// digit c_j meaning the c_j-th grid point.
class RbfBasis : public Features {
 public:
  RbfBasis(BoxNormalizer normalizer, uint32_t centers, double sigma);
  size_t dimension() const override { return centers_.size(); }
  void compute(std::span<const double> s, FeatureVector& x) const override;
  const std::vector<double>& center(size_t i) const { return centers_[i]; }

 private:
  BoxNormalizer normalizer_;
  double sigma_;
  std::vector<std::vector<double>> centers_;
  mutable std::vector<double> u_;
};

}  // namespace rl::features
