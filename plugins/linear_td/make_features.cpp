#include "make_features.hpp"

#include <rl/features/box_normalizer.hpp>
#include <rl/features/fourier_basis.hpp>
#include <rl/features/polynomial_basis.hpp>
#include <rl/features/rbf_basis.hpp>
#include <rl/features/tile_coding.hpp>

namespace rl::linear_td {

std::unique_ptr<features::Features> make_features(const Config& c, const sdk::Space& observation) {
  auto normalizer = features::BoxNormalizer::from_space(
      observation, c.obs_low.value_or(std::vector<double>{}),
      c.obs_high.value_or(std::vector<double>{}), "obs_low", "obs_high");
  switch (c.features) {
    case FeatureKind::Tile:
      return std::make_unique<features::TileCoding>(
          std::move(normalizer), static_cast<uint32_t>(c.tilings),
          std::vector<uint32_t>(c.tiles.begin(), c.tiles.end()),
          static_cast<uint64_t>(c.hash_size));
    case FeatureKind::Polynomial:
      return std::make_unique<features::PolynomialBasis>(std::move(normalizer),
                                                         static_cast<uint32_t>(c.order));
    case FeatureKind::Fourier:
      return std::make_unique<features::FourierBasis>(std::move(normalizer),
                                                      static_cast<uint32_t>(c.order));
    case FeatureKind::Rbf: {
      const double sigma =
          c.rbf_width ? *c.rbf_width : (c.rbf_centers > 1 ? 1.0 / (c.rbf_centers - 1) : 0.5);
      return std::make_unique<features::RbfBasis>(std::move(normalizer),
                                                  static_cast<uint32_t>(c.rbf_centers), sigma);
    }
  }
  throw sdk::invalid_argument("linear_td: unknown feature family");
}

}  // namespace rl::linear_td
