// CartPole-v1: hand-computed steps against the published equations
// (Florian 2005; Gymnasium's cartpole.py), termination, truncation, reset,
// checkpoints and the C ABI.
#include "cartpole.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <rl/sdk/streams.hpp>
#include <string>
#include <support/plugins.hpp>

#include "param_list.hpp"

using rl::cartpole::CartPole;
using rl::cartpole::State;

namespace {

// The equations as Florian (2005) writes them (frictionless, eqs. 21 and 22),
// arranged differently from the implementation on purpose:
//   θ̈ = [g sin θ + cos θ (−F − m_p l θ̇² sin θ)/(m_c + m_p)] / [l (4/3 − m_p cos² θ/(m_c + m_p))]
//   ẍ = [F + m_p l (θ̇² sin θ − θ̈ cos θ)] / (m_c + m_p)
State florian_euler(const State& s, double F) {
  const double g = 9.8, mc = 1.0, mp = 0.1, l = 0.5, dt = 0.02;
  const double th = s[2], thd = s[3];
  const double thdd =
      (g * std::sin(th) + std::cos(th) * (-F - mp * l * thd * thd * std::sin(th)) / (mc + mp)) /
      (l * (4.0 / 3.0 - mp * std::cos(th) * std::cos(th) / (mc + mp)));
  const double xdd = (F + mp * l * (thd * thd * std::sin(th) - thdd * std::cos(th))) / (mc + mp);
  return {s[0] + dt * s[1], s[1] + dt * xdd, s[2] + dt * s[3], s[3] + dt * thdd};
}

void require_state(const State& got, const State& want, double tol = 1e-12) {
  for (int i = 0; i < 4; ++i) REQUIRE(got[i] == Approx(want[i]).margin(tol));
}

}  // namespace

TEST_CASE("cartpole: two steps right from rest match the closed form") {
  // From rest with F = +10 N: sin θ = 0, so temp = 100/11, the denominator is
  // l (4/3 − 1/11) = 41/66, θ̈ = −600/41 and ẍ = 100/11 + 300/451 = 400/41.
  State s = rl::cartpole::euler_step({0, 0, 0, 0}, 10.0);
  require_state(s, {0.0, 0.02 * 400.0 / 41.0, 0.0, -0.02 * 600.0 / 41.0});
  // θ is still 0, so the accelerations repeat; x and θ now move with the
  // velocities of step one (explicit Euler).
  s = rl::cartpole::euler_step(s, 10.0);
  require_state(s, {0.02 * 8.0 / 41.0, 16.0 / 41.0, -0.02 * 12.0 / 41.0, -24.0 / 41.0});
}

TEST_CASE("cartpole: steps from tilted, spinning states match Florian's equations") {
  const State starts[] = {
      {0.01, -0.02, 0.03, 0.04}, {-1.0, 0.5, -0.15, 1.2}, {2.0, -1.0, 0.2, -2.0}};
  for (const State& start : starts) {
    for (double F : {-10.0, 10.0}) {
      State a = start, b = start;
      for (int k = 0; k < 3; ++k) {
        a = rl::cartpole::euler_step(a, F);
        b = florian_euler(b, F);
      }
      require_state(a, b, 1e-12);
    }
  }
}

TEST_CASE("cartpole: reset draws U(-0.05, 0.05)^4 from the seed") {
  CartPole env;
  double obs[4], again[4], other[4];
  env.reset(7, obs);
  for (double v : obs) {
    REQUIRE(v >= -0.05);
    REQUIRE(v < 0.05);
  }
  env.reset(7, again);
  env.reset(8, other);
  for (int i = 0; i < 4; ++i) REQUIRE(obs[i] == again[i]);
  REQUIRE(obs[0] != other[0]);
  // The draws follow the generator in the order x, ẋ, θ, θ̇.
  rl::sdk::Rng rng(7);
  for (double v : obs) REQUIRE(v == rng.uniform(-0.05, 0.05));
}

TEST_CASE("cartpole: action 0 pushes left, 1 pushes right, reward 1 per step") {
  CartPole env;
  double obs[4];
  env.reset(1, obs);
  const State start = env.state();
  const double left[] = {0.0}, right[] = {1.0};
  auto r = env.step(left, obs);
  require_state(env.state(), rl::cartpole::euler_step(start, -10.0), 0.0);
  REQUIRE(r.reward == 1.0);
  env.reset(1, obs);
  r = env.step(right, obs);
  require_state(env.state(), rl::cartpole::euler_step(start, 10.0), 0.0);
  for (int i = 0; i < 4; ++i) REQUIRE(obs[i] == env.state()[i]);
}

TEST_CASE("cartpole: always pushing right tips the pole over within a few dozen steps") {
  CartPole env;
  double obs[4];
  env.reset(3, obs);
  const double right[] = {1.0};
  int steps = 0;
  double total = 0;
  rl::sdk::StepResult r;
  do {
    r = env.step(right, obs);
    total += r.reward;
    ++steps;
  } while (!r.terminated && !r.truncated);
  REQUIRE(r.terminated);
  REQUIRE_FALSE(r.truncated);
  REQUIRE(total == steps);  // the terminating step is rewarded too
  REQUIRE(steps < 50);
  // Pushing right leans the pole left (θ < 0) past 12° = 0.2094 rad.
  REQUIRE(env.state()[2] < -rl::cartpole::Constants::theta_threshold);
  std::vector<rl::sdk::Metric> m;
  env.episode_metrics(m);
  REQUIRE(m.size() == 1);
  REQUIRE(std::string(m[0].name) == "success");
  REQUIRE(m[0].value == 0.0);
}

