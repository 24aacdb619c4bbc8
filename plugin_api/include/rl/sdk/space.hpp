// rl/sdk/space.hpp — observation and action spaces, owning their bounds.
#pragma once

#include <rl/plugin.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <rl/sdk/error.hpp>
#include <span>
#include <string>
#include <vector>

namespace rl::sdk {

class Space {
 public:
  static Space discrete(uint64_t n) {
    if (n == 0) throw invalid_argument("a discrete space needs n >= 1");
    Space s;
    s.kind_ = RL_SPACE_DISCRETE;
    s.n_ = n;
    s.n_double_ = static_cast<double>(n);
    return s;
  }
  // A box of the given shape; `low` and `high` have one element per entry
  // (or one element, broadcast to all).
  static Space box(std::vector<uint64_t> shape, std::vector<double> low, std::vector<double> high) {
    if (shape.empty() || shape.size() > RL_SPACE_MAX_RANK)
      throw invalid_argument("a box needs 1 to 4 dimensions");
    uint64_t size = 1;
    for (auto d : shape) size *= d;
    if (size == 0) throw invalid_argument("a box needs a non-zero extent in every dimension");
    if (low.size() == 1) low.assign(size, low[0]);
    if (high.size() == 1) high.assign(size, high[0]);
    if (low.size() != size || high.size() != size)
      throw invalid_argument("box bounds must have one element per entry");
    for (uint64_t i = 0; i < size; ++i)
      if (!(low[i] <= high[i])) throw invalid_argument("box bounds need low <= high");
    Space s;
    s.kind_ = RL_SPACE_BOX;
    s.size_ = size;
    s.shape_ = std::move(shape);
    s.low_ = std::move(low);
    s.high_ = std::move(high);
    return s;
  }
  static Space box(uint64_t size, double low, double high) {
    return box(std::vector<uint64_t>{size}, std::vector<double>{low}, std::vector<double>{high});
  }
  // Copies a C description (for agents, which receive their spaces).
  static Space from_c(const rl_space_t& c) {
    if (c.kind == RL_SPACE_DISCRETE) return discrete(c.n);
    if (c.kind != RL_SPACE_BOX)
      throw invalid_argument("unknown space kind " + std::to_string(c.kind));
    std::vector<uint64_t> shape(c.shape, c.shape + c.rank);
    return box(shape, std::vector<double>(c.low, c.low + c.size),
               std::vector<double>(c.high, c.high + c.size));
  }

  bool is_discrete() const { return kind_ == RL_SPACE_DISCRETE; }
  bool is_box() const { return kind_ == RL_SPACE_BOX; }
  uint64_t n() const { return n_; }
  const std::vector<uint64_t>& shape() const { return shape_; }
  const std::vector<double>& low() const { return low_; }
  const std::vector<double>& high() const { return high_; }
  // Number of doubles in a flat value.
  uint64_t size() const { return size_; }

  // True when `value` lies in the space: plugin.h's rl_space_contains (its
  // discrete case written here with n cached, as it runs on every step).
  bool contains(std::span<const double> value) const {
    if (value.size() != size()) return false;
    if (is_discrete()) {
      const double x = value[0];
      return x >= 0.0 && x < n_double_ && x == static_cast<double>(static_cast<uint64_t>(x));
    }
    const rl_space_t c = to_c();
    return rl_space_contains(&c, value.data()) != 0;
  }

  // A C view of this space, valid while this object lives unchanged.
  rl_space_t to_c() const {
    rl_space_t c{};
    c.kind = kind_;
    c.size = size();
    if (is_discrete()) {
      c.n = n_;
    } else {
      c.rank = static_cast<uint32_t>(shape_.size());
      for (size_t i = 0; i < shape_.size(); ++i) c.shape[i] = shape_[i];
      c.low = low_.data();
      c.high = high_.data();
    }
    return c;
  }

 private:
  uint32_t kind_ = RL_SPACE_DISCRETE;
  uint64_t n_ = 1;
  double n_double_ = 1.0;
  uint64_t size_ = 1;  // elements of a flat value
  std::vector<uint64_t> shape_;
  std::vector<double> low_, high_;
};

}  // namespace rl::sdk
