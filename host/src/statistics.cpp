#include <algorithm>
#include <cmath>
#include <limits>
#include <rl/host/seeds.hpp>
#include <rl/host/statistics.hpp>

namespace rl::host {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The p-quantile of sorted values, interpolating linearly between order
// statistics (Hyndman & Fan type 7, numpy's default).
double quantile(const std::vector<double>& sorted, double p) {
  const double h = p * static_cast<double>(sorted.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

// A uniform index in [0, n) from a 64-bit draw, n < 2^32: the high 32 bits
// scaled by n (Lemire's multiply-shift; its bias, under n / 2^32, is far
// below the bootstrap's own error).
size_t index_below(uint64_t draw, size_t n) {
  return static_cast<size_t>(((draw >> 32) * static_cast<uint64_t>(n)) >> 32);
}

bool has_nan(const std::vector<double>& v) {
  return std::any_of(v.begin(), v.end(), [](double x) { return std::isnan(x); });
}

}  // namespace

MeanStd mean_std(const std::vector<double>& v) {
  if (v.empty()) return {0.0, 0.0};
  double sum = 0;
  for (double x : v) sum += x;
  const double mean = sum / static_cast<double>(v.size());
  if (v.size() < 2) return {mean, 0.0};
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return {mean, std::sqrt(ss / static_cast<double>(v.size() - 1))};
}

Interval bootstrap_ci(const std::vector<double>& values, double level, int resamples,
                      uint64_t seed) {
  if (values.empty() || resamples < 1 || has_nan(values)) return {kNaN, kNaN};
  std::vector<double> x = values;
  std::sort(x.begin(), x.end());
  if (x.size() == 1) return {x[0], x[0]};
  const size_t n = x.size();
  std::vector<double> means(static_cast<size_t>(resamples));
  uint64_t state = seed;
  for (auto& m : means) {
    double sum = 0;
    for (size_t i = 0; i < n; ++i) {
      sum += x[index_below(splitmix64(state), n)];
      state += 0x9e3779b97f4a7c15ULL;  // the splitmix64 sequence: seed + k·γ, mixed
    }
    m = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  const double tail = (1.0 - level) / 2.0;
  return {quantile(means, tail), quantile(means, 1.0 - tail)};
}

double interquartile_mean(const std::vector<double>& values) {
  if (values.empty() || has_nan(values)) return kNaN;
  std::vector<double> x = values;
  std::sort(x.begin(), x.end());
  const size_t cut = x.size() / 4;
  double sum = 0;
  for (size_t i = cut; i < x.size() - cut; ++i) sum += x[i];
  return sum / static_cast<double>(x.size() - 2 * cut);
}

AcrossSeedsStats across_seeds(const std::vector<double>& values) {
  const MeanStd m = mean_std(values);
  return {m.mean, m.std, bootstrap_ci(values), interquartile_mean(values)};
}

}  // namespace rl::host
