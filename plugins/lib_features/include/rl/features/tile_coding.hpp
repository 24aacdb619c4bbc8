// rl/features/tile_coding.hpp — Sutton's tile coding (S&B 9.5.4), the
// "tiles3" scheme: several tilings of the normalised box, each offset by
// asymmetric displacements, optionally hashed into a fixed memory.
#pragma once

#include <cstdint>
#include <rl/features/box_normalizer.hpp>
#include <rl/features/feature_vector.hpp>
#include <vector>

namespace rl::features {

class TileCoding : public Features {
 public:
  // `tilings` tilings, each a grid of `tiles[j]` tiles along dimension j
  // (one number broadcasts to all). Tiling t is displaced along dimension j
  // by ((2j + 1)·t mod tilings) / tilings of a tile width: the displacement
  // vector (1, 3, 5, …) that S&B 9.5.4 recommends. An offset grid needs
  // tiles[j] + 1 tiles to cover the box, so unhashed d = tilings · Π (tiles[j] + 1).
  // With hash_size > 0 every tile's coordinates are hashed into
  // [0, hash_size) instead, and d = hash_size.
  TileCoding(BoxNormalizer normalizer, uint32_t tilings, std::vector<uint32_t> tiles,
             uint64_t hash_size = 0);

  size_t dimension() const override { return dimension_; }
  // Exactly `tilings` active features, value 1 each (one per tiling).
  void compute(std::span<const double> s, FeatureVector& x) const override;

  uint32_t tilings() const { return tilings_; }
  bool hashed() const { return hash_size_ > 0; }

 private:
  BoxNormalizer normalizer_;
  uint32_t tilings_;
  std::vector<uint32_t> tiles_;
  uint64_t hash_size_;
  size_t dimension_ = 0;
  std::vector<uint64_t> stride_;  // unhashed: index multiplier of each dimension
  mutable std::vector<double> u_;
  mutable std::vector<int64_t> coords_;
};

}  // namespace rl::features
