// The rules of section 4: edges and walls, traps in their three modes, the
// target terminal or absorbing, slip, and the episode metrics.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>

#include "test_support.hpp"

using rl::gridworld::Config;
using rl::gridworld::GridWorld;
using rl::gridworld::TrapMode;
using namespace rl::gridworld;  // Action names

namespace {

double metric(const GridWorld& env, const char* name) {
  std::vector<rl::sdk::Metric> m;
  env.episode_metrics(m);
  for (const auto& x : m)
    if (std::string(x.name) == name) return x.value;
  FAIL("no metric " << name);
  return 0;
}

// A world whose rewards are all different, so each rule is visible.
Config distinct_rewards(std::vector<std::string> layout) {
  Config c = preset("lecture3x3");
  c.layout = std::move(layout);
  c.reward_boundary = -2.0;
  c.reward_target = 10.0;
  c.reward_trap = -5.0;
  c.reward_step = -0.5;
  return c;
}

}  // namespace

TEST_CASE("gridworld: actions 0 up, 1 right, 2 down, 3 left, 4 stay") {
  GridWorld env(distinct_rewards({"...", ".S.", "..G"}));
  const std::array<uint32_t, 5> expected{1, 5, 7, 3, 4};
  for (uint32_t a = 0; a < 5; ++a) {
    env.reset(1);
    const Outcome& o = env.step(a);
    CHECK(o.next == expected[a]);
    CHECK(o.reward == -0.5);
    CHECK_FALSE(o.terminal);
  }
  REQUIRE(env.action_space().n() == 5);
  REQUIRE(env.observation_space().n() == 9);
}

TEST_CASE("gridworld: a move into the edge or a wall stays and pays reward_boundary") {
  GridWorld env(distinct_rewards({"S#", ".G"}));
  env.reset(3);
  for (uint32_t a : {Up, Left, Right}) {  // edge, edge, wall
    const Outcome& o = env.step(a);
    CHECK(o.next == 0);
    CHECK(o.reward == -2.0);
    CHECK_FALSE(o.terminal);
  }
  CHECK(metric(env, "boundary_hits") == 3);
  const Outcome& o = env.step(Down);
  CHECK(o.next == 2);
  CHECK(o.reward == -0.5);
  CHECK(metric(env, "boundary_hits") == 3);
}

TEST_CASE("gridworld: trap = penalty pays reward_trap, entering or staying, and goes on") {
  Config c = distinct_rewards({"SX.", "..G"});
  c.trap = TrapMode::Penalty;
  GridWorld env(c);
  env.reset(1);
  const Outcome& in = env.step(Right);
  CHECK(in.next == 1);
  CHECK(in.reward == -5.0);
  CHECK_FALSE(in.terminal);
  const Outcome& stay = env.step(Stay);
  CHECK(stay.next == 1);
  CHECK(stay.reward == -5.0);
  const Outcome& bump = env.step(Up);  // a bump from a trap is a bump
  CHECK(bump.next == 1);
  CHECK(bump.reward == -2.0);
  CHECK(metric(env, "trap_visits") == 2);
  CHECK(metric(env, "success") == 0);
}

TEST_CASE("gridworld: trap = terminal pays reward_trap and ends the episode as a failure") {
  Config c = distinct_rewards({"SX.", "..G"});
  c.trap = TrapMode::Terminal;
  GridWorld env(c);
  env.reset(1);
  const Outcome& o = env.step(Right);
  CHECK(o.next == 1);
  CHECK(o.reward == -5.0);
  CHECK(o.terminal);
  CHECK(metric(env, "success") == 0);
  CHECK(metric(env, "trap_visits") == 1);
}

TEST_CASE("gridworld: trap = restart pays reward_trap and sends the agent back to S") {
  Config c = distinct_rewards({".SX", "..G"});
  c.trap = TrapMode::Restart;
  GridWorld env(c);
  env.reset(1);
  env.step(Left);  // to state 0
  const Outcome& o = env.step(Right);
  REQUIRE(o.next == 1);
  env.step(Right);  // into the trap at state 2
  CHECK(env.position() == 1);
  CHECK(metric(env, "trap_visits") == 1);
  const Outcome& again = env.step(Right);
  CHECK(again.next == 1);
  CHECK(again.reward == -5.0);
  CHECK_FALSE(again.terminal);
  CHECK(metric(env, "trap_visits") == 2);
}

TEST_CASE("gridworld: target_terminal = true ends the episode on G with success") {
  GridWorld env(distinct_rewards({"S.G"}));
  env.reset(1);
  CHECK(metric(env, "success") == 0);
  env.step(Right);
  const Outcome& o = env.step(Right);
  CHECK(o.next == 2);
  CHECK(o.reward == 10.0);
  CHECK(o.terminal);
  CHECK(metric(env, "success") == 1);
}

