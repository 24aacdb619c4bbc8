#include <cmath>
#include <rl/features/exponents.hpp>
#include <rl/sdk/error.hpp>
#include <string>

namespace rl::features {

std::vector<std::vector<uint32_t>> all_exponents(uint32_t order, size_t dimensions) {
  const double count = std::pow(order + 1.0, static_cast<double>(dimensions));
  if (count > 1e6)
    throw sdk::invalid_argument("basis of 'order' " + std::to_string(order) + " over " +
                                std::to_string(dimensions) + " dimensions has " +
                                std::to_string(count) + " features; at most 1e6 are allowed");
  std::vector<std::vector<uint32_t>> out;
  std::vector<uint32_t> c(dimensions, 0);
  for (size_t i = 0; i < static_cast<size_t>(count); ++i) {
    out.push_back(c);
    for (size_t j = 0; j < dimensions; ++j) {
      if (++c[j] <= order) break;
      c[j] = 0;
    }
  }
  return out;
}

}  // namespace rl::features
