#include <cmath>
#include <rl/features/exponents.hpp>
#include <rl/features/rbf_basis.hpp>
#include <rl/sdk/error.hpp>
#include <sstream>
#include <string>

namespace rl::features {

RbfBasis::RbfBasis(BoxNormalizer normalizer, uint32_t centers, double sigma)
    : normalizer_(std::move(normalizer)), sigma_(sigma), u_(normalizer_.dimensions()) {
  if (centers < 1)
    throw sdk::invalid_argument("rbf: 'rbf_centers' is 0; it needs at least 1 per dimension");
  if (!(sigma > 0.0) || !std::isfinite(sigma)) {
    std::ostringstream m;
    m << "rbf: 'rbf_width' is " << sigma << "; it needs a finite value > 0";
    throw sdk::invalid_argument(m.str());
  }
  const double spacing = centers > 1 ? 1.0 / (centers - 1) : 0.0;
  for (const auto& digits : all_exponents(centers - 1, normalizer_.dimensions())) {
    std::vector<double> c(digits.size());
    for (size_t j = 0; j < digits.size(); ++j) c[j] = centers > 1 ? digits[j] * spacing : 0.5;
    centers_.push_back(std::move(c));
  }
}

void RbfBasis::compute(std::span<const double> s, FeatureVector& x) const {
  x.clear();
  normalizer_.normalize(s, u_);
  for (size_t i = 0; i < centers_.size(); ++i) {
    double squared_distance = 0.0;
    for (size_t j = 0; j < u_.size(); ++j) {
      const double diff = u_[j] - centers_[i][j];
      squared_distance += diff * diff;
    }
    x.push(static_cast<uint32_t>(i),
           std::exp(-squared_distance / (2.0 * sigma_ * sigma_)));  // S&B §9.5.5
  }
}

}  // namespace rl::features
