// What can be known wrong with a scenario before it trains is refused before
// it trains (rl/host/scenario_checks.hpp): each file of broken_scenarios/
// gives exit status 2 and a message naming it by file:line, from `rlhost
// run` and `rlhost run --check-only` alike, and nothing is written.
#include <catch2/catch.hpp>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "run_helpers.hpp"

namespace fs = std::filesystem;

namespace {

struct Broken {
  std::string file;
  std::string line;                   // "# line: N"
  std::vector<std::string> messages;  // "# message: TEXT"
};

Broken read_broken(const fs::path& path) {
  Broken b{path.string(), "", {}};
  std::istringstream in(read_text(path.string()));
  for (std::string l; std::getline(in, l) && l.rfind("# ", 0) == 0;) {
    if (l.rfind("# line: ", 0) == 0) b.line = l.substr(8);
    if (l.rfind("# message: ", 0) == 0) b.messages.push_back(l.substr(11));
  }
  return b;
}

std::vector<Broken> broken_scenarios() {
  std::vector<Broken> out;
  for (const auto& e : fs::directory_iterator(RL_BROKEN_SCENARIO_DIR))
    if (e.path().extension() == ".toml") out.push_back(read_broken(e.path()));
  return out;
}

void check_refused(const Broken& b, const Outcome& r) {
  INFO(r.output);
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output, Catch::Contains(b.file + ":" + b.line + ":"));
  for (const auto& m : b.messages) CHECK_THAT(r.output, Catch::Contains(m));
}

}  // namespace

TEST_CASE("scenario checks: every broken scenario is refused before training, by file:line") {
  const auto all = broken_scenarios();
  REQUIRE(all.size() >= 10);
  for (const Broken& b : all) {
    DYNAMIC_SECTION(fs::path(b.file).filename().string()) {
      REQUIRE_FALSE(b.line.empty());
      REQUIRE_FALSE(b.messages.empty());
      const auto dir = temp_dir("scenario_checks_" + fs::path(b.file).stem().string());
      check_refused(b, rlhost("run " + b.file + " --check-only --quiet"));
      check_refused(b, rlhost("run " + b.file + " --quiet --out " + dir + "/out"));
      CHECK_FALSE(fs::exists(dir + "/out"));  // refused before anything ran
    }
  }
}

TEST_CASE(
    "scenario checks: a --set expectation that cannot hold says it was set on the command "
    "line") {
  const std::string file = std::string(RL_BROKEN_SCENARIO_DIR) + "/min_above_max.toml";
  const auto r = rlhost("run " + file +
                        " --check-only --set 'expect.\"eval.episodes\".min=3' "
                        "--set 'expect.\"eval.episodes\".max=2'");
  INFO(r.output);
  CHECK(r.exit_status == 2);
  CHECK_THAT(r.output, Catch::Contains("(set on the command line)"));
  CHECK_THAT(r.output, Catch::Contains("min = 3 is above max = 2"));
}

TEST_CASE("scenario checks: --seeds N counts for min_seeds") {
  const std::string file = std::string(RL_BROKEN_SCENARIO_DIR) + "/min_seeds_above_seeds.toml";
  const auto r = rlhost("run " + file + " --check-only --quiet --seeds 3");
  INFO(r.output);
  CHECK(r.exit_status == 0);
}

TEST_CASE("scenario checks: declared metric names pass --check-only and describe shows them") {
  const auto dir = temp_dir("scenario_checks_declared");
  const std::string path = dir + "/s.toml";
  write_text(path, R"(name = "declared"
[env]
plugin = "gridworld"
[agent]
plugin = "q_learning"
[agent.params]
epsilon = 0.1
[train]
episodes = 2
max_steps_per_episode = 10
[eval]
episodes = 2
max_steps_per_episode = 10
[expect]
"eval.success_rate" = { min = 0 }
"eval.metrics.trap_visits" = { min = 0 }
"train.metrics.epsilon" = { min = 0.1, max = 0.1 }
)");
  auto r = rlhost("run " + path + " --check-only");
  INFO(r.output);
  CHECK(r.exit_status == 0);
  CHECK_THAT(r.output, Catch::Contains("3 expectation(s) checked"));
  CHECK_THAT(r.output, !Catch::Contains("known only after training"));
  r = rlhost("run " + path + " --quiet --out " + dir + "/out");
  INFO(r.output);
  CHECK(r.exit_status == 0);

  r = rlhost("describe gridworld");
  INFO(r.output);
  CHECK(r.exit_status == 0);
  CHECK_THAT(r.output, Catch::Contains("episode metrics    success, trap_visits, boundary_hits"));
  r = rlhost("describe q_learning --env gridworld");
  INFO(r.output);
  CHECK(r.exit_status == 0);
  CHECK_THAT(r.output, Catch::Contains("training metrics   epsilon, mean_abs_td_error, episodes"));
  r = rlhost("describe q_learning");
  CHECK(r.exit_status == 0);
  CHECK_THAT(r.output, Catch::Contains("--env ENV"));
  r = rlhost("describe random --env gridworld");
  INFO(r.output);
  CHECK(r.exit_status == 0);
  CHECK_THAT(r.output, Catch::Contains("training metrics   none"));
}
