// [eval] every_steps / every_episodes and keep, agent.state and rlhost eval:
// periodic evaluation leaves training exactly as it was, keep = "best"
// reproduces the best periodic score, and rlhost eval reproduces a run's own
// evaluation from its saved agent. Budgets: FrozenLake 4x4 Q-learning 3,000
// episodes, Pendulum TD3 1,600 steps (500 of them warm-up), seed 1.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_helpers.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string scenario(const std::string& relative) {
  return std::string(RL_SOURCE_DIR) + "/scenarios/" + relative;
}

const std::string kQLearning = scenario("tabular/frozenlake4x4-q-learning.toml") +
                               " --set train.episodes=3000 --set eval.episodes=100";
const std::string kTd3 = scenario("td3/pendulum-td3.toml") +
                         " --set train.steps=1600 --set agent.params.warmup_steps=500"
                         " --set eval.episodes=3";

json summary(const std::string& dir) { return json::parse(read_text(dir + "/summary.json")); }

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// A CSV as rows of cells, the header first.
std::vector<std::vector<std::string>> csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(read_text(path));
  std::string line;
  while (std::getline(in, line)) rows.push_back(split(line));
  return rows;
}

// episodes.csv without the columns that hold times.
std::vector<std::vector<std::string>> episodes_without_times(const std::string& dir) {
  auto rows = csv(dir + "/episodes.csv");
  REQUIRE(!rows.empty());
  std::vector<size_t> keep;
  for (size_t i = 0; i < rows[0].size(); ++i) {
    const std::string& h = rows[0][i];
    if (h.find("second") == std::string::npos && h.find("wall") == std::string::npos &&
        h.find("time") == std::string::npos)
      keep.push_back(i);
  }
  for (auto& row : rows) {
    std::vector<std::string> kept;
    for (size_t i : keep) kept.push_back(i < row.size() ? row[i] : "");
    row = kept;
  }
  return rows;
}

size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  FAIL("no column " << name);
  return 0;
}

double number(const std::string& cell) { return std::strtod(cell.c_str(), nullptr); }

Outcome run(const std::string& args, const std::string& out) {
  const Outcome o = rlhost("run " + args + " --quiet --out " + out);
  INFO(o.output);
  REQUIRE(o.exit_status <= 1);
  return o;
}

}  // namespace

// FrozenLake 4x4 with tests/eval/plugins/tie_breaker.cpp: its evaluation
// episodes draw from the agent's generator.
std::string tie_breaker_scenario() {
  const std::string dir = temp_dir("eval_tie_breaker_scenario");
  write_text(dir + "/s.toml",
             "name = \"ties\"\n[env]\nplugin = \"gridworld\"\n[env.params]\n"
             "preset = \"frozenlake4x4\"\n[agent]\nplugin = \"" RL_TEST_PLUGIN_DIR
             "/librl_test_tie_breaker.so\"\n[train]\nepisodes = 400\n"
             "max_steps_per_episode = 100\nseed = 3\n[eval]\nepisodes = 20\n");
  return dir + "/s.toml";
}

