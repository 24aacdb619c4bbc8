// The boundary trusts nothing: each deliberately broken plugin
// (plugins/broken.c, one mistake per library) is refused by rlhost run,
// check, describe and grade with a message naming the mistake and the
// documented exit status or verdict, never a signal.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "run_helpers.hpp"

namespace {

namespace fs = std::filesystem;

std::string lib(const std::string& mistake) {
  return std::string(RL_TEST_PLUGIN_DIR) + "/librl_broken_" + mistake + ".so";
}

// A scenario with the environment and the agent of `env_lib` and
// `agent_lib` (the same library unless told otherwise).
std::string scenario(const std::string& dir, const std::string& env_lib,
                     const std::string& agent_lib) {
  const std::string path = dir + "/s.toml";
  write_text(path, "name = \"broken\"\n[env]\nplugin = \"" + env_lib +
                       "\"\nid = \"broken_env\"\n[agent]\nplugin = \"" + agent_lib +
                       "\"\nid = \"broken_agent\"\n[train]\nepisodes = 3\n"
                       "max_steps_per_episode = 20\nseed = 1\n[eval]\nepisodes = 2\n");
  return path;
}

enum Seen : unsigned {
  kRun = 1,       // rlhost run exits 3 (or 0 with a warning, for extensions)
  kCheck = 2,     // rlhost check exits 3
  kDescribe = 4,  // rlhost describe exits 3 (descriptor and schema defects)
  kGrade = 8,     // rlhost grade --agent: load_error or runtime_error
};

struct Mistake {
  const char* name;
  const char* needle;  // in every message about it
  unsigned seen;
  int run_exit = 3;
};

const Mistake kMistakes[] = {
    {"entry_get_factory", "rl_plugin_entry_t.get_factory is NULL",
     kRun | kCheck | kDescribe | kGrade},
    {"factory_count", "rl_plugin_factory_t.count is NULL", kRun | kCheck | kDescribe | kGrade},
    {"factory_descriptor", "rl_plugin_factory_t.descriptor is NULL",
     kRun | kCheck | kDescribe | kGrade},
    {"factory_create_env", "rl_plugin_factory_t.create_env is NULL",
     kRun | kCheck | kDescribe | kGrade},
    {"factory_create_agent", "rl_plugin_factory_t.create_agent is NULL",
     kRun | kCheck | kDescribe | kGrade},
    {"env_destroy", "env 'broken_env': rl_env_t.destroy is NULL", kRun | kCheck | kDescribe},
    {"env_observation_space", "env 'broken_env': rl_env_t.observation_space is NULL",
     kRun | kCheck | kDescribe},
    {"env_action_space", "env 'broken_env': rl_env_t.action_space is NULL",
     kRun | kCheck | kDescribe},
    {"env_reset", "env 'broken_env': rl_env_t.reset is NULL", kRun | kCheck | kDescribe},
    {"env_step", "env 'broken_env': rl_env_t.step is NULL", kRun | kCheck | kDescribe},
    {"env_episode_metrics", "env 'broken_env': rl_env_t.episode_metrics is NULL",
     kRun | kCheck | kDescribe},
    {"env_get_extension", "env 'broken_env': rl_env_t.get_extension is NULL",
     kRun | kCheck | kDescribe},
    {"agent_destroy", "agent 'broken_agent': rl_agent_t.destroy is NULL", kRun | kCheck | kGrade},
    {"agent_begin_episode", "agent 'broken_agent': rl_agent_t.begin_episode is NULL",
     kRun | kCheck | kGrade},
    {"agent_act", "agent 'broken_agent': rl_agent_t.act is NULL", kRun | kCheck | kGrade},
    {"agent_observe", "agent 'broken_agent': rl_agent_t.observe is NULL", kRun | kCheck | kGrade},
    {"agent_end_episode", "agent 'broken_agent': rl_agent_t.end_episode is NULL",
     kRun | kCheck | kGrade},
    {"agent_get_extension", "agent 'broken_agent': rl_agent_t.get_extension is NULL",
     kRun | kCheck | kGrade},
    {"model_null", "rl_env_tabular_model_t.outcomes is NULL", kRun | kCheck, 0},
    {"values_null", "rl_agent_tabular_values_t.greedy_actions is NULL", kRun | kCheck, 0},
    {"descriptor_abi", "agent 'broken_agent': rl_plugin_descriptor_t.abi_version is 2.0.0",
     kRun | kCheck | kDescribe | kGrade},
    {"param_duplicate", "rl_param_spec_t 'gain': name declared twice",
     kRun | kCheck | kDescribe | kGrade},
    {"param_name", "rl_param_spec_t 'Bad-Name': name is not a lower_snake_case identifier",
     kRun | kCheck | kDescribe | kGrade},
    {"param_default_parse", "rl_param_spec_t 'rate': default 0.5.5 is not a TOML value",
     kRun | kCheck | kDescribe | kGrade},
    {"param_default_bounds", "rl_param_spec_t 'rate': default 2.5 is out of range",
     kRun | kCheck | kDescribe | kGrade},
    {"param_default_choice", "rl_param_spec_t 'mode': default \"c\" is not allowed",
     kRun | kCheck | kDescribe | kGrade},
    {"param_min_max", "rl_param_spec_t 'rate': bounds with min > max (min 1, max 0",
     kRun | kCheck | kDescribe | kGrade},
    {"param_empty_choices", "rl_param_spec_t 'mode': choices is an empty list",
     kRun | kCheck | kDescribe | kGrade},
    {"param_type", "rl_param_spec_t 'rate': type 99 is not an rl_param_type_t",
     kRun | kCheck | kDescribe | kGrade},
    {"param_choices_type", "rl_param_spec_t 'rate': choices on a parameter that is not a string",
     kRun | kCheck | kDescribe | kGrade},
    {"param_required_default", "rl_param_spec_t 'rate': RL_PARAM_REQUIRED together with a default",
     kRun | kCheck | kDescribe | kGrade},
    {"step_status", "status 42 is not an rl_status_t value", kRun | kCheck},
    {"act_status", "status -7 is not an rl_status_t value", kRun | kCheck | kGrade},
    {"model_probs", "env.model_step: (s 0, a 0): step gave", kCheck},
    {"values_nan", "v(0) = nan is not finite", kCheck},
    {"greedy_outside", "the greedy action of state 0 is 1000", kCheck},
    // Declared metric names (check compares them with the metrics; describe shows the
    // environment's, so it sees them too).
    {"names_null", "'broken_env': metric names (rl.env.metric_names.v1): name 0 is NULL",
     kRun | kCheck | kDescribe},
    {"names_utf8", "name 0 ('succ\\xFF') is not valid UTF-8", kRun | kCheck | kDescribe},
    {"names_duplicate", "name 1 ('success') is given twice", kRun | kCheck | kDescribe},
    {"names_other",
     "'broken_env': episode_metrics reported the metrics [success], not the names it declared "
     "[succes]",
     kRun | kCheck},
    {"names_count", "reported 100 names into a buffer of 16", kRun | kCheck | kDescribe},
    {"agent_names_duplicate",
     "agent 'broken_agent': metric names (rl.agent.metric_names.v1): name 1 ('steps') is given "
     "twice",
     kRun | kCheck},
    {"agent_names_other",
     "agent 'broken_agent': training metrics reported the metrics [steps], not the names it "
     "declared [step]",
     kRun | kCheck},
};

void no_signal(const Outcome& r) {
  REQUIRE(r.exit_status >= 0);
  REQUIRE(r.exit_status < 128);
}

}  // namespace

