// An out-of-tree Catch2 suite on rl::testing (built and run by tests/install/check.sh).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
#include <rl/host/errors.hpp>
#include <rl/testing/conformance.hpp>
#include <rl/testing/scenarios.hpp>

// One test case per file under SCENARIOS/pass ("scenario: <file>"); the ones
// under SCENARIOS/fail expect what cannot happen, so they must fail.
RL_TESTING_SCENARIOS(SCENARIOS "/pass");
RL_TESTING_SCENARIOS(SCENARIOS "/fail", [] {
  rl::testing::RegisterOptions o;
  o.name_prefix = "failing scenario: ";
  o.tags = "[scenario][!shouldfail]";
  return o;
}());
// The checks of `rlhost check` on an installed plugin, one section per check.
[[maybe_unused]] static const bool registered =
    rl::testing::register_conformance(RLHOST_PLUGIN_DIR "/librl_gridworld.so");

const std::string kValueIteration = INSTALLED_SCENARIOS "/tabular/lecture3x3-value-iteration.toml";

TEST_CASE("run_scenario: overrides, figures and expectations") {
  const auto r = rl::testing::run_scenario(kValueIteration, {{"eval.episodes", "3"}});
  CHECK(r.passed);
  REQUIRE(r.runs.size() == 1);
  CHECK(r.result().eval.episodes == 3);
  CHECK(r.figure("eval.mean_length") == 4);
  CHECK(r.figure("eval.success_rate") == 1);
  CHECK_THROWS_AS(r.figure("eval.no_such_figure"), std::out_of_range);
  rl::testing::check_expectations(r);
}

TEST_CASE("run_scenario: an expectation that fails is reported, not thrown") {
  // Cut to 3 steps, an episode cannot walk the 4-move path to the target.
  const auto r = rl::testing::run_scenario(kValueIteration, {{"eval.max_steps_per_episode", "3"}});
  CHECK_FALSE(r.passed);
  CHECK(r.figure("eval.success_rate") == 0);
  CHECK(r.figure("eval.mean_length") == 3);
}

TEST_CASE("run_scenario: a bad override is a usage error naming the key") {
  CHECK_THROWS_AS(rl::testing::run_scenario(kValueIteration, {{"train.episodez", "3"}}),
                  rl::host::UsageError);
}

TEST_CASE("run_scenario with several seeds") {
  const auto r = rl::testing::run_scenario(kValueIteration, {{"train.seeds", "[1, 2]"}});
  CHECK(r.passed);
  CHECK(r.runs.size() == 2);
  CHECK(r.across_seeds.size() == 3);
}
