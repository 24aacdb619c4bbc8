// The tabular model: its conventions, and its agreement with step(), and
// a known optimal value on FrozenLake as an end-to-end check.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "test_support.hpp"

using namespace rl::gridworld;

namespace {

std::vector<rl_model_outcome_t> model(const GridWorld& env, uint64_t s, uint64_t a) {
  std::vector<rl_model_outcome_t> out;
  env.model_outcomes(s, a, out);
  return out;
}

Config custom(std::vector<std::string> layout, double slip, TrapMode trap, bool target_terminal,
              int actions) {
  Config c = preset("lecture3x3");
  c.layout = std::move(layout);
  c.slip = slip;
  c.trap = trap;
  c.target_terminal = target_terminal;
  c.actions = actions;
  c.reward_boundary = -2;
  c.reward_target = 3;
  c.reward_trap = -7;
  c.reward_step = -0.25;
  return c;
}

}  // namespace

TEST_CASE("model: terminal states and walls are terminal self-loops with reward 0") {
  Config c = custom({"S#X", "..G"}, 0.2, TrapMode::Terminal, true, 5);
  const GridWorld env(c);
  for (uint64_t s : {1u, 2u, 5u}) {  // wall, terminal trap, terminal target
    for (uint64_t a = 0; a < 5; ++a) {
      const auto out = model(env, s, a);
      REQUIRE(out.size() == 1);
      CHECK(out[0].probability == 1.0);
      CHECK(out[0].next_state == s);
      CHECK(out[0].reward == 0.0);
      CHECK(out[0].terminal == 1);
    }
  }
}

TEST_CASE(
    "model: a restart trap leads to S, not terminal, an absorbing G loops paying its reward") {
  const GridWorld restart(custom({"SX", ".G"}, 0.0, TrapMode::Restart, false, 4));
  const auto into = model(restart, 0, Right);
  REQUIRE(into.size() == 1);
  CHECK(into[0].next_state == 0);
  CHECK(into[0].reward == -7.0);
  CHECK(into[0].terminal == 0);
  for (uint64_t a = 0; a < 4; ++a) {
    const auto out = model(restart, 3, a);
    REQUIRE(out.size() == 1);
    CHECK(out[0].next_state == 3);
    CHECK(out[0].reward == 3.0);
    CHECK(out[0].terminal == 0);
  }
}

TEST_CASE("model: outcomes with the same next state, reward and terminal flag are merged") {
  // From the top-left corner, up and left both bump: one outcome of 1 - slip/2.
  const GridWorld env(custom({"S.", ".G"}, 0.5, TrapMode::Penalty, true, 4));
  const auto out = model(env, 0, Up);
  REQUIRE(out.size() == 2);
  CHECK(out[0].next_state == 0);
  CHECK(out[0].reward == -2.0);
  CHECK(out[0].probability == Approx(0.75));
  CHECK(out[1].next_state == 1);
  CHECK(out[1].probability == Approx(0.25));
  // FrozenLake, state 0, left: left and up bump, down moves (Gymnasium: 2/3 stay, 1/3 down).
  const GridWorld lake(preset("frozenlake4x4"));
  const auto l = model(lake, 0, Left);
  REQUIRE(l.size() == 2);
  CHECK(l[0].next_state == 0);
  CHECK(l[0].probability == Approx(2.0 / 3.0));
  CHECK(l[1].next_state == 4);
  CHECK(l[1].probability == Approx(1.0 / 3.0));
}

TEST_CASE("model: agrees with step() for every preset and for custom worlds with slip") {
  std::vector<std::pair<std::string, Config>> worlds;
  for (const char* name : {"lecture3x3", "frozenlake4x4", "frozenlake8x8", "cliffwalking"})
    worlds.emplace_back(name, preset(name));
  worlds.emplace_back("walls, slip 0.3, penalty",
                      custom({"S.#.", ".X..", "#..G"}, 0.3, TrapMode::Penalty, true, 5));
  worlds.emplace_back("slip 0.5, restart, absorbing",
                      custom({"..X.", "S#.G", "X..."}, 0.5, TrapMode::Restart, false, 5));
  worlds.emplace_back("slip 0.9, terminal traps, two targets",
                      custom({"G.X", ".S.", "X#G"}, 0.9, TrapMode::Terminal, true, 4));
  // Equal trap and boundary rewards: a bump and a restart from S merge in the model.
  Config equal = custom({"SX", ".G"}, 0.4, TrapMode::Restart, true, 4);
  equal.reward_trap = equal.reward_boundary;
  worlds.emplace_back("restart merges with a bump", equal);

  const int n = 4000;  // samples per (state, action), each after a reset with its own seed
  for (const auto& [name, config] : worlds) {
    INFO(name);
    GridWorld env(config);
    const auto& dyn = env.dynamics();
    uint64_t seed = 0;
    for (uint32_t s = 0; s < dyn.states(); ++s) {
      if (dyn.is_dead(s)) continue;  // the episode is never there (checked above)
      for (uint32_t a = 0; a < dyn.actions(); ++a) {
        INFO("state " << s << ", action " << a);
        const auto expected = model(env, s, a);
        double total = 0;
        for (const auto& o : expected) total += o.probability;
        REQUIRE(total == Approx(1.0).margin(1e-12));
        std::vector<int> count(expected.size(), 0);
        for (int k = 0; k < n; ++k) {
          env.reset(++seed);
          env.place(s);
          const Outcome& o = env.step(a);
          const auto match = std::find_if(expected.begin(), expected.end(), [&](const auto& m) {
            return m.next_state == o.next && m.reward == o.reward && m.terminal == o.terminal;
          });
          REQUIRE(match != expected.end());  // exact next state, reward and terminal flag
          ++count[match - expected.begin()];
        }
        for (size_t i = 0; i < expected.size(); ++i) {
          const double p = expected[i].probability;
          CHECK(std::abs(count[i] / double(n) - p) <= 5 * std::sqrt(p * (1 - p) / n) + 1e-12);
        }
      }
    }
  }
}

namespace {

// Value iteration, test-only (S&B eq. 4.10), to check the model against a
// published figure; the DP agents live in their own plugins.
std::vector<double> value_iteration(const GridWorld& env, double gamma) {
  std::vector<double> v(env.model_states(), 0.0);
  for (int sweep = 0; sweep < 1000000; ++sweep) {
    double delta = 0;
    for (uint64_t s = 0; s < env.model_states(); ++s) {
      double best = -INFINITY;
      for (uint64_t a = 0; a < env.model_actions(); ++a) {
        double q = 0;
        for (const auto& o : model(env, s, a))
          q += o.probability * (o.reward + (o.terminal ? 0.0 : gamma * v[o.next_state]));
        best = std::max(best, q);
      }
      delta = std::max(delta, std::abs(best - v[s]));
      v[s] = best;
    }
    if (delta < 1e-14) break;
  }
  return v;
}

}  // namespace

TEST_CASE("model: FrozenLake 4x4 V*(start) = 14/17 at gamma 1 and 0.5420 at gamma 0.99") {
  const GridWorld env(preset("frozenlake4x4"));
  const auto v1 = value_iteration(env, 1.0);
  CHECK(v1[0] == Approx(14.0 / 17.0).margin(1e-9));
  const auto v99 = value_iteration(env, 0.99);
  CHECK(v99[0] == Approx(0.5420).margin(5e-5));
}

TEST_CASE("model: cliff walking V*(start) = -13 at gamma 1") {
  const GridWorld env(preset("cliffwalking"));
  const auto v = value_iteration(env, 1.0);
  CHECK(v[36] == Approx(-13.0).margin(1e-9));
}
