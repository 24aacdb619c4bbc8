#include <cmath>
#include <limits>
#include <rl/features/tile_coding.hpp>
#include <rl/sdk/error.hpp>
#include <string>

namespace rl::features {

namespace {

// A fixed 64-bit mix of the coordinates (splitmix64 finaliser per word), so
// that the hashed index depends only on the tile, never on call history.
uint64_t hash_coords(const std::vector<int64_t>& coords) {
  uint64_t h = 0x243f6a8885a308d3ULL;
  for (int64_t c : coords) {
    uint64_t z = h ^ (static_cast<uint64_t>(c) + 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    h = z ^ (z >> 31);
  }
  return h;
}

}  // namespace

TileCoding::TileCoding(BoxNormalizer normalizer, uint32_t tilings, std::vector<uint32_t> tiles,
                       uint64_t hash_size)
    : normalizer_(std::move(normalizer)),
      tilings_(tilings),
      tiles_(std::move(tiles)),
      hash_size_(hash_size) {
  const size_t n = normalizer_.dimensions();
  if (tilings_ < 1) throw sdk::invalid_argument("tile coding: 'tilings' is 0; it needs at least 1");
  if (tiles_.size() == 1) tiles_.assign(n, tiles_[0]);
  if (tiles_.size() != n)
    throw sdk::invalid_argument("tile coding: 'tiles' has " + std::to_string(tiles_.size()) +
                                " numbers; give one, or one per observation dimension (" +
                                std::to_string(n) + ")");
  for (size_t j = 0; j < n; ++j)
    if (tiles_[j] < 1)
      throw sdk::invalid_argument("tile coding: 'tiles' for dimension " + std::to_string(j) +
                                  " is 0; it needs at least 1");
  if (hash_size_ > 0) {
    if (hash_size_ > std::numeric_limits<uint32_t>::max())
      throw sdk::invalid_argument("tile coding: 'hash_size' " + std::to_string(hash_size_) +
                                  " exceeds 2^32 - 1");
    dimension_ = hash_size_;
  } else {
    stride_.resize(n);
    double per_tiling = 1.0;
    for (size_t j = 0; j < n; ++j) {
      stride_[j] = static_cast<uint64_t>(per_tiling);
      per_tiling *= tiles_[j] + 1.0;
    }
    const double d = per_tiling * tilings_;
    if (d > 1e8)
      throw sdk::invalid_argument("tile coding: " + std::to_string(tilings_) +
                                  " tilings of this "
                                  "grid need " +
                                  std::to_string(d) +
                                  " features; use fewer tiles "
                                  "or set 'hash_size' (at most 1e8 unhashed)");
    dimension_ = static_cast<size_t>(d);
  }
  u_.resize(n);
  coords_.resize(n + 1);
}

void TileCoding::compute(std::span<const double> s, FeatureVector& x) const {
  x.clear();
  normalizer_.normalize(s, u_);
  const size_t n = u_.size();
  const int64_t N = tilings_;
  const uint64_t per_tiling = dimension_ / (hash_size_ > 0 ? 1 : tilings_);
  for (int64_t t = 0; t < N; ++t) {
    coords_[0] = t;
    uint64_t index = hash_size_ > 0 ? 0 : static_cast<uint64_t>(t) * per_tiling;
    for (size_t j = 0; j < n; ++j) {
      // Position in units of 1/N of a tile, then shifted by this tiling's
      // displacement (2j + 1)·t (mod N) and cut into whole tiles.
      const auto q = static_cast<int64_t>(std::floor(u_[j] * tiles_[j] * N));
      const int64_t displacement = (static_cast<int64_t>(2 * j + 1) * t) % N;
      const int64_t c = (q + displacement) / N;  // in [0, tiles[j]]
      coords_[j + 1] = c;
      if (hash_size_ == 0) index += static_cast<uint64_t>(c) * stride_[j];
    }
    if (hash_size_ > 0) index = hash_coords(coords_) % hash_size_;
    x.push(static_cast<uint32_t>(index), 1.0);
  }
}

}  // namespace rl::features
