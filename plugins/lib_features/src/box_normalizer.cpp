#include <algorithm>
#include <cmath>
#include <rl/features/box_normalizer.hpp>
#include <sstream>
#include <string>

namespace rl::features {

namespace {
std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}
}  // namespace

BoxNormalizer::BoxNormalizer(std::vector<double> low, std::vector<double> high)
    : low_(std::move(low)), high_(std::move(high)) {
  if (low_.empty() || low_.size() != high_.size())
    throw sdk::invalid_argument("feature bounds: low has " + std::to_string(low_.size()) +
                                " elements and high " + std::to_string(high_.size()) +
                                "; they need the same, non-zero number");
  for (size_t j = 0; j < low_.size(); ++j)
    if (!std::isfinite(low_[j]) || !std::isfinite(high_[j]) || !(low_[j] < high_[j]))
      throw sdk::invalid_argument("feature bounds: dimension " + std::to_string(j) + " has [" +
                                  num(low_[j]) + ", " + num(high_[j]) +
                                  "]; each needs finite bounds with low < high");
}

BoxNormalizer BoxNormalizer::from_space(const sdk::Space& box, const std::vector<double>& low,
                                        const std::vector<double>& high, const char* low_name,
                                        const char* high_name) {
  if (!box.is_box())
    throw sdk::invalid_argument(
        "linear features need a box observation space; this one is discrete");
  const size_t n = box.size();
  if (!low.empty() && low.size() != n)
    throw sdk::invalid_argument(std::string("'") + low_name + "' has " +
                                std::to_string(low.size()) + " elements; the observation has " +
                                std::to_string(n));
  if (!high.empty() && high.size() != n)
    throw sdk::invalid_argument(std::string("'") + high_name + "' has " +
                                std::to_string(high.size()) + " elements; the observation has " +
                                std::to_string(n));
  std::vector<double> lo = low.empty() ? box.low() : low;
  std::vector<double> hi = high.empty() ? box.high() : high;
  for (size_t j = 0; j < n; ++j)
    if (!std::isfinite(lo[j]) || !std::isfinite(hi[j]))
      throw sdk::invalid_argument(
          "observation dimension " + std::to_string(j) + " is unbounded ([" + num(lo[j]) + ", " +
          num(hi[j]) +
          "]), so features cannot normalise it; give finite bounds for every "
          "dimension with '" +
          low_name + "' and '" + high_name + "'");
  return BoxNormalizer(std::move(lo), std::move(hi));
}

void BoxNormalizer::normalize(std::span<const double> s, std::span<double> u) const {
  for (size_t j = 0; j < low_.size(); ++j)
    u[j] = std::clamp((s[j] - low_[j]) / (high_[j] - low_[j]), 0.0, 1.0);
}

}  // namespace rl::features
