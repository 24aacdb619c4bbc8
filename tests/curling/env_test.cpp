// The environment through its C++ class and through the C ABI
// (librl_curling.so, loaded by the host's loader): spaces, seeds, observation, metrics, rewards,
// parameter errors, the PNG picture.
#include <rl/plugin.h>

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <rl/sdk/streams.hpp>
#include <string>
#include <support/plugins.hpp>
#include <vector>

#include "curling_env.hpp"
#include "scoring.hpp"

using namespace rl::curling;

namespace {

CurlingConfig quiet(Backend backend = Backend::box2d) {
  CurlingConfig c = CurlingConfig::schema.defaults();
  c.backend = backend;
  c.noise_speed = c.noise_angle = 0.0;
  return c;
}

// Action speed for a release speed with the default v_min, v_max.
double speed_action(double v) { return (v - 1.5) / 2.5 * 2.0 - 1.0; }

std::vector<double> metrics(const CurlingEnv& env) {
  std::vector<rl::sdk::Metric> m;
  env.episode_metrics(m);
  std::vector<double> values;
  for (const auto& x : m) values.push_back(x.value);
  return values;
}

const rl::test::Plugin& curling() {
  static const rl::test::Plugin p("librl_curling.so", "curling");
  return p;
}

}  // namespace

TEST_CASE("curling: constant-action draw scores 4 on both backends without noise") {
  // 2.0888 m/s, straight, no spin: the calibrated draw to the button.
  for (Backend backend : {Backend::box2d, Backend::ode}) {
    CurlingEnv env(quiet(backend));
    std::array<double, 60> obs{};
    env.reset(1, obs);
    const double action[3] = {speed_action(2.0888), 0.0, 0.0};
    const auto r = env.step(action, obs);
    REQUIRE(r.terminated);
    REQUIRE(r.reward == 4.0);
    // The thrown stone is the only one in play: first row (x, y, 1, +1).
    REQUIRE(obs[2] == 1.0);
    REQUIRE(obs[3] == 1.0);
    REQUIRE(obs[6] == 0.0);
  }
}

TEST_CASE("curling: same seed gives the same episode, another seed another") {
  for (Backend backend : {Backend::box2d, Backend::ode}) {
    CurlingConfig c = CurlingConfig::schema.defaults();  // default noise
    c.backend = backend;
    c.stones = 8;
    CurlingEnv a(c), b(c);
    std::array<double, 60> oa{}, ob{};
    const double action[3] = {speed_action(2.4), 0.1, 0.4};
    a.reset(7, oa);
    b.reset(7, ob);
    REQUIRE(oa == ob);
    a.step(action, oa);
    b.step(action, ob);
    REQUIRE(oa == ob);
    REQUIRE(metrics(a) == metrics(b));
    b.reset(8, ob);
    b.step(action, ob);
    REQUIRE(metrics(a) != metrics(b));
  }
}

TEST_CASE(
    "curling: random stones: the count asked, in play, not overlapping, observation in [-1, 1]") {
  CurlingConfig c = quiet();
  c.stones = 15;
  CurlingEnv env(c);
  std::array<double, 60> obs{};
  for (uint64_t seed = 0; seed < 20; ++seed) {
    env.reset(seed, obs);
    const auto& s = env.initial_stones();
    REQUIRE(s.size() == 15);
    for (size_t i = 0; i < s.size(); ++i) {
      REQUIRE(std::abs(s[i].x) + stone::radius < sheet::side_x);
      REQUIRE(s[i].y + stone::radius < sheet::far_hog_y);
      for (size_t j = i + 1; j < s.size(); ++j)
        REQUIRE(std::hypot(s[i].x - s[j].x, s[i].y - s[j].y) >= 2 * stone::radius);
    }
    const double y_low = sheet::back_line_y - stone::radius, y_high = sheet::far_hog_y;
    double previous = 0.0;
    for (size_t k = 0; k < 15; ++k) {
      REQUIRE(obs[4 * k + 2] == 1.0);
      REQUIRE(std::abs(obs[4 * k + 3]) == 1.0);
      // Nearest the button first: undo the normalisation.
      const double x = obs[4 * k] * sheet::side_x;
      const double y = (obs[4 * k + 1] * (y_high - y_low) + (y_high + y_low)) / 2;
      REQUIRE(std::hypot(x, y) >= previous - 1e-12);
      previous = std::hypot(x, y);
    }
    const double action[3] = {speed_action(2.5), 0.0, -1.0};
    env.step(action, obs);
    for (double x : obs) REQUIRE(std::abs(x) <= 1.0);
  }
}

TEST_CASE("curling: observation normalisation: button, corners of the range") {
  CurlingConfig c = quiet();
  // [x, y, team] rows: b = (-1, far hog line) of the thrower's team, a on the button.
  c.layout = rl::sdk::RealMatrix{{-1.0, sheet::far_hog_y, 0.0, 0.0, 0.0, 1.0}, 3};
  CurlingEnv env(c);
  std::array<double, 60> obs{};
  env.reset(0, obs);
  const double y_low = sheet::back_line_y - stone::radius;
  REQUIRE(obs[0] == 0.0);  // the button stone first
  REQUIRE(obs[1] == Approx((2 * 0.0 - (y_low + sheet::far_hog_y)) / (sheet::far_hog_y - y_low)));
  REQUIRE(obs[3] == -1.0);
  REQUIRE(obs[4] == Approx(-1.0 / sheet::side_x));
  REQUIRE(obs[5] == Approx(1.0));
  REQUIRE(obs[7] == 1.0);
  REQUIRE(obs[10] == 0.0);
}

