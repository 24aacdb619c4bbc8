// run.cpp — rlhost._core.run: a scenario run through the host library, as
// `rlhost run` runs it, its results returned as Python values (and written
// to a folder as the CLI writes them when asked).
#include <rl/host/errors.hpp>
#include <rl/host/multi_seed.hpp>
#include <rl/host/results.hpp>
#include <rl/host/run_folder.hpp>
#include <rl/host/runner.hpp>
#include <rl/host/scenario.hpp>

#include "core.hpp"

namespace rl::python {

namespace {

py::dict seed_dict(const host::SeedRun& run) {
  const host::RunResult& r = run.result;
  py::dict d;
  d["seed"] = run.seed;
  d["passed"] = run.passed;
  d["env"] = r.env_id;
  d["agent"] = r.agent_id;
  py::dict figures;
  for (const auto& [name, value] : host::figures(r)) figures[py::str(name)] = value;
  d["figures"] = figures;
  py::list expectations;
  for (const auto& e : run.expectations) {
    py::dict x;
    x["figure"] = e.expectation.figure;
    x["value"] = e.value;
    x["min"] = e.expectation.min ? py::cast(*e.expectation.min) : py::none();
    x["max"] = e.expectation.max ? py::cast(*e.expectation.max) : py::none();
    x["passed"] = e.passed;
    expectations.append(x);
  }
  d["expectations"] = expectations;
  // The episodes as columns (episodes.csv's).
  py::list phase, index, steps, ret;
  std::vector<py::list> metrics(r.metric_names.size());
  for (const auto& e : r.episodes) {
    phase.append(e.training ? "train" : "eval");
    index.append(e.index);
    steps.append(e.steps);
    ret.append(e.episode_return);
    for (size_t i = 0; i < metrics.size(); ++i)
      metrics[i].append(i < e.metrics.size() ? py::cast(e.metrics[i]) : py::none());
  }
  py::dict columns;
  columns["phase"] = phase;
  columns["episode"] = index;
  columns["steps"] = steps;
  columns["return"] = ret;
  for (size_t i = 0; i < metrics.size(); ++i) columns[py::str(r.metric_names[i])] = metrics[i];
  d["episodes"] = columns;
  py::dict agent_metrics;
  for (const auto& [name, value] : r.agent_metrics) agent_metrics[py::str(name)] = value;
  d["agent_metrics"] = agent_metrics;
  return d;
}

// `overrides`: (key, TOML value text) pairs, as --set gives them; `seeds`
// empty: the scenario's own seed (or seeds); `out` empty: write nothing.
py::dict run_scenario(const std::string& path,
                      const std::vector<std::pair<std::string, std::string>>& set,
                      const std::vector<uint64_t>& seeds, const std::string& out) {
  std::vector<host::Override> overrides;
  for (const auto& [k, v] : set) overrides.push_back({k, v});
  if (!seeds.empty()) {
    std::string list = "[";
    for (size_t i = 0; i < seeds.size(); ++i) list += (i ? ", " : "") + std::to_string(seeds[i]);
    overrides.push_back({"train.seeds", list + "]"});
  }
  host::Scenario scenario = host::load_scenario(path, overrides);
  const bool several = !scenario.seeds.empty();
  if (!several) scenario.seeds = {scenario.seed};
  host::RunOptions options;
  std::vector<host::SeedRun> runs;
  {
    // The GIL stays held: the registry is shared with make() and not
    // thread-safe.
    runs = host::run_each_seed(scenario, registry(), options, [&](const host::SeedRun& r) {
      if (out.empty()) return;
      host::Scenario one = scenario;
      one.seed = r.seed;
      const std::string dir = several ? out + "/seed-" + std::to_string(r.seed) : out;
      host::write_scenario_copy(dir, one, std::nullopt);
      host::write_results(dir, one, r.result, r.expectations, r.passed);
    });
  }
  const auto checks = host::check_across_seeds(scenario, runs);
  bool passed = true;
  for (const auto& c : checks) passed = passed && c.passed;
  if (several && !out.empty()) {  // across the seeds, as rlhost run writes it
    std::vector<host::RunFolder> folders;
    for (uint64_t seed : scenario.seeds)
      folders.push_back(host::read_run_folder(out + "/seed-" + std::to_string(seed)));
    host::write_seeds_summary(out, scenario, folders, host::summarise_seeds(scenario, folders));
  }
  py::dict d;
  d["scenario"] = scenario.name;
  d["file"] = scenario.file;
  d["passed"] = passed;
  py::list per_seed;
  for (const auto& r : runs) per_seed.append(seed_dict(r));
  d["runs"] = per_seed;
  py::list across;
  for (const auto& c : checks) {
    py::dict x;
    x["figure"] = c.expectation.figure;
    x["mean"] = c.mean;
    x["values"] = c.values;
    x["passed"] = c.passed;
    across.append(x);
  }
  d["expectations"] = across;
  return d;
}

// The host's messages name values from --set "(set on the command line)";
// here they came from set=.
py::dict run(const std::string& path, const std::vector<std::pair<std::string, std::string>>& set,
             const std::vector<uint64_t>& seeds, const std::string& out) {
  try {
    return run_scenario(path, set, seeds, out);
  } catch (const host::UsageError& e) {
    std::string msg = e.what();
    const std::string cli = "(set on the command line)";
    for (size_t at; (at = msg.find(cli)) != std::string::npos;)
      msg.replace(at, cli.size(), "(set=)");
    throw host::UsageError(msg);
  }
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run", &run, py::arg("path"), py::arg("set"), py::arg("seeds"), py::arg("out"));
}

}  // namespace rl::python