TEST_CASE("gridworld: target_terminal = false makes G absorbing, paying reward_target forever") {
  Config c = distinct_rewards({"S.G"});
  c.target_terminal = false;
  c.slip = 0.5;  // absorbing means no slipping off G either
  GridWorld env(c);
  env.reset(2);
  while (env.position() != 2) env.step(Right);
  CHECK(metric(env, "success") == 1);
  const double bumps_on_the_way = metric(env, "boundary_hits");
  for (int k = 0; k < 50; ++k) {
    const Outcome& o = env.step(static_cast<uint32_t>(k % 5));
    CHECK(o.next == 2);
    CHECK(o.reward == 10.0);
    CHECK_FALSE(o.terminal);
  }
  CHECK(metric(env, "boundary_hits") == bumps_on_the_way);
}

TEST_CASE("gridworld: slip sends the move sideways with slip / 2 each, never backwards") {
  // From the centre: up is intended, right and left are perpendicular.
  Config c = distinct_rewards({"...", ".S.", "..G"});
  c.slip = 0.4;
  GridWorld env(c);
  const int n = 100000;  // seeds 0 .. n-1, one step each
  std::array<int, 9> count{};
  for (int seed = 0; seed < n; ++seed) {
    env.reset(static_cast<uint64_t>(seed));
    ++count[env.step(Up).next];
  }
  const double sd = std::sqrt(0.2 * 0.8 / n);  // binomial standard deviation of a 0.2 share
  CHECK(std::abs(count[1] / double(n) - 0.6) < 5 * std::sqrt(0.6 * 0.4 / n));
  CHECK(std::abs(count[5] / double(n) - 0.2) < 5 * sd);
  CHECK(std::abs(count[3] / double(n) - 0.2) < 5 * sd);
  CHECK(count[1] + count[5] + count[3] == n);  // never down, never stays
}

TEST_CASE("gridworld: stay never slips") {
  Config c = distinct_rewards({"...", ".S.", "..G"});
  c.slip = 1.0;  // every move goes sideways
  GridWorld env(c);
  for (int seed = 0; seed < 2000; ++seed) {
    env.reset(static_cast<uint64_t>(seed));
    const Outcome& o = env.step(Stay);
    REQUIRE(o.next == 4);
    REQUIRE(o.reward == -0.5);
    env.reset(static_cast<uint64_t>(seed));
    REQUIRE(env.step(Up).next != 1);  // and with slip 1 the intended move never happens
  }
}

TEST_CASE("gridworld: 4 actions means no stay") {
  Config c = preset("lecture3x3");
  c.actions = 4;
  GridWorld env(c);
  REQUIRE(env.action_space().n() == 4);
  REQUIRE(env.model_actions() == 4);
}

TEST_CASE("gridworld: episode metrics are success, trap_visits, boundary_hits, reset by reset") {
  GridWorld env(preset("lecture3x3"));  // lecture 3x3: S.. / .X. / X.G, trap penalty
  env.reset(1);
  env.step(Up);     // bump
  env.step(Right);  // 1
  env.step(Down);   // 4, trap
  env.step(Right);  // 5
  env.step(Down);   // 8, target
  std::vector<rl::sdk::Metric> m;
  env.episode_metrics(m);
  REQUIRE(m.size() == 3);
  CHECK(std::string(m[0].name) == "success");
  CHECK(m[0].value == 1);
  CHECK(std::string(m[1].name) == "trap_visits");
  CHECK(m[1].value == 1);
  CHECK(std::string(m[2].name) == "boundary_hits");
  CHECK(m[2].value == 1);
  env.reset(2);
  CHECK(metric(env, "success") == 0);
  CHECK(metric(env, "trap_visits") == 0);
  CHECK(metric(env, "boundary_hits") == 0);
  CHECK(env.position() == 0);
}

TEST_CASE("gridworld: the ANSI render shows the grid, the agent and the colours") {
  GridWorld env(preset("lecture3x3"));
  env.reset(1);
  env.step(Right);
  const std::string text = env.render_ansi();
  CHECK(text.find("\x1b[7m.") != std::string::npos);     // the agent on state 1, reversed
  CHECK(text.find("\x1b[1;31mX") != std::string::npos);  // a red trap
  CHECK(text.find("\x1b[1;32mG") != std::string::npos);  // a green target
  CHECK(text.find("state 1 (row 0, column 1)") != std::string::npos);
  CHECK(std::count(text.begin(), text.end(), '\n') == 4);  // 3 rows and the status line
}
