// rl/host/statistics.hpp — figures across seeds, as papers report them:
// mean ± sample standard deviation, a 95% bootstrap confidence interval of
// the mean, and the interquartile mean (Agarwal et al. 2021, "Deep RL at the
// edge of the statistical precipice", the rliable library).
#pragma once

#include <cstdint>
#include <vector>

namespace rl::host {

// Mean and sample standard deviation (n − 1; 0 for one value).
struct MeanStd {
  double mean, std;
};
MeanStd mean_std(const std::vector<double>& values);

// The bootstrap: kBootstrapResamples resamples with replacement, index draws
// from splitmix64 seeded with kBootstrapSeed, so the same values give the
// same interval on every machine.
inline constexpr int kBootstrapResamples = 10000;
inline constexpr uint64_t kBootstrapSeed = 20210901;

struct Interval {
  double low, high;
};
// The percentile bootstrap interval of the mean at `level` (0.95): the
// (1 − level)/2 and (1 + level)/2 quantiles (linear interpolation between
// order statistics) of the means of the resamples. The values are sorted
// first, so their order does not matter. One value: [x, x]; none, or a NaN
// among them: NaN.
Interval bootstrap_ci(const std::vector<double>& values, double level = 0.95,
                      int resamples = kBootstrapResamples, uint64_t seed = kBootstrapSeed);

// The interquartile mean: the mean of the values left after dropping
// floor(n/4) from each end of the sorted values (scipy.stats.trim_mean(x,
// 0.25), which rliable uses). NaN for no values or a NaN among them.
double interquartile_mean(const std::vector<double>& values);

// Everything above for one figure.
struct AcrossSeedsStats {
  double mean, std;
  Interval ci95;
  double iqm;
};
AcrossSeedsStats across_seeds(const std::vector<double>& values);

}  // namespace rl::host
