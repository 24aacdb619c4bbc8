// The linear_td agent: semi-gradient SARSA with tile coding solves Mountain
// Car (S&B §10.1, figures 10.1–10.2), Q-learning too; LSTD evaluation agrees
// with batch LSTD on the same data; same seed → same weights; checkpoints
// resume exactly; the C ABI refuses bad parameters with clear messages.
#include <catch2/catch.hpp>
#include <cstring>
#include <limits>
#include <rl/features/batch_lstd.hpp>
#include <rl/features/polynomial_basis.hpp>
#include <string>
#include <support/checkpoint.hpp>
#include <support/episodes.hpp>
#include <vector>

#include "linear_td_agent.hpp"
#include "mountain_car.hpp"

using Catch::Matchers::Contains;
using rl::linear_td::Config;
using rl::linear_td::FeatureKind;
using rl::linear_td::LinearTdAgent;
using rl::linear_td::Method;
using rl::mountain_car::MountainCar;

namespace {

// S&B figure 10.1's agent: 8 tilings of 8 × 8 tiles, α = 0.5/8, ε = 0,
// γ = 1, zero (optimistic) weights.
Config sutton_barto_sarsa() {
  Config c = Config::schema.defaults();
  c.method = Method::Sarsa;
  c.features = FeatureKind::Tile;
  c.tilings = 8;
  c.tiles = {8};
  c.alpha = 0.5;  // applied as 0.5 / 8 per tiling
  c.gamma = 1.0;
  c.epsilon = 0.0;
  c.initial_weight = 0.0;
  return c;
}

struct EpisodeResult {
  int steps = 0;
  bool reached_goal = false;
};

// One episode of env + agent as the host runs it.
EpisodeResult run_episode(MountainCar& env, LinearTdAgent& agent, uint64_t env_seed,
                          bool training) {
  double obs[2], next[2], action[1];
  env.reset(env_seed, obs);
  agent.begin_episode(training);
  EpisodeResult result;
  while (true) {
    agent.act(obs, training, action);
    const auto r = env.step(action, next);
    ++result.steps;
    if (training)
      agent.observe({std::span<const double>(action, 1), r.reward, std::span<const double>(next, 2),
                     r.terminated, r.truncated});
    std::memcpy(obs, next, sizeof obs);
    if (r.terminated || r.truncated) {
      result.reached_goal = r.terminated;
      agent.end_episode(r.terminated ? RL_EPISODE_TERMINATED : RL_EPISODE_TRUNCATED);
      return result;
    }
  }
}

void train(MountainCar& env, LinearTdAgent& agent, int episodes, uint64_t first_seed) {
  for (int k = 0; k < episodes; ++k) run_episode(env, agent, first_seed + k, true);
}

const rl::sdk::Space kObs = MountainCar().observation_space();
const rl::sdk::Space kAct = MountainCar().action_space();

// Trains for `episodes`, then runs 100 greedy episodes. Environment seeds:
// 1000 + k for training episode k, 5000 + k for evaluation episode k.
struct Outcome {
  double train_last100_mean = 0.0;  // steps per episode, last 100 training episodes
  int greedy_successes = 0;         // of 100 greedy episodes, reached the goal (< 200 steps)
  double greedy_mean = 0.0;         // steps per greedy episode (a failure counts 200)
};

Outcome train_and_evaluate(const Config& c, uint64_t agent_seed, int episodes) {
  LinearTdAgent agent(c, kObs, kAct, agent_seed);
  MountainCar env;
  Outcome o;
  for (int k = 0; k < episodes; ++k) {
    const auto r = run_episode(env, agent, 1000 + k, true);
    if (k >= episodes - 100) o.train_last100_mean += r.steps / 100.0;
  }
  for (int k = 0; k < 100; ++k) {
    const auto r = run_episode(env, agent, 5000 + k, false);
    o.greedy_successes += r.reached_goal ? 1 : 0;
    o.greedy_mean += r.steps / 100.0;
  }
  return o;
}

}  // namespace

