// Bad input gives a clear error naming the file, line, plugin or key, and
// the documented exit status — never a crash or a half-written output.
#include <catch2/catch.hpp>
#include <filesystem>

#include "run_helpers.hpp"

namespace {

const std::string kGood = R"(name = "good"
[env]
plugin = "gridworld"
[env.params]
preset = "lecture3x3"
[agent]
plugin = "random"
[train]
episodes = 5
max_steps_per_episode = 20
seed = 1
[eval]
episodes = 3
[expect]
"eval.episodes" = { min = 3, max = 3 }
)";

std::string scenario(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name + ".toml";
  write_text(path, text);
  return path;
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

const std::string kTestPlugins = RL_TEST_PLUGIN_DIR;

}  // namespace

TEST_CASE("a good scenario passes with exit status 0 and writes its outputs") {
  const auto dir = temp_dir("errors_good");
  const auto r = rlhost("run " + scenario(dir, "s", kGood) + " --quiet --out " + dir + "/out");
  INFO(r.output);
  REQUIRE(r.exit_status == 0);
  REQUIRE(std::filesystem::exists(dir + "/out/summary.json"));
  REQUIRE(std::filesystem::exists(dir + "/out/episodes.csv"));
}

TEST_CASE("a failed expectation exits 1 and still writes the results") {
  const auto dir = temp_dir("errors_expect");
  const auto r = rlhost("run " + scenario(dir, "s", kGood) + " --quiet --out " + dir +
                        "/out --set 'expect.\"eval.mean_return\".min=100'");
  INFO(r.output);
  REQUIRE(r.exit_status == 1);
  REQUIRE(read_text(dir + "/out/summary.json").find("\"passed\": false") != std::string::npos);
}

