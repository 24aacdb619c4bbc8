// rl/features/feature_vector.hpp — a feature vector x(s) and the interface
// every feature family implements.
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace rl::features {

// x(s) as (index, value) pairs. Tile coding lists only its active (value 1)
// features; the dense bases list all d entries. An index may repeat (hashed
// tiles that collide); the pairs then add up.
struct FeatureVector {
  std::vector<uint32_t> index;
  std::vector<double> value;

  void clear() {
    index.clear();
    value.clear();
  }
  void push(uint32_t i, double v) {
    index.push_back(i);
    value.push_back(v);
  }
  size_t size() const { return index.size(); }

  // w[offset : offset + d] · x
  double dot(std::span<const double> w, size_t offset = 0) const;
  // w[offset : offset + d] += scale · x
  void add_to(std::span<double> w, double scale, size_t offset = 0) const;
  // w[offset + i] += scale · rate[i] · x_i: per-feature step sizes.
  void add_to(std::span<double> w, double scale, std::span<const double> rate,
              size_t offset = 0) const;
  // x as a dense vector of dimension d.
  Eigen::VectorXd dense(size_t d) const;
};

// A feature family: maps a raw observation s to x(s) ∈ R^d.
class Features {
 public:
  virtual ~Features() = default;
  // d, the length of x(s).
  virtual size_t dimension() const = 0;
  // Writes x(s) into `x` (cleared first).
  virtual void compute(std::span<const double> s, FeatureVector& x) const = 0;
};

}  // namespace rl::features
