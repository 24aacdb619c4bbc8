// The bandit environment: q* drawn at reset from the given distribution, the
// reward distributions, truncation, the metrics, the random walk, errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <support/plugins.hpp>

#include "bandit_env.hpp"

using rl::bandit::Bandit;
using rl::bandit::Config;
using rl::bandit::Distribution;

namespace {

Config defaults() { return Config::schema.defaults(); }

}  // namespace

TEST_CASE("bandit: reset draws q* ~ N(mean, q_std^2) afresh, the same for the same seed") {
  Config c = defaults();
  c.mean = 4.0;
  Bandit env(c);
  env.reset(7);
  const auto first = env.q_star();
  env.reset(7);
  CHECK(env.q_star() == first);
  env.reset(8);
  CHECK(env.q_star() != first);
  // Over 2000 resets the 20000 draws have mean 4 and variance 1 (5-sigma bounds).
  double sum = 0, sum2 = 0;
  for (uint64_t seed = 0; seed < 2000; ++seed) {
    env.reset(seed);
    for (double q : env.q_star()) {
      sum += q;
      sum2 += q * q;
    }
  }
  const double n = 20000, mean = sum / n, var = sum2 / n - mean * mean;
  CHECK(std::abs(mean - 4.0) < 5 * std::sqrt(1 / n));
  CHECK(std::abs(var - 1.0) < 5 * std::sqrt(2 / n));
}

TEST_CASE("bandit: gaussian rewards are N(q*(a), 1) and the episode is truncated after `steps`") {
  Config c = defaults();
  c.steps = 20000;
  c.final_window = 10;
  Bandit env(c);
  env.reset(3);
  const double q = env.q_star()[2];
  double sum = 0, sum2 = 0;
  for (int t = 1; t <= 20000; ++t) {
    const auto r = env.step(2);
    CHECK_FALSE(r.terminated);
    CHECK(r.truncated == (t == 20000));
    sum += r.reward;
    sum2 += r.reward * r.reward;
  }
  const double mean = sum / 20000, var = sum2 / 20000 - mean * mean;
  CHECK(std::abs(mean - q) < 5 * std::sqrt(1 / 20000.0));
  CHECK(std::abs(var - 1.0) < 5 * std::sqrt(2 / 20000.0));
}

TEST_CASE("bandit: bernoulli arms pay 1 with the given probabilities") {
  Config c = defaults();
  c.arms = 3;
  c.distribution = Distribution::Bernoulli;
  c.probabilities = std::vector<double>{0.0, 0.3, 1.0};
  c.steps = 10000;
  Bandit env(c);
  env.reset(1);
  CHECK(env.best_arm() == 2);
  double ones = 0;
  for (int t = 0; t < 10000; ++t) {
    const double r = env.step(1).reward;
    CHECK((r == 0.0 || r == 1.0));
    ones += r;
  }
  CHECK(std::abs(ones / 10000 - 0.3) < 5 * std::sqrt(0.21 / 10000));
  env.reset(2);
  CHECK(env.step(0).reward == 0.0);
  CHECK(env.step(2).reward == 1.0);
}

TEST_CASE("bandit: without probabilities, bernoulli q* are uniform on the unit interval") {
  Config c = defaults();
  c.distribution = Distribution::Bernoulli;
  Bandit env(c);
  double sum = 0;
  for (uint64_t seed = 0; seed < 1000; ++seed) {
    env.reset(seed);
    for (double q : env.q_star()) {
      CHECK((q >= 0.0 && q < 1.0));
      sum += q;
    }
  }
  CHECK(std::abs(sum / 10000 - 0.5) < 5 * std::sqrt(1.0 / 12 / 10000));
}

TEST_CASE("bandit: the metrics of a scripted episode") {
  Config c = defaults();
  c.arms = 2;
  c.distribution = Distribution::Bernoulli;
  c.probabilities = std::vector<double>{0.25, 1.0};
  c.steps = 4;
  c.final_window = 2;
  Bandit env(c);
  env.reset(1);
  // Actions 1, 0, 1, 0: arm 1 always pays 1.
  double rewards[4];
  for (int t = 0; t < 4; ++t) rewards[t] = env.step(t % 2 == 0 ? 1 : 0).reward;
  std::vector<rl::sdk::Metric> m;
  env.episode_metrics(m);
  auto metric = [&](const char* name) {
    for (const auto& x : m)
      if (std::string(x.name) == name) return x.value;
    FAIL("no metric " << name);
    return 0.0;
  };
  CHECK(metric("success") == 0.0);  // the last arm pulled (0) is not the best
  CHECK(metric("last_reward") == rewards[3]);
  CHECK(metric("mean_reward") == Approx((rewards[0] + rewards[1] + rewards[2] + rewards[3]) / 4));
  CHECK(metric("optimal_action") == 0.5);
  CHECK(metric("regret") == Approx(2 * 0.75));
  CHECK(metric("final_reward") == Approx((rewards[2] + rewards[3]) / 2));
  CHECK(metric("final_optimal_action") == 0.5);
}

TEST_CASE("bandit: with walk_std each q*(a) takes a N(0, walk_std^2) step after every step") {
  Config c = defaults();
  c.q_std = 0.0;  // all arms start equal (S&B exercise 2.5)
  c.walk_std = 0.01;
  c.steps = 10000;
  Bandit env(c);
  env.reset(5);
  for (double q : env.q_star()) CHECK(q == 0.0);
  for (int t = 0; t < 10000; ++t) env.step(0);
  // After 10000 steps each q*(a) ~ N(0, 1): all in (-5, 5), not all equal.
  double spread = 0;
  for (double q : env.q_star()) {
    CHECK(std::abs(q) < 5.0);
    spread += std::abs(q - env.q_star()[0]);
  }
  CHECK(spread > 0.0);
}

TEST_CASE("bandit: parameters the environment refuses name themselves") {
  const rl::test::Plugin plugin("librl_bandit.so", "bandit");
  auto refused = [&](const char* overrides) {
    const auto c = plugin.try_env(plugin.params(overrides));
    CHECK(c.status == RL_STATUS_INVALID_ARGUMENT);
    return c.message;
  };
  CHECK_THAT(refused("probabilities = [0.5, 0.5]"),
             Catch::Contains("'probabilities'") && Catch::Contains("bernoulli"));
  CHECK_THAT(refused("distribution = \"bernoulli\"\nprobabilities = [0.5, 0.5]"),
             Catch::Contains("one per arm (arms = 10)"));
  CHECK_THAT(refused("distribution = \"bernoulli\"\nwalk_std = 0.1"),
             Catch::Contains("'walk_std'"));
  CHECK_THAT(refused("steps = 10\nfinal_window = 11"), Catch::Contains("'final_window'"));
  CHECK_THROWS(plugin.params("distribution = \"poisson\""));
  CHECK_THROWS(plugin.params("distribution = \"bernoulli\"\nprobabilities = [0.5, 1.5]"));
}
