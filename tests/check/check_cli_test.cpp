// `rlhost check FILE.so` run through the binary: exit statuses and the
// specific PASS / FAIL lines.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Outcome {
  int exit_status;
  std::string output;
};

Outcome rlhost(const std::string& args) {
  const std::string command = std::string(RL_HOST_EXE) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  Outcome out{-1, ""};
  if (pipe == nullptr) return out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) out.output.append(buf, n);
  const int status = pclose(pipe);
  out.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

std::string plugin(const std::string& name) {
  return std::string(RL_PLUGIN_DIR) + "/librl_" + name + ".so";
}
std::string test_plugin(const std::string& name) {
  return std::string(RL_TEST_PLUGIN_DIR) + "/librl_check_" + name + ".so";
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The line that starts with `prefix` ("FAIL [id] env.x"), or "".
std::string line_starting(const std::string& output, const std::string& prefix) {
  for (const auto& l : lines(output))
    if (l.rfind(prefix + ":", 0) == 0 || l == prefix) return l;
  return "";
}

// "[scope] check" of every FAIL line.
std::set<std::string> failures(const std::string& output) {
  std::set<std::string> out;
  for (const auto& l : lines(output))
    if (l.rfind("FAIL ", 0) == 0) out.insert(l.substr(5, l.find(": ") - 5));
  return out;
}

}  // namespace

TEST_CASE("check: the real plugins conform", "[check]") {
  for (const char* name : {"gridworld", "baselines", "c_random"}) {
    INFO(name);
    const Outcome r = rlhost("check " + plugin(name));
    INFO(r.output);
    CHECK(r.exit_status == 0);
    CHECK(failures(r.output).empty());
    CHECK(r.output.find(", 0 failed,") != std::string::npos);
    CHECK(r.output.find("CONFORMS") != std::string::npos);
    CHECK_FALSE(line_starting(r.output, "PASS [library] symbols").empty());
  }
}

// Agents made for one environment are checked with it (--env), and an
// agent with a required parameter with a value for it (--set).
TEST_CASE("check: every plugin library in the tree conforms", "[check]") {
  const std::vector<std::pair<std::string, std::string>> extra = {
      {"lqr", " --env " + plugin("driving")},
      {"dp",
       " --env " + plugin("gridworld") + " --set 'policy_evaluation.policy=[1,1,1,1,1,1,1,1,1]'"},
  };
  size_t libraries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(RL_PLUGIN_DIR)) {
    const std::string file = entry.path().filename().string();
    if (file.rfind("librl_", 0) != 0 || entry.path().extension() != ".so") continue;
    const std::string name = file.substr(6, file.size() - 9);
    std::string args = "check " + entry.path().string();
    for (const auto& [plugin_name, more] : extra)
      if (plugin_name == name) args += more;
    INFO(args);
    const Outcome r = rlhost(args);
    INFO(r.output);
    CHECK(r.exit_status == 0);
    CHECK(failures(r.output).empty());
    CHECK(r.output.find("CONFORMS") != std::string::npos);
    ++libraries;
  }
  CHECK(libraries >= 3);
}

TEST_CASE("check: gridworld passes every environment check, extensions included", "[check]") {
  const Outcome r = rlhost("check " + plugin("gridworld"));
  INFO(r.output);
  for (const char* c : {"env.spaces", "env.step_before_reset", "env.reset_same_seed",
                        "env.trajectory_deterministic", "env.observation_in_space",
                        "env.step_after_end", "env.invalid_action", "env.metrics_protocol",
                        "env.metrics_fixed_names", "env.metrics_success", "env.state_round_trip",
                        "env.state_resume", "env.model_size", "env.model_buffer_too_small",
                        "env.model_probabilities", "env.model_next_states", "env.render_ansi"}) {
    INFO(c);
    CHECK_FALSE(line_starting(r.output, std::string("PASS [gridworld] ") + c).empty());
  }
  CHECK(r.output.find("SKIP") == std::string::npos);
}

TEST_CASE("check: an agent is tried on every standard space pair, refusals are skips", "[check]") {
  const Outcome r = rlhost("check " + plugin("c_random"));
  INFO(r.output);
  CHECK(r.exit_status == 0);
  CHECK_FALSE(line_starting(r.output, "PASS [c_random] agent[d6/d3].same_seed").empty());
  CHECK_FALSE(line_starting(r.output, "PASS [c_random] agent[b3/d3].actions_in_space").empty());
  CHECK(line_starting(r.output, "SKIP [c_random] agent[b3/b2].create")
            .find("needs a discrete action space") != std::string::npos);
  CHECK_FALSE(line_starting(r.output, "PASS [c_random] agent.accepts_some_space").empty());
}

