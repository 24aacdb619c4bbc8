// One update at a time, computed by hand: eqs. 6.7, 6.8, 6.9 and the
// Monte Carlo returns of S&B 5.4; terminal vs truncated bootstrapping.
#include <catch2/catch.hpp>

#include "expected_sarsa.hpp"
#include "monte_carlo.hpp"
#include "q_learning.hpp"
#include "sarsa.hpp"
#include "support.hpp"

using namespace tabular_test;
using rl::sdk::Space;

namespace {

template <class Agent>
std::unique_ptr<Agent> make(ParamSet params, uint64_t seed = 1) {
  FakeHost host;
  return std::make_unique<Agent>(params.sdk(), Space::discrete(2), Space::discrete(2), host.sdk(),
                                 seed);
}

ParamSet td(const char* id) {
  return ParamSet(td_lib().descriptor(id))
      .real("initial_q", 2.0)
      .real("alpha", 0.5)
      .real("gamma", 0.9)
      .real("epsilon", 0.5);
}

// act in `s` (greedy when explore = false), then report a transition.
uint64_t step(rl::sdk::Agent& agent, double s, bool explore, double r, double next, bool terminated,
              bool truncated) {
  double a = -1;
  agent.act(std::span<const double>(&s, 1), explore, std::span<double>(&a, 1));
  agent.observe({std::span<const double>(&a, 1), r, std::span<const double>(&next, 1), terminated,
                 truncated});
  return static_cast<uint64_t>(a);
}

// Makes q(1, ·) = {1, 2}: from state 1, action 0 (greedy on ties), reward 0, terminal.
void prepare(rl::sdk::Agent& agent) {
  agent.begin_episode(true);
  REQUIRE(step(agent, 1, false, 0.0, 0, true, false) == 0);  // q(1,0) = 2 + 0.5(0 − 2) = 1
  agent.end_episode(RL_EPISODE_TERMINATED);
}

}  // namespace

TEST_CASE("tabular: Q-learning update, eq. 6.8: bootstraps from max_a Q(S', a)") {
  auto agent = make<rl::td::QLearning>(td("q_learning"));
  prepare(*agent);
  CHECK(agent->q()(1, 0) == 1.0);
  agent->begin_episode(true);
  step(*agent, 0, false, 1.0, 1, false, false);
  // 2 + 0.5 (1 + 0.9 · max(1, 2) − 2) = 2.4
  CHECK(agent->q()(0, 0) == Approx(2.4));
  agent->end_episode(RL_EPISODE_TIME_LIMIT);
}

TEST_CASE(
    "tabular: Expected Sarsa update, eq. 6.9: bootstraps from the epsilon-greedy expectation") {
  auto agent = make<rl::td::ExpectedSarsa>(td("expected_sarsa"));
  prepare(*agent);
  agent->begin_episode(true);
  step(*agent, 0, false, 1.0, 1, false, false);
  // Σ_a π(a|1) Q(1, a) = (1 − 0.5) · 2 + 0.5 · (1 + 2) / 2 = 1.75
  // 2 + 0.5 (1 + 0.9 · 1.75 − 2) = 2.2875
  CHECK(agent->q()(0, 0) == Approx(2.2875));
  agent->end_episode(RL_EPISODE_TIME_LIMIT);
}

TEST_CASE("tabular: Sarsa update, eq. 6.7: bootstraps from Q(S', A') and then takes that A'") {
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    auto agent = make<rl::td::Sarsa>(td("sarsa"), seed);
    prepare(*agent);
    agent->begin_episode(true);
    step(*agent, 0, false, 1.0, 1, false, false);
    // The next act in S' = 1 must return the A' the update used.
    const double s_next = 1;
    double a_next = -1;
    agent->act(std::span<const double>(&s_next, 1), true, std::span<double>(&a_next, 1));
    const double q_next = a_next == 0 ? 1.0 : 2.0;
    CHECK(agent->q()(0, 0) == Approx(2.0 + 0.5 * (1.0 + 0.9 * q_next - 2.0)));
    agent->observe({std::span<const double>(&a_next, 1), 0.0, std::span<const double>(&s_next, 1),
                    true, false});
    agent->end_episode(RL_EPISODE_TERMINATED);
  }
}