TEST_CASE("eval: periodic evaluation leaves training exactly as it was", "[eval]") {
  struct Case {
    const char* name;
    std::string args, every;
    size_t evaluations;  // rows of evals.csv
  };
  const std::vector<Case> cases = {
      {"q_learning", kQLearning, " --set eval.every_episodes=500", 6},
      {"td3", kTd3, " --set eval.every_steps=400", 4},
      // Without the state put back after each evaluation, this one's
      // training episodes would change.
      {"tie_breaker", tie_breaker_scenario(), " --set eval.every_episodes=50", 8},
  };
  for (const auto& c : cases) {
    SECTION(c.name) {
      const std::string plain = temp_dir(std::string("eval_plain_") + c.name);
      const std::string watched = temp_dir(std::string("eval_watched_") + c.name);
      run(c.args, plain);
      run(c.args + c.every, watched);
      // Same training episodes and the same final evaluation.
      CHECK(episodes_without_times(watched) == episodes_without_times(plain));
      const json a = summary(plain), b = summary(watched);
      CHECK(a["train"]["mean_return"] == b["train"]["mean_return"]);
      CHECK(a["eval"]["mean_return"] == b["eval"]["mean_return"]);
      CHECK(read_text(watched + "/agent.state") == read_text(plain + "/agent.state"));
      CHECK_FALSE(fs::exists(plain + "/evals.csv"));

      const auto evals = csv(watched + "/evals.csv");
      REQUIRE(evals.size() == c.evaluations + 1);
      CHECK(evals[0][0] == "steps");
      CHECK(evals[0][2] == "mean_return");
      CHECK(b["periodic_eval"]["evaluations"] == c.evaluations);
      // The last evaluation is of the trained agent, with the final
      // evaluation's episodes: the same score.
      const auto& last = evals.back();
      CHECK(number(last[column(evals[0], "steps")]) == b["train"]["steps"].get<double>());
      CHECK(number(last[column(evals[0], "mean_return")]) ==
            b["eval"]["mean_return"].get<double>());
      CHECK(b["evaluated_agent"]["source"] == "last");
    }
  }
}

TEST_CASE("eval: keep = best evaluates the best periodic state again, exactly", "[eval]") {
  struct Case {
    const char* name;
    std::string args;
  };
  const std::vector<Case> cases = {
      {"q_learning", kQLearning + " --set eval.every_episodes=250 --set eval.keep=best"},
      {"td3", kTd3 + " --set eval.every_steps=200 --set eval.keep=best"},
  };
  for (const auto& c : cases) {
    SECTION(c.name) {
      const std::string dir = temp_dir(std::string("eval_best_") + c.name);
      run(c.args, dir);
      const auto evals = csv(dir + "/evals.csv");
      REQUIRE(evals.size() > 2);
      const size_t mean = column(evals[0], "mean_return"), steps = column(evals[0], "steps");
      size_t best = 1;
      for (size_t i = 2; i < evals.size(); ++i)
        if (number(evals[i][mean]) > number(evals[best][mean])) best = i;
      const json s = summary(dir);
      INFO(read_text(dir + "/evals.csv"));
      CHECK(s["evaluated_agent"]["source"] == "best");
      CHECK(s["evaluated_agent"]["train_steps"].get<double>() == number(evals[best][steps]));
      CHECK(s["evaluated_agent"]["periodic_mean_return"].get<double>() ==
            number(evals[best][mean]));
      CHECK(s["eval"]["mean_return"].get<double>() == number(evals[best][mean]));
      CHECK(s["periodic_eval"]["best"]["mean_return"].get<double>() == number(evals[best][mean]));
      // Here the best state is not the last one (so this checks something).
      if (std::string(c.name) == "td3") CHECK(best + 1 < evals.size());
      CHECK(fs::exists(dir + "/agent.state"));
      CHECK(fs::exists(dir + "/agent-best.state"));
      // rlhost eval takes the best state too.
      const Outcome e = rlhost("eval " + dir + " --quiet --out " + dir + "/again");
      INFO(e.output);
      REQUIRE(e.exit_status <= 1);
      CHECK(summary(dir + "/again")["eval"]["mean_return"] == s["eval"]["mean_return"]);
    }
  }
}

