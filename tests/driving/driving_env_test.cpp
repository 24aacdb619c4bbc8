// The `driving` environment class: reward, termination, reset, determinism,
// metrics, parameters and the picture.
#include "driving_env.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <numbers>
#include <string>
#include <vehicle/steady_state.hpp>

#include "c_params.hpp"

using rl::driving::DrivingConfig;
using rl::driving::DrivingEnv;

namespace {

const rl_plugin_descriptor_t kSchema =
    rl::sdk::env_descriptor<DrivingConfig::schema>("driving", "driving", "test", "");

DrivingEnv make(rl::test::CParams& params) {
  return DrivingEnv(rl::sdk::Params(params.get()), rl::sdk::Host(nullptr));
}

std::map<std::string, double> metrics(const DrivingEnv& env) {
  std::vector<rl::sdk::Metric> out;
  env.episode_metrics(out);
  std::map<std::string, double> m;
  for (const auto& x : out) m[x.name] = x.value;
  return m;
}

double radius_times_theta(const DrivingEnv& env) { return env.config().radius * env.state().theta; }

}  // namespace

TEST_CASE("driving: the schema's defaults give the issue's configuration") {
  rl::test::CParams params(kSchema);
  const DrivingEnv env = make(params);
  const DrivingConfig& c = env.config();
  REQUIRE(c.radius == 100.0);
  REQUIRE(c.u_exp == 15.0);
  REQUIRE(c.max_steer() == Approx(20.0 * std::numbers::pi / 180.0));
  REQUIRE(c.substeps == 4);
  REQUIRE(c.c_rho == Approx(2.0 / 1.5).epsilon(1e-15));
  REQUIRE(c.c_psi == Approx(0.25 / (0.35 * 0.35)).epsilon(1e-15));
  REQUIRE(c.c_u == 0.625);
  REQUIRE(c.max_heading_error == Approx(std::numbers::pi / 3).epsilon(1e-15));
  REQUIRE(c.ramp_std == 200.0);
  REQUIRE(c.accel_noise_std == 0.05);
  REQUIRE_FALSE(c.initial_state.has_value());
  REQUIRE(env.action_space().low() == std::vector<double>{-1.0, -1.0});
  REQUIRE(env.action_space().high() == std::vector<double>{1.0, 1.0});
  REQUIRE(env.observation_space().size() == 5);
}

TEST_CASE("driving: the reward's terms add up exactly") {
  rl::test::CParams params(kSchema);
  DrivingEnv env = make(params);
  double obs[5];
  env.reset(3, obs);
  rl::sdk::Rng rng(4);
  const auto& w = env.config().reward();
  for (int k = 0; k < 100; ++k) {
    const double action[2] = {rng.uniform(-0.2, 0.4), rng.uniform(-1, 1)};
    const auto result = env.step(action, obs);
    const auto& t = env.last_reward_terms();
    REQUIRE(result.reward ==
            t.alive - t.lateral - t.heading - t.speed - t.steer - t.accel - t.fail);
    REQUIRE(t.alive == w.c0);
    REQUIRE(t.lateral == w.c_rho * std::abs(obs[0]));
    REQUIRE(t.heading == w.c_psi * obs[1] * obs[1]);
    REQUIRE(t.speed == w.c_u * std::abs(obs[2]));
    // c_delta / max_steer^2 on delta^2 is c_delta on the normalised steer.
    const double delta = action[0] * env.config().max_steer();
    REQUIRE(
        t.steer ==
        Approx(w.c_delta / std::pow(env.config().max_steer(), 2) * delta * delta).epsilon(1e-14));
    REQUIRE(t.accel == w.c_a * action[1] * action[1]);
    REQUIRE(t.fail == 0.0);
    if (result.terminated) break;
  }
}

