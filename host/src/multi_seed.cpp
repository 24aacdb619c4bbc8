#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <rl/host/multi_seed.hpp>
#include <rl/host/results.hpp>

namespace rl::host {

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

std::vector<AcrossSeeds> check_across_seeds(const Scenario& s, const std::vector<SeedRun>& runs) {
  std::vector<AcrossSeeds> out;
  for (size_t i = 0; i < s.expect.size(); ++i) {
    AcrossSeeds a;
    a.expectation = s.expect[i];
    for (const auto& run : runs) {
      a.values.push_back(run.expectations[i].value);
      if (run.expectations[i].passed) ++a.seeds_passed;
    }
    a.mean = mean_std(a.values).mean;
    const auto& e = a.expectation;
    if (e.per_seed) {
      a.seeds_needed = e.min_seeds.value_or(static_cast<int64_t>(runs.size()));
      a.passed = a.seeds_passed >= a.seeds_needed;
    } else {
      a.passed = (!e.min || a.mean >= *e.min) && (!e.max || a.mean <= *e.max);
    }
    out.push_back(std::move(a));
  }
  return out;
}

namespace {

std::string pm(const MeanStd& m) { return significant(m.mean, 5) + " ± " + significant(m.std, 3); }

nlohmann::ordered_json finite(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

}  // namespace

void write_seed_summary(const std::string& dir, const Scenario& s, const std::vector<SeedRun>& runs,
                        const std::vector<AcrossSeeds>& checks, bool passed) {
  using json = nlohmann::ordered_json;
  json j;
  j["scenario"] = s.name;
  j["description"] = s.description;
  j["env"] = runs.empty() ? "" : runs[0].result.env_id;
  j["agent"] = runs.empty() ? "" : runs[0].result.agent_id;
  json seeds = json::array(), folders = json::array();
  for (const auto& r : runs) {
    seeds.push_back(r.seed);
    folders.push_back("seed-" + std::to_string(r.seed));
  }
  j["seeds"] = seeds;
  j["runs"] = folders;

  // Every figure of the first run, across all runs.
  json figs = json::object();
  if (!runs.empty()) {
    const auto first = figures(runs[0].result);
    for (size_t k = 0; k < first.size(); ++k) {
      std::vector<double> values;
      for (const auto& r : runs) {
        for (const auto& [name, value] : figures(r.result))
          if (name == first[k].first) values.push_back(value);
      }
      const MeanStd m = mean_std(values);
      json f;
      f["mean"] = finite(m.mean);
      f["std"] = finite(m.std);
      f["text"] = pm(m);
      json per = json::array();
      for (double v : values) per.push_back(finite(v));
      f["per_seed"] = per;
      figs[first[k].first] = f;
    }
  }
  j["figures"] = figs;

  json expect = json::array();
  for (const auto& c : checks) {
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
  j["passed"] = passed;
  std::filesystem::create_directories(dir);
  write_file_atomic((std::filesystem::path(dir) / "summary.json").string(), j.dump(2) + "\n");
}

}  // namespace rl::host
