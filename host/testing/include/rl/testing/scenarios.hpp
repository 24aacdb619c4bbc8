// rl/testing/scenarios.hpp — Catch2 (v2) test suites built on scenario files,
// as rlhost's own suite is (tests/scenarios): one test case per file, which
// runs the scenario in this process and checks its [expect] table.
//
//   #define CATCH_CONFIG_MAIN
//   #include <catch2/catch.hpp>
//   #include <rl/testing/scenarios.hpp>
//   RL_TESTING_SCENARIOS("my_scenarios");  // one test case per .toml under it
//
//   TEST_CASE("value iteration plans a 4-move path with gamma 0.5 too") {
//     const auto r = rl::testing::run_scenario("my_scenarios/vi.toml",
//                                              {{"agent.params.gamma", "0.5"}});
//     CHECK(r.figure("eval.mean_length") == 4);
//   }
#pragma once

#include <cstddef>
#include <memory>
#include <rl/host/multi_seed.hpp>
#include <rl/host/runner.hpp>
#include <rl/host/scenario.hpp>
#include <string>
#include <vector>

namespace rl::testing {

// Folders searched for plugins (by id) before $RL_PLUGIN_PATH and the
// 'plugins' folder beside the test executable's folder. Built against an
// installed rlhost (find_package(rlhost)), it is the installed plugins'
// folder, RLHOST_PLUGIN_DIR; otherwise empty. (Only ever called from the
// user's code, where the macro is the same in every file.)
inline std::vector<std::string> default_plugin_path() {
#ifdef RLHOST_PLUGIN_DIR
  return {RLHOST_PLUGIN_DIR};
#else
  return {};
#endif
}

// A scenario run as `rlhost run` runs it: once for train.seed, or once per
// seed of train.seeds, with its expectations checked.
struct ScenarioResult {
  std::shared_ptr<const rl::host::Scenario> scenario;  // as loaded, overrides applied
  std::vector<rl::host::SeedRun> runs;                 // one per seed, in run order
  // With train.seeds: each expectation across the runs (per seed or on the
  // mean, as rlhost run decides); empty otherwise (see runs[0].expectations).
  std::vector<rl::host::AcrossSeeds> across_seeds;
  bool passed = false;  // every expectation met: rlhost run's exit status 0

  const rl::host::RunResult& result(size_t run = 0) const;
  // A figure of one run by the name an expectation uses ("eval.mean_return",
  // "eval.success_rate", "train.metrics.td_error", ...). Throws
  // std::out_of_range naming the figures there are.
  double figure(const std::string& name, size_t run = 0) const;
};

// Loads the scenario at `file` with `overrides` applied (as rlhost run's
// --set KEY=VALUE: {"train.episodes", "50"}), runs it in this process and
// checks its [expect] table. Throws rl::host::UsageError for a bad scenario
// (naming file:line) and rl::host::PluginError for a plugin failure.
ScenarioResult run_scenario(const std::string& file,
                            const std::vector<rl::host::Override>& overrides = {},
                            const std::vector<std::string>& plugin_path = default_plugin_path());

// Catch2 checks of a result: one CHECK per expectation (per seed's figures,
// mean and seeds passed with train.seeds), the figure's value and bounds as
// its INFO.
void check_expectations(const ScenarioResult& result);

struct RegisterOptions {
  std::vector<std::string> plugin_path = default_plugin_path();
  std::vector<rl::host::Override> overrides;         // applied to every scenario
  std::string name_prefix = "scenario: ";            // test case names: prefix + relative path
  std::string tags = "[scenario]";                   // Catch2 tags of every test case
  std::vector<std::string> skip_folders = {"full"};  // folder names not descended into
};

// Registers one Catch2 test case per .toml file under `folder` (recursively,
// in sorted order, skipping options.skip_folders), named options.name_prefix
// followed by the file's path relative to `folder` ("scenario:
// tabular/q.toml"). Each one requires a non-empty [expect] table, runs the
// scenario (run_scenario) and checks every expectation
// (check_expectations). Call it before Catch2's session starts (from a
// namespace-scope initializer: RL_TESTING_SCENARIOS, or from your own main).
// Returns how many it registered; throws std::runtime_error when `folder`
// is not a folder.
size_t register_scenarios(const std::string& folder, const RegisterOptions& options = {});

}  // namespace rl::testing

#define RL_TESTING_CONCAT2(a, b) a##b
#define RL_TESTING_CONCAT(a, b) RL_TESTING_CONCAT2(a, b)
// RL_TESTING_SCENARIOS(folder[, options]): register_scenarios at start-up.
#define RL_TESTING_SCENARIOS(...)                                                         \
  [[maybe_unused]] static const bool RL_TESTING_CONCAT(rl_testing_scenarios_, __LINE__) = \
      (::rl::testing::register_scenarios(__VA_ARGS__), true)
