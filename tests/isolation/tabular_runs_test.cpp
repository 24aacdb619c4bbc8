// rlhost run --isolate against rlhost run for tabular agents: the DP agents
// plan on the environment's model carried to their worker, Q-learning's
// table comes back, and values.csv, policy.csv, episodes.csv and the summary
// (apart from its times) are the same as in process.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "../support/csv.hpp"
#include "cli.hpp"

using json = nlohmann::json;
using rl_test_cli::kHost;
using rl_test_cli::read;
using rl_test_cli::sh;

namespace {

const std::string kScenarios = std::string(RL_SOURCE_DIR) + "/scenarios/tabular/";
const std::string kTestPlugins = RL_TEST_PLUGIN_DIR;

// Runs `scenario` (plus `extra` arguments) in process and isolated; both must
// end with `status` and write the same files.
void same_both_ways(const std::string& name, const std::string& scenario, const std::string& extra,
                    int status = 0) {
  const std::string out = rl_test_cli::work_dir("isolation_test", name);
  const std::string run = kHost + " run " + scenario + extra + " --quiet --out ";
  REQUIRE(sh(run + out + "/here 2> " + out + "/here.txt") == status);
  INFO(read(out + "/there.txt"));
  REQUIRE(sh(run + out + "/there --isolate 2> " + out + "/there.txt") == status);
  for (const char* file : {"values.csv", "policy.csv", "episodes.csv"}) {
    INFO(file);
    const std::string here = read(out + "/here/" + file);
    CHECK(here.size() > 20);  // written, with rows
    CHECK(rl::test::episodes_without_times(here) ==
          rl::test::episodes_without_times(read(out + "/there/" + file)));
  }
  const json here = json::parse(read(out + "/here/summary.json"));
  const json there = json::parse(read(out + "/there/summary.json"));
  // The same apart from the times.
  CHECK(rl_test_cli::without_keys(here, {"wall_seconds", "steps_per_second"}) ==
        rl_test_cli::without_keys(there, {"wall_seconds", "steps_per_second"}));
}

}  // namespace

TEST_CASE(
    "isolation: DP agents on lecture3x3 give the same values, policy and summary as in process") {
  for (const char* scenario : {"lecture3x3-value-iteration", "lecture3x3-policy-iteration",
                               "lecture3x3-policy-evaluation"}) {
    INFO(scenario);
    same_both_ways(scenario, kScenarios + scenario + ".toml", "");
  }
}

TEST_CASE(
    "isolation: a student's planner checks the model's contract in process and isolated alike") {
  same_both_ways("planner", kScenarios + "lecture3x3-value-iteration.toml",
                 " --agent " + kTestPlugins + "/libiso_planner.so");
}

TEST_CASE("isolation: Q-learning on frozenlake4x4 writes the same table isolated as in process") {
  same_both_ways("q-learning", kScenarios + "frozenlake4x4-q-learning.toml", " --seed 3");
}