TEST_CASE("malformed TOML names file:line:column, exit 2, no output") {
  const auto dir = temp_dir("errors_toml");
  const auto path = scenario(dir, "bad", replace(kGood, "[agent]", "[agent"));
  const auto r = rlhost("run " + path + " --out " + dir + "/out");
  INFO(r.output);
  REQUIRE(r.exit_status == 2);
  REQUIRE_THAT(r.output, Catch::Contains(path + ":6:"));
  REQUIRE_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST_CASE("an unknown parameter names file, line and the closest known key") {
  const auto dir = temp_dir("errors_unknown_param");
  const auto path = scenario(dir, "bad", replace(kGood, "preset =", "prest ="));
  const auto r = rlhost("run " + path + " --out " + dir + "/out");
  INFO(r.output);
  REQUIRE(r.exit_status == 2);
  REQUIRE_THAT(r.output, Catch::Contains(path + ":5:"));
  REQUIRE_THAT(r.output, Catch::Contains("did you mean 'preset'?"));
  REQUIRE_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST_CASE("an unknown scenario key suggests the closest one") {
  const auto dir = temp_dir("errors_unknown_key");
  const auto r =
      rlhost("run " + scenario(dir, "bad", replace(kGood, "episodes = 5", "episods = 5")));
  INFO(r.output);
  REQUIRE(r.exit_status == 2);
  REQUIRE_THAT(r.output, Catch::Contains("did you mean 'episodes'?"));
}

TEST_CASE("a wrong type or an out-of-range value names key, value and allowed range") {
  const auto dir = temp_dir("errors_range");
  const auto r1 = rlhost("run " + scenario(dir, "s", kGood) + " --set env.params.slip=1.5");
  INFO(r1.output);
  REQUIRE(r1.exit_status == 2);
  REQUIRE_THAT(r1.output, Catch::Contains("env.params.slip = 1.5"));
  REQUIRE_THAT(r1.output, Catch::Contains("[0, 1]"));
  const auto r2 = rlhost("run " + scenario(dir, "s", kGood) + " --set env.params.slip=yes");
  INFO(r2.output);
  REQUIRE(r2.exit_status == 2);
  REQUIRE_THAT(r2.output, Catch::Contains("must be a real"));
}

TEST_CASE("a missing plugin names the id and suggests the closest") {
  const auto dir = temp_dir("errors_missing");
  const auto r =
      rlhost("run " + scenario(dir, "s", replace(kGood, "\"gridworld\"", "\"gridwrld\"")));
  INFO(r.output);
  REQUIRE(r.exit_status == 2);
  REQUIRE_THAT(r.output, Catch::Contains("'gridwrld'"));
  REQUIRE_THAT(r.output, Catch::Contains("did you mean 'gridworld'?"));
}

TEST_CASE("a Gymnasium id as the plugin names the plugin and preset to use") {
  const auto dir = temp_dir("errors_gymnasium_id");
  const auto r =
      rlhost("run " + scenario(dir, "s", replace(kGood, "\"gridworld\"", "\"FrozenLake-v1\"")));
  INFO(r.output);
  REQUIRE(r.exit_status == 2);
  REQUIRE_THAT(r.output, Catch::Contains("Gymnasium's FrozenLake-v1 is plugin = \"gridworld\" "
                                         "with preset = \"frozenlake4x4\" in [env.params]"));
}

TEST_CASE("a plugin of the wrong kind is refused") {
  const auto dir = temp_dir("errors_kind");
  const auto r = rlhost(
      "run " + scenario(dir, "s", replace(kGood, "plugin = \"gridworld\"", "plugin = \"random\"")));
  INFO(r.output);
  REQUIRE(r.exit_status == 2);
  REQUIRE_THAT(r.output, Catch::Contains("is an agent, but an environment is needed"));
}

TEST_CASE("an ABI major mismatch is refused naming the file and both versions") {
  const auto dir = temp_dir("errors_abi");
  const std::string so = kTestPlugins + "/librl_test_abi_mismatch.so";
  const auto r = rlhost("run " + scenario(dir, "s", kGood) + " --agent " + so);
  INFO(r.output);
  REQUIRE(r.exit_status == 3);
  REQUIRE_THAT(r.output, Catch::Contains(so));
  REQUIRE_THAT(r.output, Catch::Contains("ABI 99.0.0"));
  REQUIRE_THAT(r.output, Catch::Contains("ABI 1."));
}

TEST_CASE("a library without the entry symbol is refused") {
  const auto dir = temp_dir("errors_no_entry");
  const auto r = rlhost("run " + scenario(dir, "s", kGood) + " --agent " + kTestPlugins +
                        "/librl_test_no_entry.so");
  INFO(r.output);
  REQUIRE(r.exit_status == 3);
  REQUIRE_THAT(r.output, Catch::Contains("no entry symbol 'rl_plugin_entry'"));
}

TEST_CASE("an agent returning an action outside its space fails the run with exit 3") {
  const auto dir = temp_dir("errors_bad_action");
  const auto r = rlhost("run " + scenario(dir, "s", kGood) + " --out " + dir + "/out --agent " +
                        kTestPlugins + "/librl_test_bad_action.so");
  INFO(r.output);
  REQUIRE(r.exit_status == 3);
  REQUIRE_THAT(r.output,
               Catch::Contains("returned the action 5, outside the action space discrete(5)"));
  REQUIRE_THAT(r.output, Catch::Contains("step 3"));
  // The run had started: what it had is written, with why it failed.
  const std::string summary = read_text(dir + "/out/summary.json");
  CHECK_THAT(summary, Catch::Contains("\"status\": \"failed\""));
  CHECK_THAT(summary, Catch::Contains("outside the action space discrete(5)"));
  CHECK(std::filesystem::exists(dir + "/out/episodes.csv"));
}

TEST_CASE("the integer calls check actions and states as the double-valued ones do") {
  // The agent offers RL_EXT_AGENT_DISCRETE, so its bad action comes as an integer.
  const auto dir = temp_dir("errors_bad_discrete");
  auto r = rlhost("run " + scenario(dir, "s", kGood) + " --out " + dir + "/out --agent " +
                  kTestPlugins + "/librl_test_bad_discrete_action.so");
  INFO(r.output);
  CHECK(r.exit_status == 3);
  CHECK_THAT(r.output,
             Catch::Contains("returned the action 5, outside the action space discrete(5)"));
  CHECK_THAT(r.output, Catch::Contains("step 3"));
  // An environment whose integer step reports a state outside its space.
  const std::string bad_env =
      replace(replace(kGood, "plugin = \"gridworld\"",
                      "plugin = \"" + kTestPlugins + "/librl_test_bad_state.so\""),
              "preset = \"lecture3x3\"", "");
  r = rlhost(
      "run " +
      scenario(dir, "e", replace(bad_env, "plugin = \"random\"", "plugin = \"q_learning\"")) +
      " --out " + dir + "/out2");
  INFO(r.output);
  CHECK(r.exit_status == 3);
  CHECK_THAT(r.output, Catch::Contains("environment 'bad_state': step returned the observation 4, "
                                       "outside the observation space discrete(4)"));
  CHECK_THAT(read_text(dir + "/out2/summary.json"), Catch::Contains("\"status\": \"failed\""));
  // The same state through the double-valued calls (the random agent has no
  // integer calls): the host checks observations on both paths.
  r = rlhost("run " + scenario(dir, "f", bad_env) + " --out " + dir + "/out3");
  INFO(r.output);
  CHECK(r.exit_status == 3);
  CHECK_THAT(r.output, Catch::Contains("environment 'bad_state': step returned the observation 4, "
                                       "outside the observation space discrete(4)"));
}

TEST_CASE("a plugin's create refusal of --set parameters is a bad scenario, exit 2") {
  const auto dir = temp_dir("errors_create");
  const auto r = rlhost(
      "run " + scenario(dir, "s", replace(kGood, "plugin = \"random\"", "plugin = \"constant\"")) +
      " --set agent.params.action=[9]");
  INFO(r.output);
  REQUIRE(r.exit_status == 2);
  REQUIRE_THAT(r.output, Catch::Contains("s.toml (set on the command line): [agent.params]"));
  REQUIRE_THAT(r.output, Catch::Contains("agent 'constant'"));
  REQUIRE_THAT(r.output, Catch::Contains("outside the action space"));
}

TEST_CASE("a bad layout character refused by create points at env.params by file and line") {
  const auto dir = temp_dir("errors_create_layout");
  const auto path =
      scenario(dir, "s", replace(kGood, "preset = \"lecture3x3\"", "layout = [\"S.Q\", \"..G\"]"));
  auto r = rlhost("run " + path + " --quiet --out " + dir + "/out");
  INFO(r.output);
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output, Catch::Contains("s.toml:4:1: [env.params]: refused by environment "
                                       "'gridworld'"));
  CHECK_THAT(r.output, Catch::Contains("'Q'"));
  CHECK_FALSE(std::filesystem::exists(dir + "/out/summary.json"));

  // The file's table is fine; the refused value came from --set.
  r = rlhost("run " + scenario(dir, "t", kGood) + " --quiet --out " + dir +
             "/out --set 'env.params.layout=[\"S..\", \".?G\"]'");
  INFO(r.output);
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output, Catch::Contains("t.toml:4:1: [env.params], with env.params.layout (set on "
                                       "the command line): refused by environment 'gridworld'"));
}