TEST_CASE("the well-formed broken plugin runs and describes and conforms") {
  const auto dir = temp_dir("boundary_good");
  const auto good = lib("good");
  auto r = rlhost("run " + scenario(dir, good, good) + " --quiet --out " + dir + "/out");
  INFO(r.output);
  CHECK(r.exit_status == 0);
  CHECK(r.output.find("warning") == std::string::npos);
  r = rlhost("check " + good);
  INFO(r.output);
  CHECK(r.exit_status == 0);
  CHECK_THAT(r.output, Catch::Contains("PASS [broken_env] env.model_step"));
  CHECK_THAT(r.output, Catch::Contains("tabular_values: 6 states after training"));
  r = rlhost("describe " + good);
  INFO(r.output);
  CHECK(r.exit_status == 0);
}

TEST_CASE("every broken plugin is refused by run and check and describe naming its mistake") {
  for (const Mistake& m : kMistakes) {
    DYNAMIC_SECTION(m.name) {
      const auto dir = temp_dir(std::string("boundary_") + m.name);
      const auto broken = lib(m.name);
      REQUIRE(fs::exists(broken));
      if (m.seen & kRun) {
        const auto r =
            rlhost("run " + scenario(dir, broken, broken) + " --quiet --out " + dir + "/out");
        INFO("run: " << r.output);
        no_signal(r);
        CHECK(r.exit_status == m.run_exit);
        CHECK_THAT(r.output, Catch::Contains(m.needle));
        if (m.run_exit == 0) CHECK_THAT(r.output, Catch::Contains("warning"));
      }
      if (m.seen & kCheck) {
        const auto r = rlhost("check " + broken);
        INFO("check: " << r.output);
        no_signal(r);
        CHECK(r.exit_status == 3);
        CHECK_THAT(r.output, Catch::Contains(m.needle));
      }
      if (m.seen & kDescribe) {
        const auto r = rlhost("describe " + broken);
        INFO("describe: " << r.output);
        no_signal(r);
        CHECK(r.exit_status == 3);
        CHECK_THAT(r.output, Catch::Contains(m.needle));
      }
    }
  }
}