TEST_CASE("driving: leaving the lane terminates with the -100 term") {
  SECTION("sideways out of the lane") {
    rl::test::CParams params(kSchema);
    params.set_reals("initial_state", {4.5, -0.3, 0.0, 0.0, 0.0});  // heading outward
    DrivingEnv env = make(params);
    double obs[5];
    env.reset(1, obs);
    REQUIRE(obs[0] == 4.5);
    const double straight[2] = {0.0, 0.0};
    int steps = 0;
    rl::sdk::StepResult r;
    do {
      r = env.step(straight, obs);
      ++steps;
      if (!r.terminated) REQUIRE(std::abs(obs[0]) <= 5.0);
    } while (!r.terminated && steps < 100);
    REQUIRE(r.terminated);
    REQUIRE_FALSE(r.truncated);
    REQUIRE(obs[0] > 5.0);
    REQUIRE(env.last_reward_terms().fail == 100.0);
    REQUIRE(r.reward == Approx(10.0 - 2.0 / 1.5 * obs[0] - 0.25 / 0.1225 * obs[1] * obs[1] -
                               0.625 * std::abs(obs[2]) - 100.0));
    const auto m = metrics(env);
    REQUIRE(m.at("failed") == 1.0);
    REQUIRE(m.at("success") == 0.0);
    REQUIRE(m.at("max_abs_lateral_error") == obs[0]);
  }
  SECTION("too fast") {
    rl::test::CParams params(kSchema);
    params.set_reals("initial_state", {0.0, 0.0, 4.8, 0.0, 0.0});
    params.set_real("ramp_std", 0.0).set_real("accel_noise_std", 0.0);
    DrivingEnv env = make(params);
    double obs[5];
    env.reset(1, obs);
    const double ss_steer = rl::vehicle::solve_steady_state(env.config().vehicle()).input.delta /
                            env.config().max_steer();
    const double flat_out[2] = {ss_steer, 1.0};
    rl::sdk::StepResult r;
    int steps = 0;
    do {
      r = env.step(flat_out, obs);
      ++steps;
    } while (!r.terminated && steps < 100);
    REQUIRE(r.terminated);
    REQUIRE(obs[2] > 5.0);
    REQUIRE(steps <= 6);  // 0.2 m/s at about 1 m/s^2 takes 0.2 s = 4 steps (+ v omega)
    REQUIRE(env.last_reward_terms().fail == 100.0);
  }
}

TEST_CASE("driving: same seed, same trajectory, and another seed, another") {
  rl::test::CParams params(kSchema);
  DrivingEnv a = make(params), b = make(params), c = make(params);
  double oa[5], ob[5], oc[5];
  a.reset(42, oa);
  b.reset(42, ob);
  c.reset(43, oc);
  REQUIRE(std::equal(oa, oa + 5, ob));
  REQUIRE_FALSE(std::equal(oa, oa + 5, oc));
  const double action[2] = {0.3, 0.0};
  for (int k = 0; k < 200; ++k) {
    const auto ra = a.step(action, oa);
    const auto rb = b.step(action, ob);
    REQUIRE(std::equal(oa, oa + 5, ob));
    REQUIRE(ra.reward == rb.reward);
    if (ra.terminated) break;
  }
  // Same start, other seed: the disturbances differ.
  rl::test::CParams fixed(kSchema);
  fixed.set_reals("initial_state", {0.0, 0.0, 0.0, 0.0, 0.0});
  DrivingEnv d = make(fixed), e = make(fixed);
  d.reset(1, oa);
  e.reset(2, ob);
  REQUIRE(std::equal(oa, oa + 5, ob));
  d.step(action, oa);
  e.step(action, ob);
  REQUIRE(oa[3] != ob[3]);
  // A reset with the first seed repeats the first episode exactly.
  d.reset(1, oa);
  e.reset(1, ob);
  d.step(action, oa);
  e.step(action, ob);
  REQUIRE(std::equal(oa, oa + 5, ob));
}