// Budget: 500 training episodes of at most 200 steps (MountainCar-v0's limit)
// per agent seed, seeds 1–5. S&B figure 10.2 shows episodes of about 120
// steps at this stage for α = 0.5/8. With ε = 0 and a constant α the greedy
// policy keeps changing: from a few start states it can dither at the valley
// bottom where q̂(s, left) ≈ q̂(s, right), which training (still updating) would
// break but a frozen greedy run does not. Measured at this budget: 1 failure
// in 800 greedy episodes over seeds 1–8; at 300 episodes up to 8 in 100. So
// the test asks for 95 of 100 greedy episodes, not all.
TEST_CASE("semi-gradient SARSA with tile coding solves Mountain Car") {
  const uint64_t agent_seed = GENERATE(1, 2, 3, 4, 5);
  const Outcome o = train_and_evaluate(sutton_barto_sarsa(), agent_seed, 500);
  INFO("agent seed " << agent_seed << ": last 100 training episodes " << o.train_last100_mean
                     << " steps; greedy " << o.greedy_successes << "/100 reached the goal, mean "
                     << o.greedy_mean << " steps");
  REQUIRE(o.train_last100_mean < 130.0);
  REQUIRE(o.greedy_successes >= 95);
  REQUIRE(o.greedy_mean < 130.0);
}

TEST_CASE("semi-gradient Q-learning with tile coding also solves Mountain Car") {
  // Same agent and budget with the Q-learning target; the criterion is the
  // greedy episodes reaching the goal (no S&B figure gives a length for it).
  const uint64_t agent_seed = GENERATE(1, 2, 3);
  Config c = sutton_barto_sarsa();
  c.method = Method::QLearning;
  const Outcome o = train_and_evaluate(c, agent_seed, 500);
  INFO("agent seed " << agent_seed << ": last 100 training episodes " << o.train_last100_mean
                     << " steps; greedy " << o.greedy_successes << "/100, mean " << o.greedy_mean);
  REQUIRE(o.greedy_successes >= 95);
}

TEST_CASE("SARSA with the dense bases (Fourier, RBF) learns on Mountain Car too") {
  // No published target for these settings: the claim is only that learning
  // happens. Budget 500 episodes, agent seed 1; the random policy never
  // reaches the goal in 200 steps.
  Config c = sutton_barto_sarsa();
  const int family = GENERATE(0, 1);
  if (family == 0) {
    c.features = FeatureKind::Fourier;  // order 5: 36 features per action
    c.order = 5;
    c.alpha = 0.005;
  } else {
    c.features = FeatureKind::Rbf;  // 9 × 9 centres, σ = 1/8
    c.rbf_centers = 9;
    c.alpha = 0.05;
  }
  LinearTdAgent agent(c, kObs, kAct, 1);
  MountainCar env;
  double first100 = 0.0, last100 = 0.0;
  int reached = 0;
  for (int k = 0; k < 500; ++k) {
    const auto r = run_episode(env, agent, 1000 + k, true);
    if (k < 100) first100 += r.steps / 100.0;
    if (k >= 400) {
      last100 += r.steps / 100.0;
      reached += r.reached_goal ? 1 : 0;
    }
  }
  INFO((family == 0 ? "Fourier" : "RBF")
       << ": first 100 episodes " << first100 << " steps, last 100 " << last100 << ", " << reached
       << " of the last 100 reached the goal");
  REQUIRE(reached >= 50);
}

TEST_CASE("linear_td: same seed, same weights, another seed, other weights") {
  Config c = sutton_barto_sarsa();
  c.epsilon = 0.1;
  LinearTdAgent a(c, kObs, kAct, 9), b(c, kObs, kAct, 9), other(c, kObs, kAct, 10);
  MountainCar env;
  train(env, a, 20, 0);
  train(env, b, 20, 0);
  train(env, other, 20, 0);
  REQUIRE(a.q().weights() == b.q().weights());
  REQUIRE(a.q().weights() != other.q().weights());
}

