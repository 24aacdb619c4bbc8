// The `lqr` agent: its gain, its parameters, and the disturbed-lane baseline
// the scenario scenarios/driving/lqr_disturbed.toml runs through the host.
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "c_params.hpp"
#include "driving_env.hpp"
#include "lqr_agent.hpp"

namespace {

const rl_plugin_descriptor_t kLqrSchema =
    rl::sdk::agent_descriptor<rl::lqr::Config::schema>("lqr", "lqr", "test", "");
const rl_plugin_descriptor_t kEnvSchema =
    rl::sdk::env_descriptor<rl::driving::DrivingConfig::schema>("driving", "driving", "test", "");

// The host's seeds (docs/conventions.md, "Seeds"): episode k of the eval
// phase of run seed S resets with derive(S, "eval", k).
uint64_t splitmix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
uint64_t derive(uint64_t seed, const std::string& label) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : label) h = (h ^ c) * 0x100000001b3ULL;
  return splitmix64(seed ^ splitmix64(h));
}
uint64_t eval_seed(uint64_t run_seed, uint64_t episode) {
  return splitmix64(derive(run_seed, "eval") ^ splitmix64(episode));
}

const rl::sdk::Space kObs = rl::sdk::Space::box(5, -INFINITY, INFINITY);
const rl::sdk::Space kAct = rl::sdk::Space::box(2, -1.0, 1.0);

rl::lqr::LqrAgent make_agent(rl::test::CParams& p) {
  return rl::lqr::LqrAgent(rl::sdk::Params(p.get()), kObs, kAct, rl::sdk::Host(nullptr), 0);
}

}  // namespace

TEST_CASE("lqr: the closed loop of the linearised car is stable, P solves the DARE") {
  rl::test::CParams params(kLqrSchema);
  const auto agent = make_agent(params);
  const auto& c = agent.controller();
  const auto& a = c.discrete_model().a;
  const auto& b = c.discrete_model().b;
  const auto w = rl::lqr::weights_of(rl::lqr::Config::schema.defaults());
  const auto& p = c.riccati_p();
  const Eigen::Matrix<double, 5, 5> residual =
      w.q + a.transpose() * p * a -
      a.transpose() * p * b * (w.r + b.transpose() * p * b).inverse() * b.transpose() * p * a - p;
  REQUIRE(residual.cwiseAbs().maxCoeff() < 1e-8 * p.cwiseAbs().maxCoeff());
  const Eigen::Matrix<double, 5, 5> closed = a - b * c.gain();
  const double radius = closed.eigenvalues().cwiseAbs().maxCoeff();
  INFO("closed-loop spectral radius " << radius);
  REQUIRE(radius < 1.0);
  // The open loop is not asymptotically stable (the lateral position integrates).
  REQUIRE(a.eigenvalues().cwiseAbs().maxCoeff() >= 1.0 - 1e-9);
}

TEST_CASE("lqr: at the steady state it applies the steady-state input") {
  rl::test::CParams params(kLqrSchema);
  auto agent = make_agent(params);
  const auto& c = agent.controller();
  const auto z = c.z_ss();
  double action[2];
  agent.act(std::span<const double>(z.data(), 5), false, action);
  REQUIRE(action[0] == Approx(c.steady_state().input.delta / (20.0 * M_PI / 180.0)));
  REQUIRE(action[1] == Approx(c.steady_state().input.a_x));
  // Far off the centre line it saturates at the action box.
  const double far[5] = {4.9, 0.0, 0.0, 0.0, 0.0};
  agent.act(far, false, action);
  REQUIRE(action[0] == 1.0);  // far outside: steer fully toward the centre
}