TEST_CASE("check: a model-planning agent gets the built-in MDP through the host", "[check]") {
  const Outcome r = rlhost("check " + test_plugin("model_agent"));
  INFO(r.output);
  CHECK(r.exit_status == 0);
  CHECK(line_starting(r.output, "PASS [model_agent] agent[d6/d3].create")
            .find("built-in 6-state MDP") != std::string::npos);
  CHECK_FALSE(line_starting(r.output, "PASS [model_agent] agent[d6/d3].state_round_trip").empty());
  CHECK_FALSE(line_starting(r.output, "PASS [model_agent] agent[d6/d3].state_resume").empty());
  CHECK_FALSE(line_starting(r.output, "PASS [model_agent] agent[d6/d3].metrics").empty());
  CHECK(line_starting(r.output, "SKIP [model_agent] agent[b3/b2].create").find("unsupported") !=
        std::string::npos);
}

TEST_CASE("check: each flawed plugin fails exactly the checks that catch its flaw", "[check]") {
  struct Case {
    const char* file;
    std::set<std::string> expected;  // "[scope] check" of the FAIL lines
  };
  const std::vector<Case> cases = {
      {"rand_reset",
       {"[rand_reset] env.reset_same_seed", "[rand_reset] env.trajectory_deterministic"}},
      {"obs_outside", {"[obs_outside] env.observation_in_space"}},
      {"bad_model", {"[bad_model] env.model_probabilities"}},
      {"step_before_reset", {"[step_before_reset] env.step_before_reset"}},
      {"step_after_end", {"[step_after_end] env.step_after_end"}},
      {"accept_bad_action", {"[accept_bad_action] env.invalid_action"}},
      {"metrics_capacity", {"[metrics_capacity] env.metrics_protocol"}},
      {"shifting_metrics",
       {"[shifting_metrics] env.metrics_fixed_names", "[shifting_metrics] env.metrics_success"}},
      {"env_lossy_state", {"[env_lossy_state] env.state_resume"}},
      {"discrete_mismatch",
       {"[discrete_env] env.discrete_steps", "[discrete_agent] agent[d6/d3].discrete_calls",
        "[discrete_agent] agent[env:discrete_env].discrete_calls"}},
      {"save_counter",
       {"[save_counter] agent[d6/d3].state_round_trip",
        "[save_counter] agent[b3/d3].state_round_trip"}},
      {"act_before_begin",
       {"[act_before_begin] agent[d6/d3].act_before_begin",
        "[act_before_begin] agent[b3/d3].act_before_begin"}},
      {"extra_symbol", {"[library] symbols"}},
      {"bad_schema",
       {"[bad_schema] descriptor.version", "[bad_schema] param.alpha", "[bad_schema] param.mode",
        "[bad_schema] param.Gamma", "[bad_schema] param.steps"}},
      {"out_of_space",
       {"[out_of_space] agent[d6/d3].actions_in_space",
        "[out_of_space] agent[b3/b2].actions_in_space",
        "[out_of_space] agent[b3/d3].actions_in_space",
        "[out_of_space] agent[d6/b2].actions_in_space"}},
      {"shared_counter",
       {"[shared_counter] agent[d6/d3].same_seed", "[shared_counter] agent[b3/d3].same_seed"}},
      {"lossy_checkpoint",
       {"[lossy_checkpoint] agent[d6/d3].state_resume",
        "[lossy_checkpoint] agent[b3/d3].state_resume"}},
  };
  for (const auto& c : cases) {
    INFO(c.file);
    const Outcome r = rlhost("check " + test_plugin(c.file));
    INFO(r.output);
    CHECK(r.exit_status == 3);
    CHECK(failures(r.output) == c.expected);
    CHECK(r.output.find("DOES NOT CONFORM") != std::string::npos);
  }
}

TEST_CASE("check: the FAIL lines say what was seen", "[check]") {
  CHECK(
      line_starting(rlhost("check " + test_plugin("extra_symbol")).output, "FAIL [library] symbols")
          .find("rl_debug_calls") != std::string::npos);
  CHECK(line_starting(rlhost("check " + test_plugin("obs_outside")).output,
                      "FAIL [obs_outside] env.observation_in_space")
            .find("1.5") != std::string::npos);
  CHECK(line_starting(rlhost("check " + test_plugin("step_before_reset")).output,
                      "FAIL [step_before_reset] env.step_before_reset")
            .find("returned ok (0), expected call order (2)") != std::string::npos);
  CHECK(line_starting(rlhost("check " + test_plugin("bad_schema")).output,
                      "FAIL [bad_schema] param.alpha")
            .find("out of range [0, 1]") != std::string::npos);
  CHECK(line_starting(rlhost("check " + test_plugin("bad_model")).output,
                      "FAIL [bad_model] env.model_probabilities")
            .find("sum to 0.9") != std::string::npos);
  CHECK(line_starting(rlhost("check " + test_plugin("out_of_space")).output,
                      "FAIL [out_of_space] agent[d6/d3].actions_in_space")
            .find("[3]") != std::string::npos);
}