TEST_CASE("tabular: TD updates: terminal transitions do not bootstrap, truncated ones do") {
  auto check = [](auto tag, const char* id) {
    using Agent = typename decltype(tag)::type;
    auto terminal = make<Agent>(td(id)), truncated = make<Agent>(td(id)),
         plain = make<Agent>(td(id));
    for (auto* a : {terminal.get(), truncated.get(), plain.get()}) a->begin_episode(true);
    step(*terminal, 0, false, 1.0, 1, true, false);
    step(*truncated, 0, false, 1.0, 1, false, true);
    step(*plain, 0, false, 1.0, 1, false, false);
    CHECK(terminal->q()(0, 0) == Approx(1.5));   // 2 + 0.5 (1 − 2)
    CHECK(truncated->q()(0, 0) == Approx(2.4));  // 2 + 0.5 (1 + 0.9·2 − 2)
    CHECK(truncated->q()(0, 0) == plain->q()(0, 0));
    terminal->end_episode(RL_EPISODE_TERMINATED);
    truncated->end_episode(RL_EPISODE_TRUNCATED);
    plain->end_episode(RL_EPISODE_TIME_LIMIT);
  };
  check(std::type_identity<rl::td::QLearning>{}, "q_learning");
  check(std::type_identity<rl::td::Sarsa>{}, "sarsa");
  check(std::type_identity<rl::td::ExpectedSarsa>{}, "expected_sarsa");
}

namespace {

// The episode S0=0, A0=0, R1=1; S1=1, A1=0, R2=0; S2=0, A2=0, R3=2 (terminal), γ = 0.5:
// G2 = 2, G1 = 0 + 0.5·2 = 1, G0 = 1 + 0.5·1 = 1.5.
std::unique_ptr<rl::mc::MonteCarlo> mc_after_episode(ParamSet params,
                                                     rl_episode_end_t end = RL_EPISODE_TERMINATED) {
  auto agent = make<rl::mc::MonteCarlo>(params.real("gamma", 0.5));
  agent->begin_episode(true);
  step(*agent, 0, false, 1.0, 1, false, false);
  step(*agent, 1, false, 0.0, 0, false, false);
  step(*agent, 0, false, 2.0, 1, end == RL_EPISODE_TERMINATED, end != RL_EPISODE_TERMINATED);
  CHECK(agent->q()(0, 0) == 0.0);  // nothing is learned before the episode ends
  agent->end_episode(end);
  return agent;
}

}  // namespace

TEST_CASE("tabular: Monte Carlo: first-visit and every-visit averages of the returns") {
  const auto& d = mc_lib().descriptor("monte_carlo");
  const auto first = mc_after_episode(ParamSet(d));
  CHECK(first->q()(0, 0) == Approx(1.5));  // first visit at t = 0 only
  CHECK(first->q()(1, 0) == Approx(1.0));
  CHECK(first->q()(0, 1) == 0.0);

  const auto every = mc_after_episode(ParamSet(d).boolean("first_visit", false));
  CHECK(every->q()(0, 0) == Approx((2.0 + 1.5) / 2));  // visits at t = 2 and t = 0
  CHECK(every->q()(1, 0) == Approx(1.0));

  const auto constant =
      mc_after_episode(ParamSet(d).string("step_size", "constant").real("alpha", 0.5));
  CHECK(constant->q()(0, 0) == Approx(0.75));  // 0 + 0.5 (1.5 − 0)

  // A time-limited episode is learned from (its returns end where it ended);
  // an aborted one is not.
  CHECK(mc_after_episode(ParamSet(d), RL_EPISODE_TIME_LIMIT)->q()(0, 0) == Approx(1.5));
  CHECK(mc_after_episode(ParamSet(d), RL_EPISODE_ABORTED)->q()(0, 0) == 0.0);

  std::vector<rl::sdk::Metric> metrics;
  first->training_metrics(metrics);
  REQUIRE(metrics.size() == 3);
  CHECK(std::string(metrics[1].name) == "mean_abs_return_error");
  CHECK(metrics[1].value == Approx((1.5 + 1.0) / 2));  // |G − Q| before each update
}