TEST_CASE("a decaying epsilon schedule without epsilon_decay is refused with the table's line") {
  const auto dir = temp_dir("errors_create_epsilon");
  const auto path = scenario(dir, "s",
                             replace(kGood, "plugin = \"random\"",
                                     "plugin = \"q_learning\"\n[agent.params]\n"
                                     "epsilon_schedule = \"linear\""));
  auto r = rlhost("run " + path + " --quiet --out " + dir + "/out");
  INFO(r.output);
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output,
             Catch::Contains("s.toml:8:1: [agent.params]: refused by agent 'q_learning'"));
  CHECK_THAT(r.output, Catch::Contains("epsilon_decay"));
  r = rlhost("run " + path + " --quiet --out " + dir + "/out --set agent.params.epsilon_decay=0.1");
  INFO(r.output);
  CHECK(r.exit_status == 0);
}

TEST_CASE("a policy of the wrong length is refused by create with the table's line") {
  const auto dir = temp_dir("errors_create_policy");
  const auto path =
      scenario(dir, "s",
               replace(kGood, "plugin = \"random\"",
                       "plugin = \"policy_evaluation\"\n[agent.params]\npolicy = [0, 1]"));
  const auto r = rlhost("run " + path + " --quiet --out " + dir + "/out");
  INFO(r.output);
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output, Catch::Contains("s.toml:8:1: [agent.params]: refused by agent "
                                       "'policy_evaluation'"));
}