TEST_CASE("check: a file that is not a plugin fails to load", "[check]") {
  const auto dir = std::filesystem::path(RL_BUILD_DIR) / "test_tmp" / "check";
  std::filesystem::create_directories(dir);
  const auto file = (dir / "not_a_plugin.so").string();
  std::ofstream(file) << "not an ELF file\n";
  const Outcome r = rlhost("check " + file);
  INFO(r.output);
  CHECK(r.exit_status == 3);
  CHECK_FALSE(line_starting(r.output, "FAIL [library] load").empty());
  CHECK(line_starting(r.output, "FAIL [library] symbols").find("not an ELF file") !=
        std::string::npos);
}

TEST_CASE("check: bad usage exits 2", "[check]") {
  CHECK(rlhost("check").exit_status == 2);
  CHECK(rlhost("check /no/such/file.so").exit_status == 2);
  CHECK(rlhost("check " + plugin("gridworld") + " " + plugin("baselines")).exit_status == 2);
  CHECK(rlhost("check --frobnicate " + plugin("gridworld")).exit_status == 2);
  CHECK(rlhost("check --seed x " + plugin("gridworld")).exit_status == 2);
}

TEST_CASE("check: other seeds and --failures", "[check]") {
  const Outcome r = rlhost("check --seed 7 --steps 500 " + plugin("gridworld"));
  INFO(r.output);
  CHECK(r.exit_status == 0);
  CHECK(r.output.find("500 seeded random steps") != std::string::npos);
  const Outcome f = rlhost("check --failures " + test_plugin("obs_outside"));
  INFO(f.output);
  CHECK(f.exit_status == 3);
  CHECK(f.output.find("PASS ") == std::string::npos);
  CHECK_FALSE(line_starting(f.output, "FAIL [obs_outside] env.observation_in_space").empty());
}

TEST_CASE("check: a plugin that aborts is a FAIL line, not a dead checker", "[check]") {
  const Outcome r = rlhost("check " + test_plugin("crash_step"));
  INFO(r.output);
  CHECK(r.exit_status == 3);
  CHECK_FALSE(line_starting(r.output, "PASS [crash_step] env.reset_same_seed").empty());
  CHECK(line_starting(r.output, "FAIL [crash_step] finished")
            .find("crashed the check process (signal 6") != std::string::npos);
  CHECK(r.output.find("DOES NOT CONFORM") != std::string::npos);
}

TEST_CASE("check: a plugin that hangs is stopped by --timeout", "[check]") {
  const Outcome r = rlhost("check --timeout 1 " + test_plugin("hang_reset"));
  INFO(r.output);
  CHECK(r.exit_status == 3);
  CHECK_FALSE(line_starting(r.output, "PASS [hang_reset] env.step_before_reset").empty());
  CHECK(line_starting(r.output, "FAIL [hang_reset] finished")
            .find("after env.step_before_reset did not finish within 1 s") != std::string::npos);
}

TEST_CASE("check: --env adds an environment's spaces and offers its model", "[check]") {
  const Outcome r = rlhost("check --env " + plugin("gridworld") + " " + test_plugin("model_agent"));
  INFO(r.output);
  CHECK(r.exit_status == 0);
  CHECK(line_starting(r.output, "PASS [model_agent] agent[env:gridworld].create")
            .find("discrete(9) -> discrete(5), with the model of env 'gridworld'") !=
        std::string::npos);
  CHECK_FALSE(
      line_starting(r.output, "PASS [model_agent] agent[env:gridworld].state_resume").empty());

  const Outcome none = rlhost("check --env " + plugin("baselines") + " " + plugin("c_random"));
  INFO(none.output);
  CHECK(none.exit_status == 3);
  CHECK(line_starting(none.output, "FAIL [--env] load").find("offers no environment") !=
        std::string::npos);
  CHECK(rlhost("check --env /no/such.so " + plugin("c_random")).exit_status == 2);
}

TEST_CASE("check: --set replaces defaults, for every plugin declaring the name or for one id",
          "[check]") {
  const Outcome r =
      rlhost("check --set preset=cliffwalking --set gridworld.slip=0.5 --set other.slip=7 " +
             plugin("gridworld"));
  INFO(r.output);
  CHECK(r.exit_status == 0);
  CHECK(line_starting(r.output, "PASS [gridworld] env.spaces")
            .find("observation discrete(48), action discrete(4)") != std::string::npos);
  CHECK(line_starting(r.output, "PASS [gridworld] env.create").find("2 parameter value(s)") !=
        std::string::npos);

  const Outcome bad = rlhost("check --set slip=2 " + plugin("gridworld"));
  INFO(bad.output);
  CHECK(line_starting(bad.output, "SKIP [gridworld] env").find("slip = 2 is out of range [0, 1]") !=
        std::string::npos);
  CHECK(rlhost("check --set =1 " + plugin("gridworld")).exit_status == 2);
}
