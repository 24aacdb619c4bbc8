// Dynamic programming and TD results that the lecture and Sutton & Barto
// state, reproduced through the host, the plugin ABI and the plugins.
#include <catch2/catch.hpp>
#include <rl/host/registry.hpp>
#include <rl/host/runner.hpp>
#include <rl/host/scenario.hpp>
#include <rl/host/value_grid.hpp>
#include <string>
#include <vector>

using namespace rl::host;

namespace {

std::string scenario_path(const std::string& name) {
  return std::string(RL_SOURCE_DIR) + "/scenarios/" + name;
}

RunResult run(const std::string& file, const std::vector<Override>& overrides) {
  Registry registry({RL_PLUGIN_DIR});
  return run_scenario(load_scenario(scenario_path(file), overrides), registry, {});
}

// Values of the lecture's 3x3 world (states s1..s9 row-major; traps s5, s7;
// target s9) after planning with no training episodes.
std::vector<double> plan(const std::string& agent, double gamma, const std::string& extra = "") {
  std::vector<Override> o = {{"agent.plugin", "\"" + agent + "\""},
                             {"agent.params.gamma", std::to_string(gamma)}};
  if (!extra.empty()) o.push_back({"agent.params.policy", extra});
  const RunResult r = run("tabular/lecture3x3-value-iteration.toml", o);
  REQUIRE(r.values.has_value());
  return *r.values;
}

}  // namespace

TEST_CASE("lecture 3x3: value iteration and policy iteration give the exact optimal values") {
  // With gamma = 0.9, reward +1 on entering the target and 0 elsewhere, the
  // optimal value of a cell is gamma^(k-1) for k moves on the shortest
  // trap-free path (through a trap costs -1): hand-computed.
  const std::vector<double> v_star = {0.729, 0.81, 0.9, 0.6561, 0.9, 1.0, 0.9, 1.0, 0.0};
  for (const char* agent : {"value_iteration", "policy_iteration"}) {
    const auto v = plan(agent, 0.9);
    REQUIRE(v.size() == 9);
    for (size_t s = 0; s < 9; ++s) {
      INFO(agent << " s" << s + 1);
      CHECK(v[s] == Approx(v_star[s]).margin(1e-9));
    }
  }
}

TEST_CASE("lecture 3x3: policy evaluation of pi1 and pi2 at gamma = 1 reproduces the table") {
  // pi1 walks around both traps to the target from every cell.
  const auto v1 = plan("policy_evaluation", 1.0, "[1, 1, 2, 0, 1, 2, 1, 1, 4]");
  for (size_t s = 0; s < 8; ++s) CHECK(v1[s] == Approx(1.0).margin(1e-9));
  CHECK(v1[8] == 0.0);
  // pi2: s1 and s4 swap forever (0), s3 stays (0), s2 steps into the trap
  // s5 (-1) and then reaches the target (+1): 0; s5..s8 reach the target.
  const auto v2 = plan("policy_evaluation", 1.0, "[2, 2, 4, 0, 1, 2, 1, 1, 4]");
  const std::vector<double> expected = {0, 0, 0, 0, 1, 1, 1, 1, 0};
  for (size_t s = 0; s < 9; ++s) {
    INFO("s" << s + 1);
    CHECK(v2[s] == Approx(expected[s]).margin(1e-9));
  }
  CHECK(v2[0] == 0.0);
  CHECK(v2[2] == 0.0);
  CHECK(v2[3] == 0.0);
}

TEST_CASE(
    "FrozenLake 4x4 slippery: value iteration gives V*(start) = 14/17 at gamma 1, 0.5420 at 0.99") {
  const auto at = [](double gamma) {
    const RunResult r =
        run("tabular/frozenlake4x4-value-iteration.toml",
            {{"agent.params.gamma", std::to_string(gamma)}, {"eval.episodes", "1"}});
    REQUIRE(r.values.has_value());
    return (*r.values)[0];
  };
  CHECK(at(1.0) == Approx(14.0 / 17.0).margin(1e-6));
  CHECK(at(0.99) == Approx(0.5420).margin(5e-5));
}

