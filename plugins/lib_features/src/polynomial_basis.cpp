#include <cmath>
#include <rl/features/exponents.hpp>
#include <rl/features/polynomial_basis.hpp>

namespace rl::features {

PolynomialBasis::PolynomialBasis(BoxNormalizer normalizer, uint32_t order)
    : normalizer_(std::move(normalizer)),
      c_(all_exponents(order, normalizer_.dimensions())),
      u_(normalizer_.dimensions()) {}

void PolynomialBasis::compute(std::span<const double> s, FeatureVector& x) const {
  x.clear();
  normalizer_.normalize(s, u_);
  for (size_t i = 0; i < c_.size(); ++i) {
    double xi = 1.0;  // S&B eq. 9.17
    for (size_t j = 0; j < u_.size(); ++j) xi *= std::pow(u_[j], static_cast<double>(c_[i][j]));
    x.push(static_cast<uint32_t>(i), xi);
  }
}

}  // namespace rl::features
