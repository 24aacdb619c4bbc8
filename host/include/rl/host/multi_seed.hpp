// rl/host/multi_seed.hpp — one scenario over several seeds, aggregated as
// papers report it: mean ± standard deviation across seeds, a 95% bootstrap
// confidence interval and the interquartile mean (rl/host/statistics.hpp).
#pragma once

#include <cstdint>
#include <functional>
#include <rl/host/run_folder.hpp>
#include <rl/host/runner.hpp>
#include <rl/host/scenario.hpp>
#include <rl/host/statistics.hpp>
#include <string>
#include <vector>

namespace rl::host {

struct SeedRun {
  uint64_t seed;
  RunResult result;
  std::vector<ExpectationResult> expectations;
  bool passed;
};

struct AcrossSeeds {
  Expectation expectation;
  std::vector<double> values;  // per seed, in run order
  double mean = 0.0;
  int64_t seeds_passed = 0;  // per-seed checks passed
  int64_t seeds_needed = 0;  // per_seed: min_seeds (default all)
  bool passed = false;
};

// Runs the scenario once per seed of scenario.seeds, each with its
// expectations checked, calling `after_each` as each run finishes. With
// options.checkpoint_dir set, seed s checkpoints into checkpoint_dir/seed-<s>.
std::vector<SeedRun> run_each_seed(const Scenario& scenario, Registry& registry,
                                   const RunOptions& options,
                                   const std::function<void(const SeedRun&)>& after_each = {});

// Each expectation across the runs: per seed (with min_seeds) or on the mean.
std::vector<AcrossSeeds> check_across_seeds(const Scenario& scenario,
                                            const std::vector<SeedRun>& runs);

// One run of `scenario` (its seed: scenario.seed) into DIR: scenario.toml
// (rl/host/run_folder.hpp), then write_results (checkpoints into DIR too).
// A run that stops after it started (RunStopped), or whose expectations
// cannot be computed (UsageError), first writes what it has there, with its
// status and reason, then throws on.
struct FolderResult {
  RunResult result;
  std::vector<ExpectationResult> expectations;
  bool passed = true;
};
FolderResult run_into_folder(const Scenario& scenario, Registry& registry, RunOptions options,
                             const std::string& dir);

// Thrown by run_into_folders when a seed's process was stopped by SIGINT or
// SIGTERM (it wrote what it had): the exit status 128 + signal.
class SeedsStopped : public std::runtime_error {
 public:
  SeedsStopped(const std::string& what, int exit_status)
      : std::runtime_error(what), exit_status_(exit_status) {}
  int exit_status() const { return exit_status_; }

 private:
  int exit_status_;
};

struct FolderRun {
  Scenario scenario;
  std::string dir;
};
// run_into_folder for each, `jobs` at a time: with jobs = 1 here, one after
// another; with more, each in a child process (rl/host/processes.hpp) that
// writes its folder and exits, so the folders are the same either way.
// after_each(i) is called here once folder i is complete. A failed run
// stops new ones from starting and throws as it would have here (its
// message is printed by its process): UsageError, PluginError, or Halted.
void run_into_folders(const std::vector<FolderRun>& runs, Registry& registry,
                      const RunOptions& options, unsigned jobs,
                      const std::function<void(size_t)>& after_each = {});

// Every figure across the seed folders, and the expectations across them.
struct FigureAcrossSeeds {
  std::string name;
  std::vector<double> values;  // per folder, in order
  AcrossSeedsStats stats;
};
struct SeedsSummary {
  std::vector<uint64_t> seeds;
  std::vector<FigureAcrossSeeds> figures;  // those of the first folder, in its order
  std::vector<AcrossSeeds> checks;
  bool passed = true;
  const FigureAcrossSeeds* figure(const std::string& name) const;
};
// Throws UsageError when an expectation names a figure the runs lack.
SeedsSummary summarise_seeds(const Scenario& scenario, const std::vector<RunFolder>& runs);

// Writes DIR/summary.json: the seeds, the run folders (relative to DIR),
// every figure's per-seed values, mean, standard deviation, 95% bootstrap
// interval and interquartile mean, and the expectations.
void write_seeds_summary(const std::string& dir, const Scenario& scenario,
                         const std::vector<RunFolder>& runs, const SeedsSummary& summary);

// "0.7412 ± 0.012 [0.7331, 0.7502]": mean ± std [95% interval].
std::string mean_std_ci_text(const AcrossSeedsStats& stats);

}  // namespace rl::host
