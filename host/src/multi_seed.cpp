#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <rl/host/errors.hpp>
#include <rl/host/multi_seed.hpp>
#include <rl/host/processes.hpp>
#include <rl/host/results.hpp>

#include "suggest.hpp"

namespace fs = std::filesystem;

namespace rl::host {

namespace {

// One expectation across seeds from its per-seed values and verdicts.
AcrossSeeds across(const Expectation& e, std::vector<double> values,
                   const std::vector<bool>& passed) {
  AcrossSeeds a;
  a.expectation = e;
  a.values = std::move(values);
  for (bool p : passed)
    if (p) ++a.seeds_passed;
  a.mean = mean_std(a.values).mean;
  if (e.per_seed) {
    a.seeds_needed = e.min_seeds.value_or(static_cast<int64_t>(a.values.size()));
    a.passed = a.seeds_passed >= a.seeds_needed;
  } else {
    a.passed = (!e.min || a.mean >= *e.min) && (!e.max || a.mean <= *e.max);
  }
  return a;
}

nlohmann::ordered_json finite(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

// What a child process reports before it exits with `status`.
int report(const char* kind, const std::string& dir, const char* what, int status) {
  std::fprintf(stderr, "rlhost: %s: %s: %s\n", kind, dir.c_str(), what);
  return status;
}

// run_into_folder in a child process: its exit status says how it ended.
int run_in_child(const FolderRun& run, Registry& registry, const RunOptions& options) {
  try {
    run_into_folder(run.scenario, registry, options, run.dir);
    return kExitPassed;
  } catch (const Halted&) {
    return kExitHalted;
  } catch (const RunStopped& e) {
    return report(e.partial().status == "interrupted" ? "interrupted" : "run failed", run.dir,
                  e.what(), e.exit_status());
  } catch (const UsageError& e) {
    return report("error", run.dir, e.what(), kExitUsage);
  } catch (const PluginError& e) {
    return report("plugin error", run.dir, e.what(), kExitPluginFailed);
  } catch (const std::exception& e) {
    return report("internal error", run.dir, e.what(), kExitPluginFailed);
  }
}

}  // namespace

std::vector<SeedRun> run_each_seed(const Scenario& scenario, Registry& registry,
                                   const RunOptions& options,
                                   const std::function<void(const SeedRun&)>& after_each) {
  std::vector<SeedRun> runs;
  for (uint64_t seed : scenario.seeds) {
    Scenario one = scenario;
    one.seed = seed;
    RunOptions seed_options = options;
    if (!options.checkpoint_dir.empty())
      seed_options.checkpoint_dir = options.checkpoint_dir + "/seed-" + std::to_string(seed);
    SeedRun run{seed, run_scenario(one, registry, seed_options), {}, true};
    run.expectations = check_expectations(one, run.result);
    for (const auto& e : run.expectations) run.passed = run.passed && e.passed;
    if (after_each) after_each(run);
    runs.push_back(std::move(run));
  }
  return runs;
}

std::vector<AcrossSeeds> check_across_seeds(const Scenario& s, const std::vector<SeedRun>& runs) {
  std::vector<AcrossSeeds> out;
  for (size_t i = 0; i < s.expect.size(); ++i) {
    std::vector<double> values;
    std::vector<bool> passed;
    for (const auto& run : runs) {
      values.push_back(run.expectations[i].value);
      passed.push_back(run.expectations[i].passed);
    }
    out.push_back(across(s.expect[i], std::move(values), passed));
  }
  return out;
}

FolderResult run_into_folder(const Scenario& scenario, Registry& registry, RunOptions options,
                             const std::string& dir) {
  options.checkpoint_dir = dir;
  // Nothing is written for a run refused before its first episode.
  auto write = [&](const RunResult& result, const std::vector<ExpectationResult>& expectations,
                   bool passed) {
    write_scenario_copy(dir, scenario, options.agent_override);
    write_results(dir, scenario, result, expectations, passed);
  };
  FolderResult out;
  try {
    out.result = run_scenario(scenario, registry, options);
  } catch (const RunStopped& e) {
    write(e.partial(), {}, false);
    throw;
  }
  try {
    out.expectations = check_expectations(scenario, out.result);
  } catch (const UsageError& e) {  // a figure that cannot be computed
    out.result.status = "failed";
    out.result.reason = e.what();
    write(out.result, {}, false);
    throw;
  }
  for (const auto& e : out.expectations) out.passed = out.passed && e.passed;
  write(out.result, out.expectations, out.passed);
  return out;
}

void run_into_folders(const std::vector<FolderRun>& runs, Registry& registry,
                      const RunOptions& options, unsigned jobs,
                      const std::function<void(size_t)>& after_each) {
  if (jobs <= 1) {
    for (size_t i = 0; i < runs.size(); ++i) {
      run_into_folder(runs[i].scenario, registry, options, runs[i].dir);
      if (after_each) after_each(i);
    }
    return;
  }
  RunOptions child = options;
  child.progress = false;  // several bars on one terminal would be noise
  const auto status = run_in_child_processes(
      runs.size(), jobs, [&](size_t i) { return run_in_child(runs[i], registry, child); },
      [&](size_t i, int code) {
        if (code == 0 && after_each) after_each(i);
      });
  bool halted = false;
  for (size_t i = 0; i < runs.size(); ++i)
    if (status[i] == 128 + SIGINT || status[i] == 128 + SIGTERM)
      throw SeedsStopped(runs[i].dir + ": stopped by a signal; it wrote what it had", status[i]);
  for (size_t i = 0; i < runs.size(); ++i) {
    const std::string& dir = runs[i].dir;
    if (status[i] == kExitUsage) throw UsageError(dir + ": this run stopped with the error above");
    if (status[i] == kExitHalted) halted = true;
    if (status[i] > 128)
      throw PluginError(dir + ": the process of this run was killed by signal " +
                        std::to_string(status[i] - 128));
    if (status[i] != 0 && status[i] != kExitHalted && status[i] != -1)
      throw PluginError(dir + ": this run failed with the error above");
  }
  if (halted) throw Halted("halted at a checkpoint (--halt-after)");
  for (size_t i = 0; i < runs.size(); ++i)
    if (status[i] == -1) throw PluginError(runs[i].dir + ": could not start a process for it");
}

const FigureAcrossSeeds* SeedsSummary::figure(const std::string& name) const {
  for (const auto& f : figures)
    if (f.name == name) return &f;
  return nullptr;
}

SeedsSummary summarise_seeds(const Scenario& s, const std::vector<RunFolder>& runs) {
  SeedsSummary out;
  for (const auto& r : runs) out.seeds.push_back(r.seed);
  if (!runs.empty()) {
    for (const auto& [name, value] : runs[0].figures) {
      (void)value;
      FigureAcrossSeeds f;
      f.name = name;
      for (const auto& r : runs)
        if (auto v = figure_value(r, name)) f.values.push_back(*v);
      f.stats = across_seeds(f.values);
      out.figures.push_back(std::move(f));
    }
  }
  for (const auto& e : s.expect) {
    std::vector<double> values;
    std::vector<bool> passed;
    for (const auto& r : runs) {
      const auto v = figure_value(r, e.figure);
      if (!v) {
        std::vector<std::string> names;
        for (const auto& f : r.figures) names.push_back(f.first);
        throw UsageError(e.where + ": the run in " + r.dir + " has no figure '" + e.figure + "'" +
                         did_you_mean(e.figure, names) + "; it has: " + join(names, ", "));
      }
      values.push_back(*v);
      passed.push_back((!e.min || *v >= *e.min) && (!e.max || *v <= *e.max));
    }
    out.checks.push_back(across(e, std::move(values), passed));
    out.passed = out.passed && out.checks.back().passed;
  }
  return out;
}

std::string mean_std_ci_text(const AcrossSeedsStats& m) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.4g ± %.2g [%.4g, %.4g]", m.mean, m.std, m.ci95.low,
                m.ci95.high);
  return buf;
}