TEST_CASE("lqr: bad weights and spaces are refused by name") {
  {
    rl::test::CParams params(kLqrSchema);
    params.set_reals("q", {1, 1, 1});
    REQUIRE_THROWS_WITH(make_agent(params),
                        Catch::Contains("'q' = [1, 1, 1]") && Catch::Contains("5x5"));
  }
  {
    rl::test::CParams params(kLqrSchema);
    params.set_reals("r", {1.0, 0.0});
    REQUIRE_THROWS_WITH(make_agent(params),
                        Catch::Contains("'r'") && Catch::Contains("must be positive definite"));
  }
  {
    rl::test::CParams params(kLqrSchema);
    params.set_reals(
        "q", {1, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1}, 5);
    REQUIRE_THROWS_WITH(make_agent(params), Catch::Contains("'q'") &&
                                                Catch::Contains("must be positive semi-definite"));
  }
  {
    rl::test::CParams params(kLqrSchema);
    const auto wrong = rl::sdk::Space::box(4, -1.0, 1.0);
    REQUIRE_THROWS_WITH(
        rl::lqr::LqrAgent(rl::sdk::Params(params.get()), wrong, kAct, rl::sdk::Host(nullptr), 0),
        Catch::Contains("observation"));
  }
  {
    rl::test::CParams params(kLqrSchema);
    params.set_real("radius", 8.0);
    REQUIRE_THROWS_WITH(make_agent(params), Catch::Contains("radius"));
  }
}

namespace {

struct EpisodeOutcome {
  bool failed;
  double mean_abs_lateral_error, max_abs_lateral_error, final_abs_lateral_error, ret;
  std::array<double, 5> start;
};

EpisodeOutcome run_episode(rl::driving::DrivingEnv& env, rl::lqr::LqrAgent& agent, uint64_t seed,
                           int steps) {
  double obs[5], action[2];
  env.reset(seed, obs);
  EpisodeOutcome out{};
  std::copy(obs, obs + 5, out.start.begin());
  agent.begin_episode(false);
  for (int k = 0; k < steps; ++k) {
    agent.act(obs, false, action);
    const auto r = env.step(action, obs);
    out.ret += r.reward;
    if (r.terminated) break;
  }
  agent.end_episode(RL_EPISODE_TIME_LIMIT);
  std::vector<rl::sdk::Metric> m;
  env.episode_metrics(m);
  std::map<std::string, double> by_name;
  for (const auto& x : m) by_name[x.name] = x.value;
  out.failed = by_name.at("failed") != 0.0;
  REQUIRE(by_name.at("success") == (out.failed ? 0.0 : 1.0));
  out.mean_abs_lateral_error = by_name.at("mean_abs_lateral_error");
  out.max_abs_lateral_error = by_name.at("max_abs_lateral_error");
  out.final_abs_lateral_error = std::abs(obs[0]);
  return out;
}

// The smallest peak |rho - radius| over 3 s that any "steer s for n steps,
// then the steady-state steer" manoeuvre (s on a 0.04 grid, n = 1..40, full
// braking or none) reaches from `start` without disturbances: how close to
// the lane edge even a well-chosen open-loop recovery must come.
double best_open_loop_peak(const std::array<double, 5>& start) {
  rl::test::CParams params(kEnvSchema);
  params.set_reals("initial_state", {start.begin(), start.end()});
  params.set_real("ramp_std", 0.0).set_real("accel_noise_std", 0.0);
  params.set_real("max_lateral_error", 99.0);  // measure past the edge
  rl::driving::DrivingEnv env(rl::sdk::Params(params.get()), rl::sdk::Host(nullptr));
  const auto& vehicle = env.config().vehicle();
  const double steer_ss =
      rl::vehicle::solve_steady_state(vehicle).input.delta / vehicle.max_steer();
  const double toward_centre = start[0] > 0 ? 1.0 : -1.0;
  double best = INFINITY;
  for (int i = 0; i <= 25; ++i)
    for (int hold = 1; hold <= 40; ++hold)
      for (double accel : {-1.0, 0.0}) {
        double obs[5];
        env.reset(0, obs);
        double peak = std::abs(obs[0]);
        for (int k = 0; k < 60 && peak < best; ++k) {
          const double action[2] = {k < hold ? toward_centre * 0.04 * i : steer_ss, accel};
          const bool ended = env.step(action, obs).terminated;
          peak = std::max(peak, std::abs(obs[0]));
          if (ended) break;
        }
        best = std::min(best, peak);
      }
  return best;
}

}  // namespace

