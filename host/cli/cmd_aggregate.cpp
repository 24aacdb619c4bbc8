// rlhost aggregate — run folders made separately, aggregated as one
// multi-seed run.
#include <cstdio>
#include <filesystem>
#include <rl/host/errors.hpp>
#include <rl/host/multi_seed.hpp>
#include <rl/host/run_folder.hpp>
#include <rl/host/sweep.hpp>

#include "commands.hpp"
#include "seeds_report.hpp"

namespace rl::cli {

namespace {

const char* const kAggregateHelp =
    R"(usage: rlhost aggregate DIR... [--out DIR] [--metric FIGURE] [--minimize] [--quiet]

Aggregates run folders made separately (say, one seed per cluster job, each
with rlhost run --seed S --out DIR) as rlhost run --seeds would have: each
DIR is a run's folder, or a multi-seed folder (its seed folders are taken).
The runs must have run the same scenario (every key of their scenario.toml,
the plugins and their resolved parameters) apart from the seed, and no seed
twice; otherwise nothing is written and the first key that differs is named.

Writes to --out DIR (default runs/<scenario-name>-aggregate/):
  summary.json   as rlhost run --seeds writes it: every figure's per-seed
                 values, mean, std, 95% bootstrap interval and IQM, and the
                 scenario's expectations across the seeds
  sweep.csv, sweep.md   the table rlhost sweep writes, with this one row

The exit status is 0 when the expectations across seeds pass, 1 when not.

  --out DIR         where the results go
  --metric FIGURE, --minimize   which figure the table marks best by (as sweep)
  --quiet           no summary on stdout
)";

}  // namespace

int cmd_aggregate(Args& args, const Globals& globals) {
  (void)globals;
  std::vector<std::string> dirs;
  std::string out_dir, metric;
  bool quiet = false, minimize = false;
  while (!args.done()) {
    if (auto v = args.option("--out")) {
      out_dir = *v;
    } else if (auto v = args.option("--metric")) {
      metric = *v;
    } else if (args.flag("--minimize")) {
      minimize = true;
    } else if (args.flag("--quiet") || args.flag("-q")) {
      quiet = true;
    } else if (args.flag("--help") || args.flag("-h")) {
      std::fputs(kAggregateHelp, stdout);
      return host::kExitPassed;
    } else if (args.peek().rfind("-", 0) == 0) {
      throw host::UsageError("aggregate: unknown option '" + args.peek() +
                             "' (--out, --metric, --minimize, --quiet)");
    } else {
      dirs.push_back(args.next());
    }
  }
  if (dirs.empty()) throw host::UsageError("aggregate needs run folders: rlhost aggregate DIR...");

  std::vector<host::RunFolder> folders;
  for (const auto& d : dirs)
    for (const auto& f : host::expand_run_folders(d)) folders.push_back(host::read_run_folder(f));
  host::check_same_scenario(folders);
  // The scenario as the first run ran it; the others ran the same but for the seed.
  const host::Scenario scenario =
      host::load_scenario((std::filesystem::path(folders.front().dir) / "scenario.toml").string());
  const host::BestBy by = host::best_by(scenario, metric, minimize);
  if (out_dir.empty()) out_dir = "runs/" + scenario.name + "-aggregate";

  const host::SeedsSummary summary = host::summarise_seeds(scenario, folders);
  host::write_seeds_summary(out_dir, scenario, folders, summary);
  host::CellSummary cell{{"all", {}}, ".", summary};
  host::write_sweep_tables(out_dir, "Aggregate: " + scenario.name, {}, {cell}, by);
  if (!quiet) print_seeds_summary(summary, out_dir);
  return summary.passed ? host::kExitPassed : host::kExitExpectationFailed;
}

}  // namespace rl::cli