TEST_CASE("a create failing with another status than invalid argument stays a plugin error") {
  const auto dir = temp_dir("errors_create_internal");
  const auto path =
      scenario(dir, "s",
               replace(replace(kGood, "[env.params]\npreset = \"lecture3x3\"\n", ""),
                       "plugin = \"gridworld\"",
                       "plugin = \"" + kTestPlugins + "/librl_test_create_fails.so\""));
  const auto r = rlhost("run " + path + " --quiet --out " + dir + "/out");
  INFO(r.output);
  CHECK(r.exit_status == 3);
  CHECK_THAT(r.output, Catch::Contains("create failed (internal): create_fails: the disk is full"));
}

TEST_CASE("a bad --set value is said to be set on the command line, not at line 1") {
  const auto dir = temp_dir("errors_set_location");
  const auto r = rlhost("run " + scenario(dir, "s", kGood) + " --quiet --out " + dir +
                        "/out --set env.params.slip=2");
  INFO(r.output);
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output, Catch::Contains("s.toml (set on the command line): env.params.slip = 2"));
  CHECK_THAT(r.output, !Catch::Contains("s.toml:1:"));
}

TEST_CASE("bad command lines exit 2 with a message") {
  REQUIRE(rlhost("").exit_status == 2);
  REQUIRE(rlhost("frobnicate").exit_status == 2);
  const auto r = rlhost("run /nonexistent/s.toml");
  REQUIRE(r.exit_status == 2);
  REQUIRE_THAT(r.output, Catch::Contains("does not exist"));
  REQUIRE(rlhost("run --seed x s.toml").exit_status == 2);
}

TEST_CASE("list and describe show the plugins") {
  const auto list = rlhost("list");
  REQUIRE(list.exit_status == 0);
  REQUIRE_THAT(list.output, Catch::Contains("gridworld"));
  REQUIRE_THAT(list.output, Catch::Contains("c_random"));
  const auto d = rlhost("describe gridworld");
  REQUIRE(d.exit_status == 0);
  REQUIRE_THAT(d.output, Catch::Contains("slip"));
  REQUIRE_THAT(d.output, Catch::Contains("observation space"));
}

TEST_CASE("run --check-only creates both plugins and exits 0 without training or writing") {
  const auto dir = temp_dir("errors_check_only");
  const auto r = rlhost("run " + scenario(dir, "s", kGood) + " --check-only --out " + dir + "/out");
  INFO(r.output);
  CHECK(r.exit_status == 0);
  CHECK_THAT(r.output, Catch::Contains("env gridworld, agent random created"));
  CHECK_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST_CASE("run --check-only shows create-time refusals with file:line or the command line") {
  const auto dir = temp_dir("errors_check_only_refused");
  const auto path =
      scenario(dir, "s", replace(kGood, "preset = \"lecture3x3\"", "layout = [\"S.Q\", \"..G\"]"));
  auto r = rlhost("run " + path + " --check-only --out " + dir + "/out");
  INFO(r.output);
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output, Catch::Contains("s.toml:4:1: [env.params]: refused by environment"));
  r = rlhost("run " + scenario(dir, "t", kGood) + " --check-only --out " + dir +
             "/out --set agent.plugin=q_learning --set agent.params.epsilon_schedule=linear");
  INFO(r.output);
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output, Catch::Contains("t.toml (set on the command line): [agent.params]: refused "
                                       "by agent 'q_learning'"));
  r = rlhost("run " + scenario(dir, "u", kGood) + " --check-only --set env.params.slip=2");
  INFO(r.output);
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output, Catch::Contains("u.toml (set on the command line): env.params.slip = 2"));
  CHECK_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST_CASE("run --check-only checks the expectations' figure names the host knows") {
  const auto dir = temp_dir("errors_check_only_figures");
  const std::string with_metric = kGood + "\"eval.metrics.success\" = { min = 0 }\n";
  auto r = rlhost("run " + scenario(dir, "s", with_metric) + " --check-only");
  INFO(r.output);
  CHECK(r.exit_status == 0);
  const std::string unknown = kGood + "\"eval.metrics.nope\" = { min = 0 }\n";
  r = rlhost("run " + scenario(dir, "t", unknown) + " --check-only");
  INFO(r.output);
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output, Catch::Contains("t.toml:16:"));
  CHECK_THAT(r.output, Catch::Contains("environment 'gridworld' reports no episode metric 'nope'"));
}