TEST_CASE("cartpole: termination thresholds are |x| > 2.4 and |theta| > 12 degrees") {
  using rl::cartpole::out_of_bounds;
  const double th = 12.0 * 2.0 * M_PI / 360.0;
  REQUIRE(th == Approx(0.2094395102));
  REQUIRE_FALSE(out_of_bounds({2.4, 0, 0, 0}));
  REQUIRE(out_of_bounds({2.4000001, 0, 0, 0}));
  REQUIRE(out_of_bounds({-2.4000001, 0, 0, 0}));
  REQUIRE_FALSE(out_of_bounds({0, 0, th, 0}));
  REQUIRE(out_of_bounds({0, 0, th + 1e-9, 0}));
  REQUIRE(out_of_bounds({0, 0, -th - 1e-9, 0}));
  REQUIRE_FALSE(out_of_bounds({0, 1e6, 0, -1e6}));
}

TEST_CASE("cartpole: a balanced pole is truncated at 500 steps and counts as success") {
  // A hand-written controller (push toward the side the pole leans, with
  // angular velocity) keeps the pole up; the env cuts the episode at 500.
  CartPole env;
  double obs[4];
  env.reset(11, obs);
  int steps = 0;
  rl::sdk::StepResult r;
  do {
    const double a[] = {obs[2] + 0.5 * obs[3] + 0.01 * obs[0] + 0.1 * obs[1] > 0 ? 1.0 : 0.0};
    r = env.step(a, obs);
    ++steps;
  } while (!r.terminated && !r.truncated);
  REQUIRE(steps == 500);
  REQUIRE(r.truncated);
  REQUIRE_FALSE(r.terminated);
  std::vector<rl::sdk::Metric> m;
  env.episode_metrics(m);
  REQUIRE(m[0].value == 1.0);
}

TEST_CASE("cartpole: max_episode_steps below 1 is refused, naming the parameter") {
  rl::cartpole::Config c = rl::cartpole::Config::schema.defaults();
  c.max_episode_steps = 0;
  REQUIRE_THROWS_WITH(CartPole(c), Catch::Contains("max_episode_steps") && Catch::Contains("0"));
}

TEST_CASE("cartpole: save and load continue the episode exactly") {
  CartPole a;
  double obs[4];
  a.reset(5, obs);
  const double right[] = {1.0}, left[] = {0.0};
  a.step(right, obs);
  a.step(left, obs);
  std::string bytes;
  rl::sdk::StringSink sink(bytes);
  rl::sdk::ByteWriter w(sink.stream());
  a.save(w);
  CartPole b;
  rl::sdk::StringSource source(bytes);
  rl::sdk::ByteReader r(source.stream());
  b.load(r);
  REQUIRE(b.steps() == 2);
  double oa[4], ob[4];
  for (int k = 0; k < 5; ++k) {
    a.step(right, oa);
    b.step(right, ob);
    for (int i = 0; i < 4; ++i) REQUIRE(oa[i] == ob[i]);
  }
}

TEST_CASE("cartpole: through the C ABI") {
  const rl::test::Plugin lib("librl_cartpole.so", "cartpole");
  const rl_plugin_descriptor_t* d = &lib.descriptor();
  REQUIRE(d != nullptr);
  REQUIRE(d->kind == RL_PLUGIN_ENVIRONMENT);
  rl::test::ParamList p;
  p.integer("max_episode_steps", 500);
  const rl_params_t params = p.c();
  rl_env_t* env = nullptr;
  rl_error_t err{};
  REQUIRE(lib.factory()->create_env(lib.factory(), "cartpole", &params, nullptr, &env, &err) ==
          RL_STATUS_OK);
  rl_space_t os{}, as{};
  REQUIRE(env->observation_space(env, &os, &err) == RL_STATUS_OK);
  REQUIRE(env->action_space(env, &as, &err) == RL_STATUS_OK);
  REQUIRE(os.kind == RL_SPACE_BOX);
  REQUIRE(os.size == 4);
  REQUIRE(os.high[0] == Approx(4.8));
  REQUIRE(os.high[2] == Approx(0.41887902));
  REQUIRE(as.kind == RL_SPACE_DISCRETE);
  REQUIRE(as.n == 2);
  double obs[4];
  REQUIRE(env->reset(env, 9, obs, 4, &err) == RL_STATUS_OK);
  const double bad[] = {2.0};
  rl_step_result_t r{};
  REQUIRE(env->step(env, bad, 1, obs, 4, &r, &err) == RL_STATUS_INVALID_ARGUMENT);
  const double ok[] = {1.0};
  REQUIRE(env->step(env, ok, 1, obs, 4, &r, &err) == RL_STATUS_OK);
  REQUIRE(r.reward == 1.0);
  REQUIRE(env->get_extension(env, RL_EXT_ENV_STATE) != nullptr);
  env->destroy(env);
}