TEST_CASE("eval: rlhost eval on a saved TD3 Pendulum agent gives the run's evaluation", "[eval]") {
  const std::string dir = temp_dir("eval_td3_run");
  run(kTd3, dir);
  REQUIRE(fs::exists(dir + "/agent.state"));
  REQUIRE(fs::exists(dir + "/scenario.toml"));
  const Outcome o = rlhost("eval " + dir + " --quiet");
  INFO(o.output);
  REQUIRE(o.exit_status <= 1);
  const json a = summary(dir), b = summary(dir + "/eval");
  CHECK(b["eval"]["mean_return"] == a["eval"]["mean_return"]);
  CHECK(b["eval"]["std_return"] == a["eval"]["std_return"]);
  CHECK(b["evaluated_agent"]["train_steps"] == a["train"]["steps"]);
  // The same evaluation episodes, line for line.
  auto eval_rows = [](const std::vector<std::vector<std::string>>& rows) {
    std::vector<std::vector<std::string>> out;
    for (const auto& r : rows)
      if (!r.empty() && r[0] == "eval") out.push_back(r);
    return out;
  };
  const auto ours = eval_rows(episodes_without_times(dir + "/eval"));
  CHECK(ours.size() == 3);
  CHECK(ours == eval_rows(episodes_without_times(dir)));

  SECTION("other episodes: another seed, more episodes, another environment") {
    const Outcome more = rlhost("eval " + dir + " --episodes 5 --seed 7 --set env.params.g=9.81" +
                                " --quiet --out " + dir + "/other");
    INFO(more.output);
    REQUIRE(more.exit_status <= 1);
    const json c = summary(dir + "/other");
    CHECK(c["eval"]["episodes"] == 5);
    CHECK(c["seed"] == 7);
    CHECK(c["env_params"]["g"] == 9.81);
    CHECK(c["eval"]["mean_return"] != a["eval"]["mean_return"]);
  }
  SECTION("the agent cannot change") {
    const Outcome bad = rlhost("eval " + dir + " --set agent.params.batch_size=50");
    CHECK(bad.exit_status == 2);
    CHECK_THAT(bad.output,
               Catch::Contains("agent.params.batch_size") && Catch::Contains("cannot change"));
  }
}

TEST_CASE("eval: saved agents and refusals", "[eval]") {
  SECTION("changed spaces are refused") {
    const std::string dir = temp_dir("eval_spaces");
    run(kQLearning, dir);
    REQUIRE(fs::exists(dir + "/agent.state"));
    const Outcome o = rlhost("eval " + dir + " --set env.params.preset=frozenlake8x8");
    CHECK(o.exit_status == 2);
    CHECK_THAT(o.output, Catch::Contains("observation space") && Catch::Contains("agent.state"));
  }
  SECTION("an agent without a state extension keeps no agent.state") {
    const std::string dir = temp_dir("eval_nostate");
    run(scenario("gridworld/frozenlake4x4-random.toml"), dir);
    CHECK(fs::exists(dir + "/scenario.toml"));
    CHECK_FALSE(fs::exists(dir + "/agent.state"));
    const Outcome o = rlhost("eval " + dir);
    CHECK(o.exit_status == 2);
    CHECK_THAT(o.output, Catch::Contains("no agent.state"));
  }
  SECTION("several seeds: a state per seed folder, evaluated one at a time") {
    const std::string dir = temp_dir("eval_seeds");
    run(kQLearning + " --seeds 2 --set eval.every_episodes=1000", dir);
    for (const char* seed : {"/seed-1", "/seed-2"}) {
      CHECK(fs::exists(dir + seed + "/agent.state"));
      CHECK(csv(dir + seed + "/evals.csv").size() == 4);
      CHECK_THAT(read_text(dir + seed + "/scenario.toml"),
                 Catch::Contains(std::string("seed = ") + (seed + 6)));
    }
    const Outcome o = rlhost("eval " + dir);
    CHECK(o.exit_status == 2);
    CHECK_THAT(o.output, Catch::Contains("several seeds") && Catch::Contains("seed-"));
    const Outcome one = rlhost("eval " + dir + "/seed-2 --quiet");
    INFO(one.output);
    REQUIRE(one.exit_status <= 1);
    CHECK(summary(dir + "/seed-2/eval")["eval"]["mean_return"] ==
          summary(dir + "/seed-2")["eval"]["mean_return"]);
  }
  SECTION("periodic evaluation and checkpoints are not combined yet") {
    const std::string dir = temp_dir("eval_ckpt");
    const Outcome o = rlhost("run " + kQLearning +
                             " --set eval.every_episodes=500 --checkpoint-every 1000 --out " + dir);
    CHECK(o.exit_status == 2);
    CHECK_THAT(o.output, Catch::Contains("--checkpoint-every cannot be combined"));
  }
  SECTION("not a run folder") {
    const std::string dir = temp_dir("eval_not_a_run");
    const Outcome o = rlhost("eval " + dir);
    CHECK(o.exit_status == 2);
    CHECK_THAT(o.output, Catch::Contains("no scenario.toml"));
  }
  SECTION("a state file cut short") {
    const std::string dir = temp_dir("eval_cut");
    run(kQLearning, dir);
    const std::string state = read_text(dir + "/agent.state");
    write_text(dir + "/agent.state", state.substr(0, state.size() / 2));
    const Outcome o = rlhost("eval " + dir);
    CHECK(o.exit_status == 2);
    CHECK_THAT(o.output, Catch::Contains("cut short"));
  }
}