TEST_CASE("grade: every broken submission gets a load_error or runtime_error verdict naming it") {
  for (const Mistake& m : kMistakes) {
    if (!(m.seen & kGrade)) continue;
    DYNAMIC_SECTION(m.name) {
      const auto dir = temp_dir(std::string("boundary_grade_") + m.name);
      const auto good = lib("good");
      const auto path = scenario(dir, good, "broken_agent");
      const auto r = rlhost("grade --agent " + lib(m.name) + " " + path + " --out " + dir +
                            "/grades --quiet --max-failures 1");
      INFO("grade: " << r.output);
      no_signal(r);
      CHECK(r.exit_status == 1);
      std::string report;
      for (const auto& e : fs::recursive_directory_iterator(dir + "/grades"))
        if (e.path().filename() == "report.json") report = read_text(e.path().string());
      INFO(report);
      const bool verdict = report.find("\"verdict\": \"load_error\"") != std::string::npos ||
                           report.find("\"verdict\": \"runtime_error\"") != std::string::npos;
      CHECK(verdict);
      std::string needle;  // as JSON writes it
      for (const char* p = m.needle; *p; ++p)
        needle += *p == '"' ? std::string("\\\"") : std::string(1, *p);
      CHECK_THAT(report, Catch::Contains(needle));
    }
  }
}

namespace {

// CartPole (a box observation) with broken_agent, which refuses any space
// that is not discrete in create_agent (RL_STATUS_INVALID_ARGUMENT).
std::string box_scenario(const std::string& dir, const std::string& agent_lib) {
  const std::string path = dir + "/box.toml";
  write_text(path, "name = \"box\"\n[env]\nplugin = \"cartpole\"\n[agent]\nplugin = \"" +
                       agent_lib +
                       "\"\nid = \"broken_agent\"\n[train]\nepisodes = 2\n[eval]\nepisodes = 1\n");
  return path;
}

}  // namespace

TEST_CASE("isolation: an agent that refuses its spaces is a scenario error, isolated or not") {
  const auto dir = temp_dir("boundary_refusal");
  const auto path = box_scenario(dir, lib("good"));
  for (const char* isolate : {"", " --isolate"}) {
    const auto r = rlhost("run " + path + isolate + " --quiet --out " + dir + "/out");
    INFO("run" << isolate << ": " << r.output);
    no_signal(r);
    CHECK(r.exit_status == 2);
    CHECK_THAT(r.output, Catch::Contains(path + ":4:1: [agent] (no [agent.params]): refused by "
                                                "agent 'broken_agent'"));
    CHECK_THAT(r.output, Catch::Contains("needs discrete observation and action spaces"));
  }
}

TEST_CASE("grade: an agent that refuses the scenario's spaces gets the scenario_error verdict") {
  const auto dir = temp_dir("boundary_grade_refusal");
  const auto path = box_scenario(dir, "broken_agent");
  const auto r = rlhost("grade --agent " + lib("good") + " " + path + " --out " + dir +
                        "/grades --quiet --max-failures 1");
  INFO("grade: " << r.output);
  no_signal(r);
  CHECK(r.exit_status == 1);
  std::string report;
  for (const auto& e : fs::recursive_directory_iterator(dir + "/grades"))
    if (e.path().filename() == "report.json") report = read_text(e.path().string());
  INFO(report);
  CHECK_THAT(report, Catch::Contains("\"verdict\": \"scenario_error\""));
  CHECK_THAT(report, Catch::Contains("needs discrete observation and action spaces"));
}

// An agent that reports training metrics but does not declare their names
// (a plugin written before ABI 1.2): an expectation on one it does not have
// can only be found after training, and the run still leaves its episodes
// and a summary saying it failed.
TEST_CASE(
    "boundary: an expectation that cannot be computed still leaves the episodes and a "
    "summary") {
  const std::string dir = temp_dir("boundary_failed_expectation");
  const std::string so = lib("agent_names_absent");
  const auto r = rlhost("run " + scenario(dir, so, so) +
                        " --set 'expect.\"train.metrics.no_such_metric\".min=0' --quiet --out " +
                        dir + "/out");
  INFO(r.output);
  REQUIRE(r.exit_status == 2);
  CHECK_THAT(r.output, Catch::Contains("no figure 'train.metrics.no_such_metric'"));
  const std::string summary = read_text(dir + "/out/summary.json");
  CHECK_THAT(summary, Catch::Contains("\"status\": \"failed\""));
  CHECK_THAT(summary, Catch::Contains("no_such_metric"));
  CHECK_THAT(summary, Catch::Contains("\"passed\": false"));
  const std::string csv = read_text(dir + "/out/episodes.csv");
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 1 + 3 + 2);
}

// The names an isolated agent declares cross from its worker: an expectation
// on a metric it does not have is refused before training, as in process.
TEST_CASE(
    "isolation: boundary: an isolated agent's declared metric names are checked before "
    "training") {
  const std::string dir = temp_dir("boundary_isolated_names");
  const std::string so = lib("good");
  const auto r = rlhost("run " + scenario(dir, so, so) +
                        " --isolate --set 'expect.\"train.metrics.no_such_metric\".min=0' --out " +
                        dir + "/out");
  INFO(r.output);
  REQUIRE(r.exit_status == 2);
  CHECK_THAT(r.output, Catch::Contains("no_such_metric"));
  CHECK_THAT(r.output, Catch::Contains("steps"));  // the name it does declare
  CHECK_FALSE(fs::exists(dir + "/out"));
}
