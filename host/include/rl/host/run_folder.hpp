// rl/host/run_folder.hpp — a finished run's folder, read back: its seed, its
// figures (from summary.json) and the scenario it ran (scenario.toml), so
// that runs made separately can be aggregated as one multi-seed run.
#pragma once

#include <cstdint>
#include <optional>
#include <rl/host/scenario.hpp>
#include <string>
#include <utility>
#include <vector>

namespace rl::host {

// Writes DIR/scenario.toml: the scenario as this run ran it, with every
// override applied, `name` written out, train.seed the run's seed, no
// train.seeds and no [sweep], plugin paths made absolute and --agent FILE
// (agent_override) as agent.plugin.
void write_scenario_copy(const std::string& dir, const Scenario& scenario,
                         const std::optional<std::string>& agent_override);

struct RunFolder {
  std::string dir;
  uint64_t seed = 0;
  std::string env_id, agent_id;
  // Every figure an expectation may name, in the order figures() gives them
  // (rl/host/runner.hpp), read from summary.json; null there is NaN here.
  std::vector<std::pair<std::string, double>> figures;
  bool passed = false;
  // What must agree between folders aggregated together: every key of
  // scenario.toml but train.seed, and the plugins and resolved parameters
  // summary.json records; dotted key and value text.
  std::vector<std::pair<std::string, std::string>> identity;
};

// Reads a single-seed run folder. Throws UsageError when DIR has no
// summary.json (not a finished run) or no scenario.toml, or holds a
// multi-seed summary.
RunFolder read_run_folder(const std::string& dir);

// DIR as a list of run folders: DIR itself, or for a multi-seed folder (its
// summary.json lists "runs") each of its seed folders.
std::vector<std::string> expand_run_folders(const std::string& dir);

// Throws UsageError when two folders ran the same seed, or when their
// scenarios differ in anything but the seed, naming the first key that
// differs and both values.
void check_same_scenario(const std::vector<RunFolder>& runs);

// The value of a figure, or nullopt when the run has none of that name.
std::optional<double> figure_value(const RunFolder& run, const std::string& name);

}  // namespace rl::host
