#include "seeds_report.hpp"

#include <cstdio>
#include <rl/host/results.hpp>

namespace rl::cli {

void print_seeds_summary(const host::SeedsSummary& summary, const std::string& out_dir) {
  std::vector<std::string> shown = {"eval.mean_return"};
  for (const auto& c : summary.checks) {
    bool seen = false;
    for (const auto& s : shown) seen = seen || s == c.expectation.figure;
    if (!seen) shown.push_back(c.expectation.figure);
  }
  std::printf("across %zu seeds: mean ± std [95%% bootstrap interval], interquartile mean\n",
              summary.seeds.size());
  for (const auto& name : shown) {
    const host::FigureAcrossSeeds* f = summary.figure(name);
    if (f == nullptr) continue;
    std::printf("          %-28s %s  IQM %.4g\n", name.c_str(),
                host::mean_std_ci_text(f->stats).c_str(), f->stats.iqm);
  }
  for (const auto& c : summary.checks) {
    if (c.expectation.per_seed)
      std::printf("expect    %-28s %lld of %zu seeds pass (need %lld)  %s\n",
                  c.expectation.figure.c_str(), static_cast<long long>(c.seeds_passed),
                  summary.seeds.size(), static_cast<long long>(c.seeds_needed),
                  c.passed ? "pass" : "FAIL");
    else
      std::printf("expect    %-28s mean %-12s %s\n", c.expectation.figure.c_str(),
                  host::format_number(c.mean).c_str(), c.passed ? "pass" : "FAIL");
  }
  std::printf("result    %s -> %s\n", summary.passed ? "PASSED" : "FAILED", out_dir.c_str());
}

}  // namespace rl::cli