TEST_CASE("curling: rewards: rings, end and distance agree with the scoring of the rest state") {
  for (Reward reward : {Reward::rings, Reward::end, Reward::distance}) {
    CurlingConfig c = quiet();
    c.reward = reward;
    c.layout = rl::sdk::RealMatrix{{0.4, -0.2, 1.0}, 3};  // an opponent's guard
    CurlingEnv env(c);
    std::array<double, 60> obs{};
    env.reset(0, obs);
    const double action[3] = {speed_action(2.07), 0.0, 0.0};
    const double r = env.step(action, obs).reward;
    const Stone& t = env.thrown();
    std::vector<rl::sdk::Metric> m;
    env.episode_metrics(m);
    REQUIRE(m.size() == 8);
    REQUIRE(std::string(m[0].name) == "success");
    if (reward == Reward::rings) REQUIRE(r == ring_score(t));
    if (reward == Reward::end) REQUIRE(r == end_score(env.physics().stones(), 0));
    if (reward == Reward::distance) REQUIRE(r == -std::hypot(t.x, t.y));
    REQUIRE(m[4].value == ring_score(t));
    REQUIRE(m[6].value == end_score(env.physics().stones(), 0));
    REQUIRE(m[7].value > 10.0);  // sim_seconds
  }
}

TEST_CASE("curling: a thrown stone short of the far hog line is out of play, scores 0") {
  CurlingEnv env(quiet());
  std::array<double, 60> obs{};
  env.reset(0, obs);
  const double action[3] = {-1.0, 0.0, 0.0};  // 1.5 m/s: stops near y = 12
  REQUIRE(env.step(action, obs).reward == 0.0);
  const auto m = metrics(env);
  REQUIRE(m[5] == 0.0);  // in_play
  REQUIRE(m[2] > sheet::far_hog_y);
  REQUIRE(obs[2] == 0.0);  // not observed
}

TEST_CASE("curling: C ABI: descriptor, create, reset, step, metrics, PNG, errors") {
  const rl_plugin_factory_t* f = curling().factory();
  REQUIRE(f->count(f) == 1);
  const rl_plugin_descriptor_t* d = f->descriptor(f, 0);
  REQUIRE(std::string(d->id) == "curling");
  REQUIRE(d->kind == RL_PLUGIN_ENVIRONMENT);

  for (const char* backend : {"box2d", "ode"}) {
    const auto handle = curling().env(std::string("backend = \"") + backend +
                                      "\"\nnoise_speed = 0.0\nnoise_angle = 0.0\n"
                                      "layout = [[0.5, 0.3, 1.0], [-0.7, 1.0, 0.0]]");
    const rl_env_t* env = handle.get();
    rl_error_t err{};
    rl_space_t obs_space{}, act_space{};
    env->observation_space(env, &obs_space, &err);
    env->action_space(env, &act_space, &err);
    REQUIRE(obs_space.size == 60);
    REQUIRE(act_space.size == 3);
    std::vector<double> obs(60);
    const double action[3] = {speed_action(2.0888), 0.0, 0.0};
    rl_step_result_t result{};
    REQUIRE(env->step(env, action, 3, obs.data(), 60, &result, &err) == RL_STATUS_CALL_ORDER);
    REQUIRE(env->reset(env, 3, obs.data(), 60, &err) == RL_STATUS_OK);
    REQUIRE(obs[2] == 1.0);
    REQUIRE(obs[6] == 1.0);
    REQUIRE(obs[10] == 0.0);
    const double bad[3] = {1.5, 0.0, 0.0};
    REQUIRE(env->step(env, bad, 3, obs.data(), 60, &result, &err) == RL_STATUS_INVALID_ARGUMENT);
    REQUIRE(env->step(env, action, 3, obs.data(), 60, &result, &err) == RL_STATUS_OK);
    REQUIRE(result.terminated == 1);
    REQUIRE(result.reward == 4.0);
    size_t count = 0;
    REQUIRE(env->episode_metrics(env, nullptr, 0, &count, &err) == RL_STATUS_BUFFER_TOO_SMALL);
    std::vector<rl_metric_t> m(count);
    REQUIRE(env->episode_metrics(env, m.data(), count, &count, &err) == RL_STATUS_OK);
    REQUIRE(std::string(m[4].name) == "score");
    REQUIRE(m[4].value == 4.0);

    const auto* png =
        static_cast<const rl_env_render_png_t*>(env->get_extension(env, RL_EXT_ENV_RENDER_PNG));
    REQUIRE(png != nullptr);
    std::string bytes;
    REQUIRE(png->render(env, rl::sdk::StringSink(bytes).stream(), &err) == RL_STATUS_OK);
    REQUIRE(bytes.size() > 1000);
    REQUIRE(bytes.substr(1, 3) == "PNG");
  }

  // Bad values the schema cannot express name the parameter and the value.
  const char* bad[] = {
      "v_min = 3.0\nv_max = 2.0",
      "layout = [[0.0, 0.0, 2.0]]",
      "layout = [[0.0, 0.0, 0.0], [0.1, 0.0, 1.0]]",
      "layout = [[2.3, 0.0, 0.0]]",
      "layout = [[0.0, 0.0, 0.0]]\nstones = 3",
  };
  const char* names[] = {"v_min", "team", "overlapping", "(2.3, 0)", "either"};
  for (size_t i = 0; i < std::size(bad); ++i) {
    const auto created = curling().try_env(curling().params(bad[i]));
    INFO(bad[i] << ": " << created.message);
    REQUIRE(created.status == RL_STATUS_INVALID_ARGUMENT);
    REQUIRE(created.message.find(names[i]) != std::string::npos);
  }
}