TEST_CASE("lqr: given the environment's other vehicle parameters, it keeps that car in lane") {
  // A tighter, slipperier corner with a heavier car and no combined slip,
  // set the same on both sides, from a fixed start 1.5 m out and 6 degrees off.
  rl::test::CParams env_params(kEnvSchema), agent_params(kLqrSchema);
  for (auto* p : {&env_params, &agent_params}) {
    p->set_real("radius", 60.0).set_real("u_exp", 12.0).set_real("mu", 0.8);
    p->set_real("m", 1900.0).set_real("i_zz", 3200.0).set_bool("combined_slip", false);
  }
  env_params.set_reals("initial_state", {1.5, -0.1, 1.0, 0.0, 0.0});
  rl::driving::DrivingEnv env(rl::sdk::Params(env_params.get()), rl::sdk::Host(nullptr));
  auto agent = make_agent(agent_params);
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const EpisodeOutcome e = run_episode(env, agent, seed, 400);
    REQUIRE_FALSE(e.failed);
    REQUIRE(e.final_abs_lateral_error < 0.1);
  }
}

// The baseline of issue 4 as scenarios/driving/lqr_disturbed.toml runs it
// (run seed 1, the host's eval seeds): disturbances on (F_ramp ~ N(0, 200) N,
// a_noise ~ N(0, 0.05) m/s^2), random starts, 100 evaluation episodes of 400
// steps (20 s). It never leaves the lane.
TEST_CASE("lqr: with disturbances on it never leaves the lane in 100 episodes of 400 steps") {
  rl::test::CParams env_params(kEnvSchema), agent_params(kLqrSchema);
  rl::driving::DrivingEnv env(rl::sdk::Params(env_params.get()), rl::sdk::Host(nullptr));
  auto agent = make_agent(agent_params);
  REQUIRE(env.config().ramp_std == 200.0);
  REQUIRE(env.config().accel_noise_std == 0.05);
  int failures = 0;
  double sum_mean = 0, worst = 0, sum_final = 0, sum_return = 0;
  for (uint64_t k = 0; k < 100; ++k) {
    const EpisodeOutcome e = run_episode(env, agent, eval_seed(1, k), 400);
    failures += e.failed ? 1 : 0;
    sum_mean += e.mean_abs_lateral_error;
    worst = std::max(worst, e.max_abs_lateral_error);
    sum_final += e.final_abs_lateral_error;
    sum_return += e.ret;
  }
  WARN("LQR, disturbances on, 100 x 400 steps, run seed 1: failures "
       << failures << ", mean |rho - radius| " << sum_mean / 100 << " m, worst " << worst
       << " m, mean final " << sum_final / 100 << " m, mean return " << sum_return / 100);
  REQUIRE(failures == 0);
  // The random start has E|d_rho| = 0.7 sqrt(2/pi) = 0.56 m; the controller
  // brings the car back and keeps it there, so the episode's mean error is a
  // fraction of that and the final error smaller still.
  REQUIRE(sum_mean / 100 < 0.56 / 4);
  REQUIRE(sum_final / 100 < 0.1);
}

// Over many more random starts the LQR does fail now and then (about 2 in
// 1000). Every such start heads outward by more than 20 degrees (psi < -0.35
// rad, the 2-sigma tail of the reset's draw), and from each even the best
// steer-and-hold recovery found comes within 0.5 m of the 5 m lane edge:
// these starts are at the tyres' limit, not where a good controller has room.
TEST_CASE("lqr: its rare failures come only from starts at the physical limit") {
  rl::test::CParams env_params(kEnvSchema), agent_params(kLqrSchema);
  rl::driving::DrivingEnv env(rl::sdk::Params(env_params.get()), rl::sdk::Host(nullptr));
  auto agent = make_agent(agent_params);
  const int episodes = 3000;
  int failures = 0;
  for (uint64_t k = 0; k < static_cast<uint64_t>(episodes); ++k) {
    const EpisodeOutcome e = run_episode(env, agent, eval_seed(7, k), 400);
    if (!e.failed) continue;
    ++failures;
    const double peak = best_open_loop_peak(e.start);
    INFO("failed start [" << e.start[0] << ", " << e.start[1] << ", " << e.start[2] << ", "
                          << e.start[3] << ", " << e.start[4] << "], best open-loop peak " << peak
                          << " m");
    CHECK(e.start[1] < -0.35);
    CHECK(peak > 4.5);
  }
  WARN("LQR: " << failures << " failures in " << episodes << " episodes of 400 steps (run seed 7)");
  REQUIRE(failures <= episodes / 100);
}