TEST_CASE("eval: bad [eval] keys are scenario errors naming file:line", "[eval]") {
  const std::string dir = temp_dir("eval_keys");
  const std::string head =
      "name = \"k\"\n[env]\nplugin = \"gridworld\"\n[env.params]\npreset = \"frozenlake4x4\"\n"
      "[agent]\nplugin = \"q_learning\"\n[train]\nepisodes = 10\n[eval]\nepisodes = 2\n";
  struct Case {
    const char* name;
    std::string lines;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"keep", "every_steps = 10\nkeep = \"worst\"\n", "s.toml:13:8: eval.keep = \"worst\""},
      {"keep without every", "keep = \"best\"\n", "needs eval.every_steps or eval.every_episodes"},
      {"zero", "every_steps = 0\n", "s.toml:12:15: eval.every_steps = 0 must be >= 1"},
      {"both", "every_steps = 10\nevery_episodes = 2\n", "either eval.every_steps or"},
      {"type", "every_episodes = \"often\"\n", "eval.every_episodes must be an integer"},
      {"unknown", "evry_steps = 10\n", "did you mean 'every_steps'"},
  };
  for (const auto& c : cases) {
    SECTION(c.name) {
      write_text(dir + "/s.toml", head + c.lines);
      const Outcome o = rlhost("run " + dir + "/s.toml --check-only");
      CHECK(o.exit_status == 2);
      CHECK_THAT(o.output, Catch::Contains(c.message));
    }
  }
  SECTION("good keys: --check-only checks them and writes nothing") {
    write_text(dir + "/s.toml", head + "every_episodes = 5\nkeep = \"best\"\n");
    const Outcome o = rlhost("run " + dir + "/s.toml --check-only --out " + dir + "/run");
    INFO(o.output);
    CHECK(o.exit_status == 0);
    CHECK_FALSE(fs::exists(dir + "/run"));
  }
  SECTION("no evaluation episodes") {
    write_text(dir + "/s.toml", head.substr(0, head.size() - 13) + "every_steps = 10\n");
    const Outcome o = rlhost("run " + dir + "/s.toml --check-only");
    CHECK(o.exit_status == 2);
    CHECK_THAT(o.output, Catch::Contains("needs eval.episodes >= 1"));
  }
  SECTION("an agent without a state extension") {
    const std::string text = head + "every_episodes = 5\n";
    write_text(dir + "/s.toml", text.substr(0, text.find("q_learning")) + "random" +
                                    text.substr(text.find("q_learning") + 10));
    const Outcome o = rlhost("run " + dir + "/s.toml --check-only");
    CHECK(o.exit_status == 2);
    CHECK_THAT(o.output, Catch::Contains("random") && Catch::Contains("rl.agent.state.v1"));
  }
}
