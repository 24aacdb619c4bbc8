// The bandit agents' updates against their equations, their choices, the
// fresh start of every episode, no learning outside training, and
// checkpoints.
#include <catch2/catch.hpp>
#include <cmath>
#include <support/checkpoint.hpp>
#include <support/param_builder.hpp>
#include <support/plugins.hpp>
#include <support/test_host.hpp>

#include "epsilon_greedy.hpp"
#include "gradient_bandit.hpp"
#include "thompson.hpp"
#include "ucb.hpp"

using namespace rl::bandits;
using rl::sdk::Space;

namespace {

rl::test::TestHost& host() {
  static rl::test::TestHost h;
  return h;
}

template <class Agent>
Agent make(const char* id, std::initializer_list<std::pair<const char*, double>> reals,
           uint64_t arms = 3, uint64_t seed = 1) {
  static std::vector<std::unique_ptr<rl::test::Plugin>> plugins;
  plugins.push_back(std::make_unique<rl::test::Plugin>("librl_bandits.so", id));
  rl::test::ParamBuilder p(plugins.back()->descriptor());
  for (const auto& [name, value] : reals) p.real(name, value);
  return Agent(p.sdk(), Space::discrete(1), Space::discrete(arms), host().sdk(), seed);
}

// R for the action the agent last chose (which the host reports as `action`).
void reward(rl::sdk::DiscreteAgent& agent, uint64_t action, double r) {
  agent.observe_discrete({action, r, 0, false, false});
}

}  // namespace

TEST_CASE("epsilon_greedy: sample averages are the mean of each arm's rewards") {
  auto agent = make<EpsilonGreedy>("epsilon_greedy", {{"epsilon", 1.0}});
  agent.begin_episode(true);
  double sum[3] = {}, n[3] = {};
  rl::sdk::Rng rng(4);
  for (int t = 0; t < 300; ++t) {
    const uint64_t a = agent.act_discrete(0, true);
    const double r = rng.normal();
    sum[a] += r;
    n[a] += 1;
    reward(agent, a, r);
  }
  for (int a = 0; a < 3; ++a) {
    REQUIRE(n[a] > 0);
    CHECK(agent.q()[a] == Approx(sum[a] / n[a]));
  }
}

TEST_CASE("epsilon_greedy: a constant step size is eq. 2.5, greedy with epsilon = 0") {
  auto agent = make<EpsilonGreedy>("epsilon_greedy", {{"epsilon", 0.0}, {"initial_q", 5.0}});
  rl::test::ParamBuilder p(rl::test::Plugin("librl_bandits.so", "epsilon_greedy").descriptor());
  p.real("epsilon", 0.0).real("initial_q", 5.0).string("step_size", "constant").real("alpha", 0.5);
  EpsilonGreedy constant(p.sdk(), Space::discrete(1), Space::discrete(3), host().sdk(), 1);
  constant.begin_episode(true);
  // Optimistic: every arm is tried once before any is tried twice.
  std::vector<int> tried(3, 0);
  for (int t = 0; t < 3; ++t) {
    const uint64_t a = constant.act_discrete(0, true);
    ++tried[a];
    reward(constant, a, 1.0);  // Q ← 5 + 0.5 (1 − 5) = 3
    CHECK(constant.q()[a] == 3.0);
  }
  CHECK(tried == std::vector<int>{1, 1, 1});
  reward(constant, constant.act_discrete(0, true), -1.0);  // 3 + 0.5 (−1 − 3) = 1
  int ones = 0;
  for (double q : constant.q()) ones += q == 1.0;
  CHECK(ones == 1);
  (void)agent;
}

TEST_CASE("bandit agents start afresh at every episode and learn only in training") {
  auto agent = make<EpsilonGreedy>("epsilon_greedy", {{"epsilon", 0.0}});
  agent.begin_episode(true);
  reward(agent, agent.act_discrete(0, true), 2.0);
  agent.end_episode(RL_EPISODE_TRUNCATED);
  agent.begin_episode(false);
  for (double q : agent.q()) CHECK(q == 0.0);
  reward(agent, agent.act_discrete(0, false), 2.0);
  for (double q : agent.q()) CHECK(q == 0.0);
}

TEST_CASE("ucb: every arm once, then argmax Q + c sqrt(ln t / N) (eq. 2.10)") {
  auto agent = make<Ucb>("ucb", {{"c", 2.0}});
  agent.begin_episode(true);
  std::vector<int> tried(3, 0);
  const double r[3] = {1.0, 0.0, 0.5};
  for (int t = 0; t < 3; ++t) {
    const uint64_t a = agent.act_discrete(0, true);
    ++tried[a];
    reward(agent, a, r[a]);
  }
  CHECK(tried == std::vector<int>{1, 1, 1});
  // t = 4, N = 1 each: the bounds are r + 2 sqrt(ln 4): arm 0 is largest.
  CHECK(agent.act_discrete(0, true) == 0);
  reward(agent, 0, 1.0);
  // t = 5: arm 0: 1 + 2 sqrt(ln 5 / 2) = 2.794; arm 2: 0.5 + 2 sqrt(ln 5) = 3.037.
  CHECK(agent.act_discrete(0, true) == 2);
  CHECK(agent.q() == std::vector<double>{1.0, 0.0, 0.5});
}

