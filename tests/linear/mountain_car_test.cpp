// MountainCar-v0 against the published equations, worked by hand:
//   v' = clip(v + (a − 1)·0.001 − 0.0025·cos(3p), −0.07, 0.07)
//   p' = clip(p + v', −1.2, 0.6);  v' = 0 if p' = −1.2 and v' < 0
#include "mountain_car.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using rl::mountain_car::dynamics;
using rl::mountain_car::MountainCar;
using rl::mountain_car::State;

TEST_CASE("mountain car: three steps from (-0.5, 0) worked by hand") {
  // a = 2: v = 0.001 − 0.0025·cos(−1.5) = 0.001 − 0.0025 × 0.0707372 = 0.000823157
  State s = dynamics({-0.5, 0.0}, 2);
  REQUIRE(s[1] == Approx(0.0008231569958307428).epsilon(1e-12));
  REQUIRE(s[0] == Approx(-0.49917684300416926).epsilon(1e-12));
  s = dynamics(s, 2);
  REQUIRE(s[1] == Approx(0.0016401563248160246).epsilon(1e-12));
  REQUIRE(s[0] == Approx(-0.49753668667935325).epsilon(1e-12));
  s = dynamics(s, 0);
  REQUIRE(s[1] == Approx(0.00044488974700586273).epsilon(1e-12));
  REQUIRE(s[0] == Approx(-0.4970917969323474).epsilon(1e-12));
  // a = 1 is no push: only gravity acts, −0.0025·cos(3·0.49) ≈ −0.000252.
  s = dynamics({0.49, 0.02}, 1);
  REQUIRE(s[1] == Approx(0.01974843566653267).epsilon(1e-12));
  REQUIRE(s[0] == Approx(0.5097484356665327).epsilon(1e-12));
}

TEST_CASE("mountain car: speed limit, right bound and the inelastic left wall") {
  // 0.07 + 0.001 − 0.0025·cos(1.77) = 0.0714947 → clipped to 0.07; 0.59 + 0.07 → 0.6.
  State s = dynamics({0.59, 0.07}, 2);
  REQUIRE(s[1] == 0.07);
  REQUIRE(s[0] == 0.6);
  // Below the limit it is not clipped: 0.0695 + 0.001 − 0.0025·cos(0.9) = 0.068946.
  s = dynamics({0.3, 0.0695}, 2);
  REQUIRE(s[1] == Approx(0.06894597507932335).epsilon(1e-12));
  // Hitting the left wall: position clipped to −1.2, velocity set to 0.
  s = dynamics({-1.19, -0.02}, 0);
  REQUIRE(s[0] == -1.2);
  REQUIRE(s[1] == 0.0);
  // At the wall with a positive velocity the car keeps it.
  s = dynamics({-1.2, 0.0}, 2);
  REQUIRE(s[1] > 0.0);
}

TEST_CASE("mountain car: reset in U(-0.6, -0.4) with zero velocity, same seed same start") {
  MountainCar env;
  double obs[2], again[2];
  double low = 0.0, high = -1.0;
  for (uint64_t seed = 0; seed < 500; ++seed) {
    env.reset(seed, obs);
    REQUIRE(obs[0] >= -0.6);
    REQUIRE(obs[0] < -0.4);
    REQUIRE(obs[1] == 0.0);
    low = std::min(low, obs[0]);
    high = std::max(high, obs[0]);
    env.reset(seed, again);
    REQUIRE(again[0] == obs[0]);
  }
  REQUIRE(low < -0.59);  // the whole interval is used
  REQUIRE(high > -0.41);
}

TEST_CASE("mountain car: reward -1 per step, truncation after 200 steps, spaces") {
  MountainCar env;
  REQUIRE(env.action_space().n() == 3u);
  REQUIRE(env.observation_space().low() == std::vector<double>{-1.2, -0.07});
  REQUIRE(env.observation_space().high() == std::vector<double>{0.6, 0.07});
  double obs[2];
  env.reset(3, obs);
  const double idle[] = {1.0};
  rl::sdk::StepResult r;
  for (int t = 1; t <= 200; ++t) {
    r = env.step(idle, obs);
    REQUIRE(r.reward == -1.0);
    REQUIRE_FALSE(r.terminated);  // doing nothing never reaches the goal
    REQUIRE(r.truncated == (t == 200));
  }
  std::vector<rl::sdk::Metric> m;
  env.episode_metrics(m);
  REQUIRE(m[0].name == std::string("success"));
  REQUIRE(m[0].value == 0.0);
}

TEST_CASE("mountain car: the energy-pumping policy reaches the goal, termination and success") {
  // Push in the direction of motion (a classic hand-made solution).
  MountainCar env;
  double obs[2];
  env.reset(11, obs);
  rl::sdk::StepResult r;
  int t = 0;
  while (true) {
    const double a[] = {obs[1] < 0.0 ? 0.0 : 2.0};
    r = env.step(a, obs);
    ++t;
    if (r.terminated || r.truncated) break;
  }
  REQUIRE(r.terminated);
  REQUIRE_FALSE(r.truncated);
  REQUIRE(t < 200);
  REQUIRE(obs[0] >= 0.5);
  REQUIRE(obs[1] >= 0.0);
  std::vector<rl::sdk::Metric> m;
  env.episode_metrics(m);
  REQUIRE(m[0].value == 1.0);
  REQUIRE(m[1].value >= 0.5);  // max_position
}

TEST_CASE("mountain car: goal_velocity is honoured") {
  rl::mountain_car::Config c = rl::mountain_car::Config::schema.defaults();
  c.goal_velocity = 0.05;
  MountainCar env(c);
  double obs[2];
  env.reset(0, obs);
  env.set_state({0.49, 0.02});  // reaches 0.5097 with velocity 0.0197 < 0.05
  const double idle[] = {1.0};
  REQUIRE_FALSE(env.step(idle, obs).terminated);
  MountainCar plain;
  plain.reset(0, obs);
  plain.set_state({0.49, 0.02});
  REQUIRE(plain.step(idle, obs).terminated);
}