TEST_CASE("driving: reset draws clipped normal initial errors") {
  rl::test::CParams params(kSchema);
  DrivingEnv env = make(params);
  const double limits[5] = {2.1, std::numbers::pi / 6, 3.0, 0.3, 0.3};
  const double stds[5] = {0.7, std::numbers::pi / 18, 1.0, 0.1, 0.1};
  double sum2[5] = {0, 0, 0, 0, 0};
  const int n = 20000;
  for (int seed = 0; seed < n; ++seed) {
    double obs[5];
    env.reset(static_cast<uint64_t>(seed), obs);
    for (int i = 0; i < 5; ++i) {
      REQUIRE(std::abs(obs[i]) <= limits[i]);
      sum2[i] += obs[i] * obs[i];
    }
  }
  // Clipping at 3 sigma removes 0.3% of the mass; the spread matches sigma.
  for (int i = 0; i < 5; ++i) REQUIRE(std::sqrt(sum2[i] / n) == Approx(stds[i]).epsilon(0.03));
}

TEST_CASE("driving: episode metrics over the states visited") {
  rl::test::CParams params(kSchema);
  DrivingEnv env = make(params);
  double obs[5];
  env.reset(9, obs);
  // Hold the steady-state steer: the car stays in the lane for these 2.5 s.
  const auto& vehicle = env.config().vehicle();
  const double action[2] = {
      rl::vehicle::solve_steady_state(vehicle).input.delta / vehicle.max_steer(), 0.0};
  double sum_rho = std::abs(obs[0]), max_rho = std::abs(obs[0]), sum_psi = std::abs(obs[1]),
         sum_u = std::abs(obs[2]);
  int steps = 0;
  for (; steps < 50; ++steps) {
    if (env.step(action, obs).terminated) break;
    sum_rho += std::abs(obs[0]);
    max_rho = std::max(max_rho, std::abs(obs[0]));
    sum_psi += std::abs(obs[1]);
    sum_u += std::abs(obs[2]);
  }
  REQUIRE(steps == 50);
  std::vector<rl::sdk::Metric> out;
  env.episode_metrics(out);
  const std::vector<std::string> names = {"mean_abs_lateral_error",
                                          "max_abs_lateral_error",
                                          "mean_abs_heading_error",
                                          "mean_abs_speed_error",
                                          "failed",
                                          "success",
                                          "distance"};
  REQUIRE(out.size() == names.size());
  for (size_t i = 0; i < names.size(); ++i) REQUIRE(out[i].name == names[i]);
  const auto m = metrics(env);
  REQUIRE(m.at("mean_abs_lateral_error") == Approx(sum_rho / 51));
  REQUIRE(m.at("max_abs_lateral_error") == max_rho);
  REQUIRE(m.at("mean_abs_heading_error") == Approx(sum_psi / 51));
  REQUIRE(m.at("mean_abs_speed_error") == Approx(sum_u / 51));
  REQUIRE(m.at("failed") == 0.0);
  REQUIRE(m.at("success") == 1.0);
  // 2.5 s at roughly 15 m/s: the arc length is near 37.5 m.
  REQUIRE(m.at("distance") == Approx(radius_times_theta(env)).epsilon(1e-12));
  REQUIRE(m.at("distance") > 25.0);
  REQUIRE(m.at("distance") < 50.0);
}

TEST_CASE("driving: parameters the schema cannot check are refused by name") {
  {
    rl::test::CParams params(kSchema);
    params.set_reals("initial_state", {0.0, 0.0, 0.0});
    REQUIRE_THROWS_WITH(make(params), Catch::Contains("initial_state") && Catch::Contains("3"));
  }
  {
    rl::test::CParams params(kSchema);
    params.set_reals("initial_state", {6.0, 0.0, 0.0, 0.0, 0.0});
    REQUIRE_THROWS_WITH(make(params), Catch::Contains("initial_state") && Catch::Contains("lane"));
  }
  {
    rl::test::CParams params(kSchema);
    params.set_real("max_lateral_error", 20.0).set_real("radius", 10.0);
    REQUIRE_THROWS_WITH(make(params), Catch::Contains("max_lateral_error"));
  }
  {
    rl::test::CParams params(kSchema);
    params.set_real("max_speed_error", 6.0).set_real("u_exp", 5.0);
    REQUIRE_THROWS_WITH(make(params), Catch::Contains("max_speed_error"));
  }
  {
    rl::test::CParams params(kSchema);
    params.set_real("mu", 0.1);  // mu g = 0.98 < max_accel
    REQUIRE_THROWS_WITH(make(params), Catch::Contains("max_accel"));
  }
}

