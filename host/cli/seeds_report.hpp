// What rlhost prints after a multi-seed run (run --seeds, aggregate).
#pragma once

#include <rl/host/multi_seed.hpp>
#include <string>

namespace rl::cli {

// eval.mean_return and each expectation's figure across seeds (mean ± std,
// 95% bootstrap interval, IQM), each expectation's verdict, and the result.
void print_seeds_summary(const host::SeedsSummary& summary, const std::string& out_dir);

}  // namespace rl::cli