TEST_CASE("linear_td: a checkpoint resumes exactly (weights, generator, counters)") {
  for (Method method : {Method::Sarsa, Method::Lstd}) {
    Config c = sutton_barto_sarsa();
    c.method = method;
    c.epsilon = 0.2;
    c.epsilon_schedule = rl::linear_td::EpsilonScheduleKind::Exponential;
    c.epsilon_decay = 0.9;
    if (method == Method::Lstd) {
      c.features = FeatureKind::Polynomial;
      c.order = 2;
    }
    MountainCar env;
    LinearTdAgent original(c, kObs, kAct, 5);
    train(env, original, 10, 0);
    const std::string bytes = rl::test::save_bytes(original);
    train(env, original, 10, 10);

    LinearTdAgent resumed(c, kObs, kAct, 12345);  // another seed: load must overwrite it
    rl::test::load_bytes(resumed, bytes);
    train(env, resumed, 10, 10);
    REQUIRE(resumed.q().weights() == original.q().weights());
    const double probe[] = {-0.5, 0.01};
    REQUIRE(resumed.value(probe) == original.value(probe));
    REQUIRE(resumed.epsilon() == original.epsilon());
    std::vector<rl::sdk::Metric> m1, m2;
    original.training_metrics(m1);
    resumed.training_metrics(m2);
    REQUIRE(m1.size() == m2.size());
    for (size_t i = 0; i < m1.size(); ++i) REQUIRE(m1[i].value == m2[i].value);
  }
}

TEST_CASE("linear_td lstd: the agent's incremental LSTD equals batch LSTD on the same data") {
  // The agent evaluates the uniformly random policy with polynomial features
  // of order 2 (d = 9). The same transitions are fed to a batch LSTD.
  Config c = Config::schema.defaults();
  c.method = Method::Lstd;
  c.features = FeatureKind::Polynomial;
  c.order = 2;
  c.gamma = 0.99;
  c.lstd_regularizer = 1e-3;
  LinearTdAgent agent(c, kObs, kAct, 3);
  const rl::features::PolynomialBasis basis(rl::features::BoxNormalizer({-1.2, -0.07}, {0.6, 0.07}),
                                            2);
  rl::features::BatchLSTD batch(basis.dimension(), 1e-3);
  MountainCar env;
  rl::features::FeatureVector x, xn;
  for (int k = 0; k < 20; ++k) {
    double obs[2], next[2], action[1];
    env.reset(k, obs);
    agent.begin_episode(true);
    while (true) {
      agent.act(obs, true, action);
      const auto r = env.step(action, next);
      agent.observe({std::span<const double>(action, 1), r.reward, std::span<const double>(next, 2),
                     r.terminated, r.truncated});
      basis.compute(obs, x);
      basis.compute(next, xn);
      batch.add(x.dense(9), r.reward, xn.dense(9), r.terminated, 0.99);
      std::memcpy(obs, next, sizeof obs);
      if (r.terminated || r.truncated) break;
    }
    agent.end_episode(RL_EPISODE_TRUNCATED);
  }
  const Eigen::VectorXd w = batch.solve();
  for (const auto& s :
       std::vector<std::array<double, 2>>{{-0.5, 0.0}, {-1.0, 0.03}, {0.2, -0.05}}) {
    basis.compute(s, x);
    REQUIRE(agent.value(s) == Approx(x.dense(9).dot(w)).epsilon(1e-8));
  }
  // The random policy almost never reaches the goal and every step costs −1;
  // truncations are bootstrapped, so the values are those of the untruncated
  // task: about −Σ γ^t = −1/(1 − γ) = −100 (up to the features' error).
  const double start[] = {-0.5, 0.0};
  REQUIRE(agent.value(start) == Approx(-100.0).margin(2.0));
}

// ----------------------------------------------------------- the C ABI

