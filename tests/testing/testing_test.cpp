// rl::testing: run_scenario with overrides, figures and seeds; the
// conformance report, run in a child process so that a crashing or hanging
// plugin is a FAIL line and this program goes on; its Catch2 sections.
#include <catch2/catch.hpp>
#include <rl/host/errors.hpp>
#include <rl/testing/conformance.hpp>
#include <rl/testing/scenarios.hpp>
#include <string>

namespace {

const std::string kValueIteration =
    std::string(RL_SOURCE_DIR) + "/scenarios/tabular/lecture3x3-value-iteration.toml";
const std::vector<std::string> kPlugins = {RL_PLUGIN_DIR};

std::string plugin(const std::string& name) {
  return std::string(RL_PLUGIN_DIR) + "/librl_" + name + ".so";
}
std::string test_plugin(const std::string& name) {
  return std::string(RL_TEST_PLUGIN_DIR) + "/librl_check_" + name + ".so";
}

// The line "VERDICT [scope] check...", or "".
std::string line_of(const rl::host::check::Report& report, const std::string& scope,
                    const std::string& check) {
  for (const auto& l : report.lines())
    if (l.scope == scope && l.check == check) return rl::host::check::Report::format(l);
  return "";
}

}  // namespace

TEST_CASE("rl::testing: run_scenario applies overrides and reads figures", "[testing]") {
  const auto r = rl::testing::run_scenario(kValueIteration, {{"eval.episodes", "3"}}, kPlugins);
  CHECK(r.passed);
  REQUIRE(r.runs.size() == 1);
  CHECK(r.scenario->eval_episodes == 3);
  CHECK(r.result().eval.episodes == 3);
  CHECK(r.runs[0].expectations.size() == 3);
  CHECK(r.figure("eval.mean_length") == 4);
  CHECK(r.figure("eval.mean_return") == 1);
  CHECK_THROWS_WITH(
      r.figure("eval.no_such_figure"),
      Catch::Contains("no figure 'eval.no_such_figure'") && Catch::Contains("eval.mean_return"));
  CHECK_THROWS_AS(r.result(1), std::out_of_range);
}

TEST_CASE("rl::testing: a failed expectation is a result, not an exception", "[testing]") {
  // Cut to 3 steps, an episode cannot walk the 4-move path to the target.
  const auto r =
      rl::testing::run_scenario(kValueIteration, {{"eval.max_steps_per_episode", "3"}}, kPlugins);
  CHECK_FALSE(r.passed);
  CHECK(r.figure("eval.success_rate") == 0);
  CHECK(r.figure("eval.mean_length") == 3);
}

TEST_CASE("rl::testing: run_scenario with train.seeds runs each seed", "[testing]") {
  const auto r = rl::testing::run_scenario(kValueIteration, {{"train.seeds", "[3, 4]"}}, kPlugins);
  CHECK(r.passed);
  REQUIRE(r.runs.size() == 2);
  CHECK(r.runs[0].seed == 3);
  CHECK(r.runs[1].seed == 4);
  CHECK(r.across_seeds.size() == 3);
  CHECK(r.figure("eval.mean_length", 1) == 4);
}

TEST_CASE("rl::testing: scenario errors are the host's UsageError", "[testing]") {
  CHECK_THROWS_AS(rl::testing::run_scenario(kValueIteration, {{"train.episodez", "1"}}, kPlugins),
                  rl::host::UsageError);
  CHECK_THROWS_AS(rl::testing::run_scenario("no/such/scenario.toml", {}, kPlugins),
                  rl::host::UsageError);
  CHECK_THROWS_AS(rl::testing::register_scenarios(kValueIteration), std::runtime_error);
}

TEST_CASE("rl::testing: conformance_report of a conforming library", "[testing]") {
  const auto report = rl::testing::conformance_report(plugin("gridworld"));
  CHECK(report.passed());
  CHECK(report.count(rl::host::check::Verdict::Pass) >= 10);
  CHECK(line_of(report, "gridworld", "env.reset_same_seed").rfind("PASS", 0) == 0);
}

TEST_CASE("rl::testing: conformance_report names the flaw", "[testing]") {
  const auto report = rl::testing::conformance_report(test_plugin("bad_model"));
  CHECK_FALSE(report.passed());
  CHECK_THAT(line_of(report, "bad_model", "env.model_probabilities"),
             Catch::StartsWith("FAIL") && Catch::Contains("sum to 0.9"));
}

TEST_CASE("rl::testing: a plugin that crashes the check is a FAIL line", "[testing]") {
  const auto report = rl::testing::conformance_report(test_plugin("crash_step"));
  CHECK(line_of(report, "crash_step", "env.reset_same_seed").rfind("PASS", 0) == 0);
  CHECK_THAT(line_of(report, "crash_step", "finished"),
             Catch::StartsWith("FAIL") && Catch::Contains("crashed the check process (signal 6"));
}

TEST_CASE("rl::testing: a plugin that hangs is stopped by the timeout", "[testing]") {
  const auto report = rl::testing::conformance_report(test_plugin("hang_reset"), {}, 1);
  CHECK_THAT(line_of(report, "hang_reset", "finished"),
             Catch::StartsWith("FAIL") &&
                 Catch::Contains("after env.step_before_reset did not finish within 1 s"));
}

TEST_CASE("rl::testing: a missing library is a FAIL line", "[testing]") {
  const auto report = rl::testing::conformance_report("no/such/lib.so");
  CHECK_FALSE(report.passed());
  CHECK_THAT(line_of(report, "library", "load"), Catch::Contains("is not a file"));
}

TEST_CASE("rl::testing: check_conformance, one section per check", "[testing]") {
  rl::testing::check_conformance(plugin("gridworld"));
}

// Its FAIL line fails its section, so this test case must fail.
TEST_CASE("rl::testing: check_conformance fails on a flawed library", "[testing][!shouldfail]") {
  rl::testing::check_conformance(test_plugin("bad_model"));
}
