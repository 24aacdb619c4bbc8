// rl/features/box_normalizer.hpp — maps an observation box onto [0, 1]^n.
#pragma once

#include <rl/sdk/space.hpp>
#include <span>
#include <vector>

namespace rl::features {

// u_j = (s_j − low_j) / (high_j − low_j), clipped to [0, 1].
class BoxNormalizer {
 public:
  // Bounds given explicitly; every one finite with low < high.
  BoxNormalizer(std::vector<double> low, std::vector<double> high);

  // Bounds from the observation box, replaced by `low` / `high` where those
  // are non-empty (one element per dimension). Throws a message that names
  // `low_name` / `high_name` when a dimension is unbounded and no explicit
  // bound is given.
  static BoxNormalizer from_space(const sdk::Space& box, const std::vector<double>& low,
                                  const std::vector<double>& high, const char* low_name,
                                  const char* high_name);

  size_t dimensions() const { return low_.size(); }
  void normalize(std::span<const double> s, std::span<double> u) const;
  const std::vector<double>& low() const { return low_; }
  const std::vector<double>& high() const { return high_; }

 private:
  std::vector<double> low_, high_;
};

}  // namespace rl::features