TEST_CASE("linear_td through the C ABI: learns, and refuses bad parameters clearly") {
  const rl::test::Plugin agents("librl_linear_td.so", "linear_td");
  const rl::test::Plugin envs("librl_mountain_car.so", "mountain_car");
  REQUIRE(agents.factory()->count(agents.factory()) == 1u);

  const rl_space_t obs = kObs.to_c();
  const rl_space_t act = kAct.to_c();
  const auto create = [&](std::string_view overrides, const rl_space_t* o = nullptr) {
    return agents.try_agent(o ? *o : obs, act, 1, agents.params(overrides));
  };

  SECTION("defaults create a working agent with metrics and state extensions") {
    rl::test::Session s(envs, "", agents, "", 1);
    const rl_agent_t* agent = s.agent();
    rl_error_t err{};
    REQUIRE(agent->get_extension(agent, RL_EXT_AGENT_STATE) != nullptr);
    const auto* metrics =
        static_cast<const rl_agent_metrics_t*>(agent->get_extension(agent, RL_EXT_AGENT_METRICS));
    REQUIRE(metrics != nullptr);
    rl_metric_t m[8];
    size_t count = 0;
    REQUIRE(metrics->metrics(agent, m, 8, &count, &err) == RL_STATUS_OK);
    REQUIRE(count == 6u);
    REQUIRE(std::string(m[0].name) == "epsilon");
    REQUIRE(m[0].value == 0.1);

    // One training episode through both plugins' C interfaces.
    const rl::test::EpisodeRecord e = s.episodes().run(true, 0, 1000);
    REQUIRE(e.steps <= 200);
    REQUIRE(metrics->metrics(agent, m, 8, &count, &err) == RL_STATUS_OK);
    REQUIRE(m[1].value == 1.0);                           // episodes
    REQUIRE(m[2].value == static_cast<double>(e.steps));  // steps
    REQUIRE(m[5].value > 0.0);                            // weight_norm: it learned something
    REQUIRE(s.episodes().metric("success") == 0);
  }

  SECTION("a decaying epsilon schedule without epsilon_decay") {
    const auto created = create("epsilon_schedule = \"linear\"");
    REQUIRE(created.status == RL_STATUS_INVALID_ARGUMENT);
    REQUIRE_THAT(created.message, Contains("epsilon_decay"));
  }

  SECTION("an exponential decay factor above 1") {
    const auto created = create("epsilon_schedule = \"exponential\"\nepsilon_decay = 1.5");
    REQUIRE(created.status == RL_STATUS_INVALID_ARGUMENT);
    REQUIRE_THAT(created.message, Contains("'epsilon_decay' = 1.5") && Contains("<= 1"));
  }

  SECTION("tiles with the wrong number of entries") {
    const auto created = create("tiles = [8, 8, 8]");
    REQUIRE(created.status == RL_STATUS_INVALID_ARGUMENT);
    REQUIRE_THAT(created.message, Contains("'tiles' has 3 numbers"));
  }

  SECTION("an unbounded observation box needs obs_low / obs_high") {
    const double inf = std::numeric_limits<double>::infinity();
    const auto open_box = rl::sdk::Space::box({2}, {-inf, -1.0}, {inf, 1.0});
    const rl_space_t open_c = open_box.to_c();
    const auto created = create("", &open_c);
    REQUIRE(created.status == RL_STATUS_INVALID_ARGUMENT);
    REQUIRE_THAT(created.message, Contains("dimension 0 is unbounded") && Contains("obs_low"));
    REQUIRE(create("obs_low = [-5.0, -1.0]\nobs_high = [5.0, 1.0]", &open_c).status ==
            RL_STATUS_OK);
  }

  SECTION("a box action space is refused") {
    const auto box_space = rl::sdk::Space::box(1, -1.0, 1.0);
    const auto created = agents.try_agent(obs, box_space.to_c(), 1, agents.params());
    REQUIRE(created.status == RL_STATUS_INVALID_ARGUMENT);
    REQUIRE_THAT(created.message, Contains("discrete action space"));
  }
}
