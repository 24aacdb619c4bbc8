// Pendulum-v1 against the published equations (Gymnasium's pendulum.py),
// stepped by hand.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <numbers>
#include <pendulum.hpp>
#include <string>
#include <vector>

using rl::pendulum::Pendulum;
using rl::pendulum::State;
using std::numbers::pi;

TEST_CASE("pendulum: one step by hand, new velocity first, then the angle") {
  Pendulum env;
  std::vector<double> obs(3), next(3);
  env.reset(1, obs);
  env.set_state({1.0, 0.5});
  const double u[] = {1.5};
  const auto r = env.step(u, next);
  // θ̇' = 0.5 + (3·10/2 · sin 1 + 3 · 1.5) · 0.05 = 0.5 + (12.622064772 + 4.5) · 0.05
  const double theta_dot = 0.5 + (15.0 * 0.8414709848078965 + 4.5) * 0.05;
  CHECK(theta_dot == Approx(1.3561032386).epsilon(1e-10));
  // θ' = 1 + θ̇' · 0.05 (the new velocity)
  const double theta = 1.0 + theta_dot * 0.05;
  CHECK(env.state().theta_dot == Approx(theta_dot).epsilon(1e-14));
  CHECK(env.state().theta == Approx(theta).epsilon(1e-14));
  // reward from the state before the step: −(1² + 0.1 · 0.5² + 0.001 · 1.5²)
  CHECK(r.reward == Approx(-1.02725).epsilon(1e-14));
  CHECK(next[0] == Approx(std::cos(theta)).epsilon(1e-14));
  CHECK(next[1] == Approx(std::sin(theta)).epsilon(1e-14));
  CHECK(next[2] == Approx(theta_dot).epsilon(1e-14));
  CHECK_FALSE(r.terminated);
  CHECK_FALSE(r.truncated);
}

TEST_CASE("pendulum: the velocity is clipped to ±8 before it moves the angle") {
  const State s = rl::pendulum::dynamics({pi / 2, 7.8}, 2.0, 10.0);
  // 7.8 + (15 · 1 + 6) · 0.05 = 8.85 → 8; θ' = π/2 + 8 · 0.05
  CHECK(s.theta_dot == 8.0);
  CHECK(s.theta == Approx(pi / 2 + 0.4).epsilon(1e-14));
  const State t = rl::pendulum::dynamics({-pi / 2, -7.8}, -2.0, 10.0);
  CHECK(t.theta_dot == -8.0);
  // reward: −((π/2)² + 0.1 · 7.8² + 0.001 · 2²) = −(2.4674011 + 6.084 + 0.004)
  CHECK(rl::pendulum::reward({pi / 2, 7.8}, 2.0) == Approx(-8.5554011003).epsilon(1e-10));
}

TEST_CASE("pendulum: the cost uses the angle wrapped into −π ≤ θ < π") {
  CHECK(rl::pendulum::angle_normalize(4.0) == Approx(4.0 - 2 * pi).epsilon(1e-14));
  CHECK(rl::pendulum::angle_normalize(-4.0) == Approx(-4.0 + 2 * pi).epsilon(1e-14));
  CHECK(rl::pendulum::angle_normalize(pi) == Approx(-pi).epsilon(1e-14));  // numpy: (2π % 2π) − π
  CHECK(rl::pendulum::angle_normalize(0.3 + 6 * pi) == Approx(0.3).epsilon(1e-12));
  CHECK(rl::pendulum::reward({4.0, 0.0}, 0.0) == Approx(-(4.0 - 2 * pi) * (4.0 - 2 * pi)));
  // The other gravity of the constructor enters as 3g/(2l).
  const State s = rl::pendulum::dynamics({0.5, 0.0}, 0.0, 9.81);
  CHECK(s.theta_dot == Approx(3 * 9.81 / 2 * std::sin(0.5) * 0.05).epsilon(1e-14));
}