TEST_CASE("gradient_bandit: one step of eq. 2.12 from H = 0") {
  rl::test::ParamBuilder p(rl::test::Plugin("librl_bandits.so", "gradient_bandit").descriptor());
  p.real("alpha", 0.4).boolean("baseline", false);
  GradientBandit agent(p.sdk(), Space::discrete(1), Space::discrete(4), host().sdk(), 1);
  agent.begin_episode(true);
  const uint64_t a = agent.act_discrete(0, true);
  reward(agent, a, 2.0);
  // H(A) = 0.4 · 2 · (1 − 1/4) = 0.6, H(b) = −0.4 · 2 · 1/4 = −0.2.
  for (uint64_t b = 0; b < 4; ++b) CHECK(agent.h()[b] == Approx(b == a ? 0.6 : -0.2));
  double sum = 0, z = std::exp(0.6) + 3 * std::exp(-0.2);
  for (uint64_t b = 0; b < 4; ++b) {
    CHECK(agent.pi()[b] == Approx(std::exp(agent.h()[b]) / z));
    sum += agent.pi()[b];
  }
  CHECK(sum == Approx(1.0));
}

TEST_CASE("gradient_bandit: with the baseline, R̄_1 = R_1 and then the mean of earlier rewards") {
  auto agent = make<GradientBandit>("gradient_bandit", {{"alpha", 0.5}}, 2);
  agent.begin_episode(true);
  const uint64_t a = agent.act_discrete(0, true);
  reward(agent, a, 3.0);  // R − R̄ = 0: nothing moves
  CHECK(agent.h() == std::vector<double>{0.0, 0.0});
  const uint64_t b = agent.act_discrete(0, true);
  reward(agent, b, 5.0);  // R̄ = 3: H(B) += 0.5 · 2 · 0.5, the other −= 0.5 · 2 · 0.5
  CHECK(agent.h()[b] == Approx(0.5));
  CHECK(agent.h()[1 - b] == Approx(-0.5));
}

TEST_CASE("thompson: Gamma and Beta draws have the right moments") {
  rl::sdk::Rng rng(9);
  for (double shape : {0.5, 1.0, 3.5}) {
    double sum = 0, sum2 = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      const double x = gamma_sample(rng, shape);
      sum += x;
      sum2 += x * x;
    }
    const double mean = sum / n, var = sum2 / n - mean * mean;
    INFO("shape " << shape);
    CHECK(mean == Approx(shape).epsilon(0.02));
    CHECK(var == Approx(shape).epsilon(0.05));
  }
  double sum = 0;
  for (int i = 0; i < 100000; ++i) sum += beta_sample(rng, 2.0, 6.0);
  CHECK(sum / 100000 == Approx(0.25).epsilon(0.01));
}

TEST_CASE("thompson: the beta posterior concentrates on the best Bernoulli arm") {
  rl::test::ParamBuilder p(rl::test::Plugin("librl_bandits.so", "thompson").descriptor());
  p.string("prior", "beta");
  Thompson agent(p.sdk(), Space::discrete(1), Space::discrete(2), host().sdk(), 3);
  agent.begin_episode(true);
  rl::sdk::Rng rng(5);
  const double prob[2] = {0.2, 0.8};
  int best = 0;
  for (int t = 0; t < 2000; ++t) {
    const uint64_t a = agent.act_discrete(0, true);
    best += t >= 1000 && a == 1;
    reward(agent, a, rng.uniform() < prob[a] ? 1.0 : 0.0);
  }
  CHECK(best > 980);
  CHECK(agent.act_discrete(0, false) == 1);
  CHECK_THROWS_WITH(reward(agent, 1, 2.0), Catch::Contains("rewards in [0, 1]"));
}

TEST_CASE("thompson: the gaussian posterior mean after N rewards") {
  auto agent = make<Thompson>("thompson", {{"prior_mean", 1.0}, {"prior_std", 2.0}}, 2);
  agent.begin_episode(true);
  const uint64_t a = agent.act_discrete(0, true);
  reward(agent, a, 3.0);
  reward(agent, a, 5.0);
  // τ = 1/σ0² + N/σ² = 1/4 + 2, μ = (μ0/σ0² + ΣR/σ²) / τ = (1/4 + 8) / 2.25.
  CHECK(agent.posterior_mean(a) == Approx(8.25 / 2.25));
  CHECK(agent.posterior_mean(1 - a) == 1.0);
  CHECK(agent.act_discrete(0, false) == a);
}

namespace {

// 50 steps, save, load into an agent seeded otherwise, 50 more steps on both.
template <class Agent>
void continues_after_load(const char* id) {
  INFO(id);
  rl::test::ParamBuilder p(rl::test::Plugin("librl_bandits.so", id).descriptor());
  Agent a(p.sdk(), Space::discrete(1), Space::discrete(5), host().sdk(), 11);
  Agent b(p.sdk(), Space::discrete(1), Space::discrete(5), host().sdk(), 99);
  rl::sdk::Rng rewards(1);
  auto steps = [&](Agent& agent, rl::sdk::Rng rng, int n) {
    std::vector<uint64_t> actions;
    for (int t = 0; t < n; ++t) {
      const uint64_t action = agent.act_discrete(0, true);
      actions.push_back(action);
      reward(agent, action, rng.normal(static_cast<double>(action), 1.0));
    }
    return actions;
  };
  a.begin_episode(true);
  b.begin_episode(true);
  steps(a, rewards, 50);
  rl::test::load_bytes(b, rl::test::save_bytes(a));
  CHECK(steps(a, rewards, 50) == steps(b, rewards, 50));
  CHECK(rl::test::save_bytes(a) == rl::test::save_bytes(b));
}

}  // namespace

TEST_CASE("bandit agents: a checkpoint mid-run continues exactly") {
  continues_after_load<EpsilonGreedy>("epsilon_greedy");
  continues_after_load<Ucb>("ucb");
  continues_after_load<GradientBandit>("gradient_bandit");
  continues_after_load<Thompson>("thompson");
}
