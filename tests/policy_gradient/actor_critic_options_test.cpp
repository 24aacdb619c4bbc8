// The actor-critic's options for the driving task: tanh squashing of the
// Gaussian, the reward scale, the TD-error clip, the small initial policy, and
// the stochastic-Q baseline on the point mass.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <support/play.hpp>
#include <vector>

#include "actor_critic.hpp"
#include "point_mass.hpp"

using rl::pg::ActorCritic;
using rl::pg::ActorCriticConfig;
using rl::pg::Critic;
using rl::pg::Policy;
using rl::pg::Squash;
using rl::sdk::Space;

namespace {

// value_loss of a one-transition episode (critic V, truncated): ½ δ², δ as the critic used it.
double value_loss_after(ActorCritic& agent, const std::vector<double>& s,
                        const std::vector<double>& s_next, double r) {
  std::vector<double> a(1);
  agent.begin_episode(true);
  agent.act(s, true, a);
  agent.observe({a, r, s_next, false, true});
  agent.end_episode(RL_EPISODE_TRUNCATED);
  std::vector<rl::sdk::Metric> m;
  agent.training_metrics(m);
  REQUIRE(std::string(m[1].name) == "value_loss");
  return m[1].value;
}

// Explored actions of a wide Gaussian (σ = e) at one state: how many are exactly ±1.
int boundary_actions(Squash squash) {
  ActorCriticConfig c = ActorCriticConfig::schema.defaults();
  c.hidden = {8};
  c.log_std_init = 1.0;
  c.squash = squash;
  ActorCritic agent(c, Space::box(1, -2, 2), Space::box(1, -1, 1), 5);
  std::vector<double> s{0.3}, a(1);
  int at_edge = 0;
  agent.begin_episode(false);
  for (int k = 0; k < 200; ++k) {
    agent.act(s, true, a);
    REQUIRE(a[0] >= -1.0);
    REQUIRE(a[0] <= 1.0);
    if (std::abs(a[0]) == 1.0) ++at_edge;
  }
  agent.end_episode(RL_EPISODE_TRUNCATED);
  return at_edge;
}

}  // namespace

TEST_CASE(
    "actor_critic: squash = tanh keeps every sample inside the box, clip piles them on its edges") {
  // P(|u| > 1) for u ~ N(μ, e²) is above 0.7: clipping puts most samples on ±1, tanh none.
  REQUIRE(boundary_actions(Squash::clip) > 100);
  REQUIRE(boundary_actions(Squash::tanh) == 0);
}

TEST_CASE("actor_critic: the critic learns from reward_scale * R, and td_clip bounds delta") {
  const std::vector<double> s = {0.1, 0.2}, s_next = {0.4, -0.3};
  ActorCriticConfig c = ActorCriticConfig::schema.defaults();
  c.hidden = {8};
  c.gamma = 0.9;
  ActorCritic probe(c, Space::box(2, -5, 5), Space::discrete(2), 3);
  const double v = probe.critic_value(s), v_next = probe.critic_value(s_next);
  // δ = c R + γ v̂(S') − v̂(S)
  c.reward_scale = 0.25;
  ActorCritic scaled(c, Space::box(2, -5, 5), Space::discrete(2), 3);
  const double delta = 0.25 * 2.0 + 0.9 * v_next - v;
  REQUIRE(value_loss_after(scaled, s, s_next, 2.0) == Approx(0.5 * delta * delta).epsilon(1e-12));
  // δ of about 50, clipped to 1.5: ½ 1.5².
  c.td_clip = 1.5;
  ActorCritic clipped(c, Space::box(2, -5, 5), Space::discrete(2), 3);
  REQUIRE(value_loss_after(clipped, s, s_next, 200.0) == Approx(0.5 * 1.5 * 1.5).epsilon(1e-12));
  // and a δ inside the clip is left as it is
  ActorCritic inside(c, Space::box(2, -5, 5), Space::discrete(2), 3);
  REQUIRE(value_loss_after(inside, s, s_next, 2.0) == Approx(0.5 * delta * delta).epsilon(1e-12));
}

TEST_CASE(
    "actor_critic: policy_init_scale starts from a policy that is nearly the same everywhere") {
  for (Policy policy : {Policy::stochastic, Policy::deterministic}) {
    INFO(rl::pg::kPolicies[static_cast<int>(policy)]);
    ActorCriticConfig c = ActorCriticConfig::schema.defaults();
    c.policy = policy;
    c.critic = Critic::Q;
    auto spread = [&](double scale) {
      c.policy_init_scale = scale;
      ActorCritic agent(c, Space::box(2, -5, 5), Space::box(1, -1, 1), 9);
      std::vector<double> a0(1), a1(1);
      agent.begin_episode(false);
      agent.act(std::vector<double>{-0.5, 0.2}, false, a0);
      agent.act(std::vector<double>{0.5, -0.2}, false, a1);
      agent.end_episode(RL_EPISODE_TRUNCATED);
      return std::abs(a0[0] - a1[0]);
    };
    const double wide = spread(1.0), narrow = spread(1e-3);
    INFO("wide " << wide << ", narrow " << narrow);
    REQUIRE(wide > 0.05);
    REQUIRE(wide < 1.9);  // not clipped or saturated
    REQUIRE(narrow < 0.01 * wide);
  }
}

TEST_CASE("actor_critic stochastic-Q with the baseline and tanh squashing steers the point mass",
          "[learning]") {
  // The task, budget (600 episodes of 30 steps) and seeds 1-8 of the
  // unbaselined test in actor_critic_test.cpp, with the weight
  // q(S, A) - q(S, greedy action) and tanh squashing. That weight is about
  // grad_a q (A - greedy action): the actor then follows the critic's slope in
  // a, as DPG does, and needs to be slower than the critic (actor_lr 3e-5
  // against 3e-3; with 3e-4 five of eight seeds follow an early wrong slope
  // into the wall and stay there, eval about -70). Observed: every seed
  // between -1.02 and -0.56 (the best policy returns about -1 on average,
  // doing nothing -10). Required: better than -1.5 for 7 of 8 seeds.
  int passed = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    ActorCriticConfig c = ActorCriticConfig::schema.defaults();
    c.hidden = {32, 32};
    c.critic = Critic::Q;
    c.actor_lr = 3e-5;
    c.critic_lr = 3e-3;
    c.gamma = 0.9;
    c.log_std_init = -1.0;
    c.q_baseline = true;
    c.squash = Squash::tanh;
    rl::test::PointMass env;
    ActorCritic agent(c, env.observation_space(), env.action_space(), seed);
    rl::test::train(env, agent, seed, 600);
    const double eval = rl::test::evaluate(env, agent, seed, 20);
    WARN("actor_critic stochastic-Q with baseline, point mass, seed " << seed << ": eval " << eval);
    if (eval > -1.5) ++passed;
  }
  REQUIRE(passed >= 7);
}