TEST_CASE("cliff walking: Sarsa's online return beats Q-learning's (S&B figure 6.4)") {
  // Budget: 500 episodes, alpha 0.5, epsilon 0.1, seeds 1..5. Q-learning
  // learns the optimal path along the cliff and falls off while exploring.
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const std::vector<Override> o = {{"train.seed", std::to_string(seed)}};
    const double sarsa = run("tabular/cliffwalking-sarsa.toml", o).train.mean_return;
    const double q = run("tabular/cliffwalking-q-learning.toml", o).train.mean_return;
    INFO("seed " << seed << ": sarsa " << sarsa << ", q-learning " << q);
    CHECK(sarsa > q + 10.0);
  }
}

TEST_CASE("the integer calls and the double-valued calls give the same runs, bit for bit") {
  // Every tabular control agent on slippery FrozenLake 4x4 and on cliff
  // walking, through RL_EXT_*_DISCRETE (the default) and without it.
  for (const char* file :
       {"tabular/frozenlake4x4-q-learning.toml", "tabular/frozenlake4x4-sarsa.toml",
        "tabular/frozenlake4x4-expected-sarsa.toml", "tabular/frozenlake4x4-monte-carlo.toml",
        "tabular/cliffwalking-sarsa.toml"}) {
    INFO(file);
    const Scenario s = load_scenario(scenario_path(file), {{"train.episodes", "300"}});
    Registry registry({RL_PLUGIN_DIR});
    RunOptions doubles;
    doubles.discrete_calls = false;
    const RunResult a = run_scenario(s, registry, {});
    const RunResult b = run_scenario(s, registry, doubles);
    REQUIRE(a.episodes.size() == b.episodes.size());
    for (size_t i = 0; i < a.episodes.size(); ++i) {
      INFO("episode record " << i);
      CHECK(a.episodes[i].steps == b.episodes[i].steps);
      CHECK(a.episodes[i].episode_return == b.episodes[i].episode_return);
      CHECK(a.episodes[i].metrics == b.episodes[i].metrics);
    }
    REQUIRE(a.values.has_value());
    CHECK(*a.values == *b.values);
    CHECK(a.policy == b.policy);
    CHECK(a.agent_metrics == b.agent_metrics);
  }
}

TEST_CASE("values.txt: the values and greedy actions drawn as the environment's grid") {
  // Value iteration on the lecture's world: the exact V* at gamma = 0.9,
  // arrows from the model (0 up, 1 right, 2 down, 3 left, 4 stay), the
  // terminal target without a value.
  const RunResult vi = run("tabular/lecture3x3-value-iteration.toml", {});
  REQUIRE(vi.grid.has_value());
  CHECK(vi.grid->arrows == std::vector<std::string>{"↑", "→", "↓", "←", "·"});
  CHECK(draw_values(vi) ==
        "v(s) and greedy actions of agent 'value_iteration' on env 'gridworld' (9 states)\n"
        "3 x 3 grid as the environment draws it; arrows: 0 ↑, 1 →, 2 ↓, 3 ←, 4 · (from each "
        "action's mean move in the environment's tabular model); cells where every action ends "
        "the episode show only their character\n"
        "S 0.729 →  . 0.810 →  . 0.900 ↓\n"
        ". 0.656 ↑  X 0.900 →  . 1.000 ↓\n"
        "X 0.900 →  . 1.000 →  G\n");

  // Cliff walking: a trap sends the agent back to the start (a jump, not a
  // move), the cliff cells are never occupied. Q-learning's greedy path goes
  // up from S, right along the cliff, down into G (eval return -13).
  const RunResult q = run("tabular/cliffwalking-q-learning.toml", {});
  REQUIRE(q.grid.has_value());
  CHECK(q.grid->rows == 4);
  CHECK(q.grid->cols == 12);
  CHECK(q.grid->arrows == std::vector<std::string>{"↑", "→", "↓", "←"});
  const auto arrow = [&](int row, int col) {
    return q.grid->arrows[static_cast<size_t>((*q.policy)[static_cast<size_t>(row * 12 + col)])];
  };
  CHECK(arrow(3, 0) == "↑");
  for (int col = 0; col < 11; ++col) CHECK(arrow(2, col) == "→");
  CHECK(arrow(2, 11) == "↓");
  for (int col = 1; col < 12; ++col) CHECK(q.grid->ended[static_cast<size_t>(3 * 12 + col)]);
  CHECK_FALSE(q.grid->ended[3 * 12]);
}