TEST_CASE("pendulum: reset is seeded and uniform on −π ≤ θ < π, −1 ≤ θ̇ < 1") {
  Pendulum a, b;
  std::vector<double> oa(3), ob(3);
  a.reset(42, oa);
  b.reset(42, ob);
  CHECK(oa == ob);
  b.reset(43, ob);
  CHECK(oa != ob);
  double min_theta = 10, max_theta = -10, min_dot = 10, max_dot = -10;
  for (uint64_t seed = 0; seed < 2000; ++seed) {
    a.reset(seed, oa);
    const State& s = a.state();
    min_theta = std::min(min_theta, s.theta);
    max_theta = std::max(max_theta, s.theta);
    min_dot = std::min(min_dot, s.theta_dot);
    max_dot = std::max(max_dot, s.theta_dot);
    REQUIRE(oa[0] == std::cos(s.theta));
    REQUIRE(oa[1] == std::sin(s.theta));
    REQUIRE(oa[2] == s.theta_dot);
  }
  CHECK(min_theta >= -pi);
  CHECK(max_theta < pi);
  CHECK(min_theta < -pi + 0.05);  // 2000 draws cover the range
  CHECK(max_theta > pi - 0.05);
  CHECK(min_dot >= -1.0);
  CHECK(max_dot < 1.0);
  CHECK(min_dot < -0.98);
  CHECK(max_dot > 0.98);
}

TEST_CASE("pendulum: truncated after 200 steps, never terminated, success when held upright") {
  Pendulum env;
  std::vector<double> obs(3), next(3);
  const double zero[] = {0.0};
  std::vector<rl::sdk::Metric> metrics;

  env.reset(7, obs);
  env.set_state({0.0, 0.0});  // balanced upright: sin 0 = 0 keeps it there
  for (int t = 1; t <= 200; ++t) {
    const auto r = env.step(zero, next);
    REQUIRE_FALSE(r.terminated);
    REQUIRE(r.truncated == (t == 200));
  }
  env.episode_metrics(metrics);
  REQUIRE(metrics.size() == 1);
  CHECK(std::string(metrics[0].name) == "success");
  CHECK(metrics[0].value == 1.0);

  env.reset(7, obs);
  env.set_state({pi, 0.0});  // hanging down, at rest
  for (int t = 0; t < 200; ++t) env.step(zero, next);
  metrics.clear();
  env.episode_metrics(metrics);
  CHECK(metrics[0].value == 0.0);

  rl::pendulum::Config five = rl::pendulum::Config::schema.defaults();
  five.max_episode_steps = 5;
  Pendulum short_env(five);
  short_env.reset(1, obs);
  for (int t = 1; t <= 5; ++t) CHECK(short_env.step(zero, next).truncated == (t == 5));
}

TEST_CASE("pendulum: spaces and parameter errors") {
  Pendulum env;
  CHECK(env.action_space().low() == std::vector<double>{-2.0});
  CHECK(env.action_space().high() == std::vector<double>{2.0});
  CHECK(env.observation_space().high() == std::vector<double>{1.0, 1.0, 8.0});
  rl::pendulum::Config c = rl::pendulum::Config::schema.defaults();
  c.max_episode_steps = 0;
  CHECK_THROWS_WITH(Pendulum(c), Catch::Contains("max_episode_steps") && Catch::Contains("0"));
  c = rl::pendulum::Config::schema.defaults();
  c.g = std::nan("");
  CHECK_THROWS_WITH(Pendulum(c), Catch::Contains("'g'"));
}

TEST_CASE("pendulum: a saved state continues identically") {
  Pendulum env;
  std::vector<double> obs(3), next(3), other(3);
  env.reset(3, obs);
  const double u[] = {0.7};
  for (int t = 0; t < 20; ++t) env.step(u, next);
  std::string bytes;
  const rl_ostream_t out{&bytes, [](const rl_ostream_t* s, const void* p, uint64_t n) -> int64_t {
                           static_cast<std::string*>(s->ctx)->append(static_cast<const char*>(p),
                                                                     n);
                           return static_cast<int64_t>(n);
                         }};
  rl::sdk::ByteWriter w(&out);
  env.save(w);
  struct Cursor {
    std::string* bytes;
    size_t at;
  } cursor{&bytes, 0};
  const rl_istream_t in{&cursor, [](const rl_istream_t* s, void* p, uint64_t n) -> int64_t {
                          auto* c = static_cast<Cursor*>(s->ctx);
                          const uint64_t k = std::min<uint64_t>(n, c->bytes->size() - c->at);
                          std::memcpy(p, c->bytes->data() + c->at, k);
                          c->at += k;
                          return static_cast<int64_t>(k);
                        }};
  Pendulum copy;
  rl::sdk::ByteReader r(&in);
  copy.load(r);
  for (int t = 20; t < 200; ++t) {
    const auto a = env.step(u, next);
    const auto b = copy.step(u, other);
    REQUIRE(next == other);
    REQUIRE(a.reward == b.reward);
    REQUIRE(a.truncated == b.truncated);
  }
}