TEST_CASE("driving: the picture is a PNG of the episode") {
  rl::test::CParams params(kSchema);
  DrivingEnv env = make(params);
  double obs[5];
  env.reset(5, obs);
  const double action[2] = {0.3, 0.1};
  for (int k = 0; k < 100; ++k)
    if (env.step(action, obs).terminated) break;
  const std::string png = env.render_png();
  REQUIRE(png.size() > 2000);
  REQUIRE(png.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
  std::ofstream(std::string(RL_BUILD_DIR) + "/driving_render_test.png", std::ios::binary) << png;
}

TEST_CASE("driving: a narrower lane narrows the random start to 90% of its limits") {
  rl::test::CParams params(kSchema);
  params.set_real("max_lateral_error", 1.0).set_real("max_heading_error", 0.2);
  params.set_real("max_speed_error", 1.0);
  DrivingEnv env = make(params);
  double largest[3] = {0, 0, 0};
  for (uint64_t seed = 0; seed < 2000; ++seed) {
    double obs[5];
    env.reset(seed, obs);
    for (int i = 0; i < 3; ++i) largest[i] = std::max(largest[i], std::abs(obs[i]));
  }
  REQUIRE(largest[0] == Approx(0.9));
  REQUIRE(largest[1] == Approx(0.18));
  REQUIRE(largest[2] == Approx(0.9));
}

TEST_CASE("driving: a saved episode resumes exactly") {
  rl::test::CParams params(kSchema);
  DrivingEnv a = make(params), b = make(params);
  double oa[5], ob[5];
  a.reset(21, oa);
  b.reset(99, ob);
  const double action[2] = {0.09, 0.0};
  for (int k = 0; k < 30; ++k) a.step(action, oa);
  std::string bytes;
  const rl_ostream_t out{&bytes, [](const rl_ostream_t* s, const void* data, uint64_t size) {
                           static_cast<std::string*>(s->ctx)->append(static_cast<const char*>(data),
                                                                     size);
                           return static_cast<int64_t>(size);
                         }};
  rl::sdk::ByteWriter writer(&out);
  a.save(writer);
  struct Cursor {
    const std::string* bytes;
    size_t at;
  } cursor{&bytes, 0};
  const rl_istream_t in{&cursor, [](const rl_istream_t* s, void* data, uint64_t size) {
                          auto* c = static_cast<Cursor*>(s->ctx);
                          const size_t n = std::min<size_t>(size, c->bytes->size() - c->at);
                          std::memcpy(data, c->bytes->data() + c->at, n);
                          c->at += n;
                          return static_cast<int64_t>(n);
                        }};
  rl::sdk::ByteReader reader(&in);
  b.load(reader);
  // save -> load -> save gives the same bytes.
  std::string again;
  const rl_ostream_t out_again{&again, out.write};
  rl::sdk::ByteWriter writer_again(&out_again);
  b.save(writer_again);
  REQUIRE(again == bytes);
  for (int k = 0; k < 30; ++k) {
    const auto ra = a.step(action, oa);
    const auto rb = b.step(action, ob);
    REQUIRE(std::equal(oa, oa + 5, ob));
    REQUIRE(ra.reward == rb.reward);
  }
  REQUIRE(metrics(a) == metrics(b));
  REQUIRE(a.render_png() == b.render_png());
}
