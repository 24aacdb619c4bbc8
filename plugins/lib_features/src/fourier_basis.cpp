#include <cmath>
#include <numbers>
#include <rl/features/exponents.hpp>
#include <rl/features/fourier_basis.hpp>

namespace rl::features {

FourierBasis::FourierBasis(BoxNormalizer normalizer, uint32_t order)
    : normalizer_(std::move(normalizer)),
      c_(all_exponents(order, normalizer_.dimensions())),
      u_(normalizer_.dimensions()) {}

void FourierBasis::compute(std::span<const double> s, FeatureVector& x) const {
  x.clear();
  normalizer_.normalize(s, u_);
  for (size_t i = 0; i < c_.size(); ++i) {
    double c_dot_u = 0.0;
    for (size_t j = 0; j < u_.size(); ++j) c_dot_u += c_[i][j] * u_[j];
    x.push(static_cast<uint32_t>(i), std::cos(std::numbers::pi * c_dot_u));  // S&B eq. 9.18
  }
}

double FourierBasis::frequency_norm(size_t i) const {
  double sum = 0.0;
  for (uint32_t cj : c_[i]) sum += static_cast<double>(cj) * cj;
  return std::sqrt(sum);
}

std::vector<double> FourierBasis::step_rates() const {
  std::vector<double> rate(c_.size());
  for (size_t i = 0; i < c_.size(); ++i) {
    const double norm = frequency_norm(i);
    rate[i] = norm > 0.0 ? 1.0 / norm : 1.0;  // Konidaris et al. 2011, §4
  }
  return rate;
}

}  // namespace rl::features