void write_seeds_summary(const std::string& dir, const Scenario& s,
                         const std::vector<RunFolder>& runs, const SeedsSummary& summary) {
  using json = nlohmann::ordered_json;
  json j;
  j["scenario"] = s.name;
  j["description"] = s.description;
  j["env"] = runs.empty() ? "" : runs[0].env_id;
  j["agent"] = runs.empty() ? "" : runs[0].agent_id;
  json seeds = json::array(), folders = json::array();
  std::error_code ec;
  const fs::path base = fs::weakly_canonical(dir, ec);
  for (const auto& r : runs) {
    seeds.push_back(r.seed);
    folders.push_back(fs::weakly_canonical(r.dir, ec).lexically_relative(base).string());
  }
  j["seeds"] = seeds;
  j["runs"] = folders;
  j["statistics"] = {
      {"std", "sample standard deviation (n - 1) across seeds"},
      {"ci95", "95% percentile bootstrap interval of the mean across seeds, " +
                   std::to_string(kBootstrapResamples) + " resamples, fixed seed " +
                   std::to_string(kBootstrapSeed)},
      {"iqm", "interquartile mean: the mean after dropping floor(n/4) seeds from each end"}};

  json figs = json::object();
  for (const auto& f : summary.figures) {
    json x;
    x["mean"] = finite(f.stats.mean);
    x["std"] = finite(f.stats.std);
    x["ci95"] = json::array({finite(f.stats.ci95.low), finite(f.stats.ci95.high)});
    x["iqm"] = finite(f.stats.iqm);
    x["text"] = mean_std_ci_text(f.stats);
    json per = json::array();
    for (double v : f.values) per.push_back(finite(v));
    x["per_seed"] = per;
    figs[f.name] = x;
  }
  j["figures"] = figs;

  json expect = json::array();
  for (const auto& c : summary.checks) {
    json x;
    x["figure"] = c.expectation.figure;
    if (c.expectation.min) x["min"] = *c.expectation.min;
    if (c.expectation.max) x["max"] = *c.expectation.max;
    x["per_seed"] = c.expectation.per_seed;
    if (c.expectation.per_seed) {
      x["seeds_passed"] = c.seeds_passed;
      x["seeds_needed"] = c.seeds_needed;
    }
    x["mean"] = finite(c.mean);
    json per = json::array();
    for (double v : c.values) per.push_back(finite(v));
    x["per_seed_values"] = per;
    x["passed"] = c.passed;
    expect.push_back(x);
  }
  j["expect"] = expect;
  j["passed"] = summary.passed;
  fs::create_directories(dir, ec);
  if (ec) throw UsageError("cannot create the output folder '" + dir + "': " + ec.message());
  write_file_atomic((fs::path(dir) / "summary.json").string(), j.dump(2) + "\n");
}

}  // namespace rl::host
