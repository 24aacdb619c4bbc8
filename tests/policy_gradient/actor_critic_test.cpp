// The one-step actor-critic: refused combinations, the TD target at
// terminal and truncated transitions, learning (stochastic-Q on a bandit and
// on a point mass, deterministic-Q on the point mass; stochastic-V on
// CartPole is scenarios/policy_gradient/actor_critic_v_cartpole.toml),
// checkpoints, determinism and the C ABI.
#include "actor_critic.hpp"

#include <catch2/catch.hpp>
#include <string>
#include <support/checkpoint.hpp>
#include <support/play.hpp>
#include <support/plugins.hpp>

#include "bandit.hpp"
#include "cartpole.hpp"
#include "param_list.hpp"
#include "point_mass.hpp"

using rl::pg::ActorCritic;
using rl::pg::ActorCriticConfig;
using rl::pg::Critic;
using rl::pg::Policy;
using rl::pg::Squash;
using rl::sdk::Space;

namespace {

// Deterministic-Q on the point mass.
ActorCriticConfig point_mass_config() {
  ActorCriticConfig c = ActorCriticConfig::schema.defaults();
  c.hidden = {32, 32};
  c.policy = Policy::deterministic;
  c.critic = Critic::Q;
  c.actor_lr = 3e-5;
  c.critic_lr = 1e-2;
  c.gamma = 0.95;
  c.exploration_noise = 0.5;
  return c;
}

rl::test::ParamList abi_params(const char* policy, const char* critic) {
  rl::test::ParamList p;
  p.ints("hidden", {16})
      .string("activation", "tanh")
      .real("actor_lr", 1e-3)
      .real("critic_lr", 5e-3)
      .real("gamma", 0.99)
      .string("policy", policy)
      .string("critic", critic)
      .real("exploration_noise", 0.1)
      .real("entropy_coef", 0)
      .boolean("discount_gradient", false)
      .real("log_std_init", 0)
      .string("optimizer", "adam")
      .integer("update_every", 1)
      .real("reward_scale", 1)
      .boolean("q_baseline", false)
      .string("squash", "clip")
      .real("td_clip", 0)
      .real("policy_init_scale", 1);
  return p;
}

}  // namespace

TEST_CASE("actor_critic: deterministic-V is refused, saying it needs the model's ds'/da") {
  ActorCriticConfig c = ActorCriticConfig::schema.defaults();
  c.policy = Policy::deterministic;
  c.critic = Critic::V;
  REQUIRE_THROWS_WITH(ActorCritic(c, Space::box(1, -2, 2), Space::box(1, -1, 1), 1),
                      Catch::Contains("ds'/da") && Catch::Contains("critic = \"Q\""));
}

TEST_CASE("actor_critic: a deterministic policy needs box actions") {
  ActorCriticConfig c = ActorCriticConfig::schema.defaults();
  c.policy = Policy::deterministic;
  c.critic = Critic::Q;
  REQUIRE_THROWS_WITH(ActorCritic(c, Space::box(4, -5, 5), Space::discrete(2), 1),
                      Catch::Contains("box action space") && Catch::Contains("n = 2"));
  REQUIRE_THROWS_WITH(ActorCritic(c, Space::box(1, -2, 2), Space::box(1, -INFINITY, INFINITY), 1),
                      Catch::Contains("unbounded"));
}

TEST_CASE("actor_critic: update_every > 1 is offered for stochastic policies only") {
  ActorCriticConfig c = ActorCriticConfig::schema.defaults();
  c.policy = Policy::deterministic;
  c.critic = Critic::Q;
  c.update_every = 4;
  REQUIRE_THROWS_WITH(ActorCritic(c, Space::box(4, -5, 5), Space::discrete(2), 1),
                      Catch::Contains("'update_every'") && Catch::Contains("4"));
}

// value_loss after a one-transition episode is ½ δ², δ from the critic before its step.
static double one_transition_value_loss(ActorCritic& agent, const std::vector<double>& s,
                                        const std::vector<double>& s_next, double r,
                                        bool terminated) {
  std::vector<double> a(1);
  agent.begin_episode(true);
  agent.act(s, true, a);
  agent.observe({a, r, s_next, terminated, !terminated});
  agent.end_episode(terminated ? RL_EPISODE_TERMINATED : RL_EPISODE_TRUNCATED);
  std::vector<rl::sdk::Metric> m;
  agent.training_metrics(m);
  REQUIRE(std::string(m[1].name) == "value_loss");
  return m[1].value;
}

TEST_CASE("actor_critic: no bootstrap after a terminal state, bootstrap after a truncation") {
  const std::vector<double> s = {0.1, 0.2}, s_next = {0.4, -0.3};
  const double r = 0.7, gamma = 0.9;
  ActorCriticConfig c = ActorCriticConfig::schema.defaults();
  c.hidden = {8};
  c.gamma = gamma;
  for (bool terminated : {true, false}) {
    // Critic V: δ = r + γ v̂(S') − v̂(S), without the γ v̂(S') term at a terminal S'.
    ActorCritic agent(c, Space::box(2, -5, 5), Space::discrete(2), 3);
    const double v = agent.critic_value(s), v_next = agent.critic_value(s_next);
    REQUIRE(std::abs(v_next) > 1e-3);  // the two cases differ measurably
    const double delta = r + (terminated ? 0.0 : gamma * v_next) - v;
    REQUIRE(one_transition_value_loss(agent, s, s_next, r, terminated) ==
            Approx(0.5 * delta * delta).epsilon(1e-12));
  }
  // Critic Q at a terminal S': δ = r − q̂(S, A) whatever A was.
  c.critic = Critic::Q;
  ActorCritic agent(c, Space::box(2, -5, 5), Space::discrete(2), 3);
  const double q0 = agent.critic_value(s, std::vector<double>{0.0});
  const double q1 = agent.critic_value(s, std::vector<double>{1.0});
  const double loss = one_transition_value_loss(agent, s, s_next, r, true);
  const bool matches = std::abs(loss - 0.5 * (r - q0) * (r - q0)) < 1e-12 ||
                       std::abs(loss - 0.5 * (r - q1) * (r - q1)) < 1e-12;
  REQUIRE(matches);
}

TEST_CASE("actor_critic deterministic-Q steers the point mass to the origin", "[learning]") {
  // Budget: 300 episodes of 30 steps, seeds 1-3. Doing nothing returns about
  // −10; the best policy about −1. Required: better than −5 for 2 of 3 seeds.
  int passed = 0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    rl::test::PointMass env;
    ActorCritic agent(point_mass_config(), env.observation_space(), env.action_space(), seed);
    rl::test::train(env, agent, seed, 300);
    const double eval = rl::test::evaluate(env, agent, seed, 20);
    WARN("actor_critic deterministic-Q, point mass, seed " << seed << ": eval " << eval);
    if (eval > -5.0) ++passed;
  }
  REQUIRE(passed >= 2);
}

TEST_CASE("actor_critic stochastic-Q learns the better arm of a two-armed bandit", "[learning]") {
  // Budget: 300 one-step episodes, seeds 1-3. The actor follows q(S, A) grad ln pi(A|S);
  // a wrong sign or a critic that does not learn leaves pi(arm 1) at 0.5 or below.
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    ActorCriticConfig c = ActorCriticConfig::schema.defaults();
    c.hidden = {8};
    c.critic = Critic::Q;
    c.actor_lr = 0.01;
    c.critic_lr = 0.01;
    rl::test::TwoArmedBandit env;
    ActorCritic agent(c, env.observation_space(), env.action_space(), seed);
    const auto run = rl::test::train(env, agent, seed, 300);
    double late = 0;
    for (size_t k = 250; k < 300; ++k) late += run[k].episode_return;
    INFO("seed " << seed << ": arm 1 in " << late << " of the last 50");
    REQUIRE(late >= 45);
    REQUIRE(rl::test::evaluate(env, agent, seed, 5) == 1.0);
  }
}

TEST_CASE("actor_critic stochastic-Q with a Gaussian policy steers the point mass", "[learning]") {
  // Budget: 600 episodes of 30 steps, seeds 1-8. Doing nothing returns about
  // -10, the best policy about -1. Observed: 5 of 8 seeds better than -2; the
  // others drive the mean mu(s) out of the box, where every sample is clipped
  // to the same action, q(S, A) stops depending on it and the gradient
  // q(S, A) grad ln pi averages to zero (the Q weight has no baseline; with
  // q_baseline and tanh squashing: actor_critic_options_test.cpp).
  // Required: better than -5 for 4 of 8 seeds.
  int passed = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    ActorCriticConfig c = ActorCriticConfig::schema.defaults();
    c.hidden = {32, 32};
    c.critic = Critic::Q;
    c.actor_lr = 3e-4;
    c.critic_lr = 3e-3;
    c.gamma = 0.9;
    c.log_std_init = -1.0;
    rl::test::PointMass env;
    ActorCritic agent(c, env.observation_space(), env.action_space(), seed);
    rl::test::train(env, agent, seed, 600);
    const double eval = rl::test::evaluate(env, agent, seed, 20);
    WARN("actor_critic stochastic-Q, point mass, seed " << seed << ": eval " << eval);
    if (eval > -5.0) ++passed;
  }
  REQUIRE(passed >= 4);
}

namespace {

struct Variant {
  Policy policy;
  Critic critic;
  bool box;
  int64_t update_every = 1;
  bool driving_options = false;  // the options of the driving scenarios
};
constexpr Policy kStochastic = Policy::stochastic, kDeterministic = Policy::deterministic;
constexpr Variant kVariants[] = {
    {kStochastic, Critic::V, false},         {kStochastic, Critic::Q, false},
    {kStochastic, Critic::V, true},          {kStochastic, Critic::Q, true},
    {kDeterministic, Critic::Q, true},       {kStochastic, Critic::V, false, 4},
    {kStochastic, Critic::Q, true, 4, true}, {kDeterministic, Critic::Q, true, 1, true}};

// "stochastic-V (box), update_every 1", for the messages.
std::string variant_name(const Variant& k) {
  return std::string(rl::pg::kPolicies[static_cast<int>(k.policy)]) + "-" +
         rl::pg::kCritics[static_cast<int>(k.critic)] + (k.box ? " (box)" : " (discrete)") +
         ", update_every " + std::to_string(k.update_every) +
         (k.driving_options ? ", driving options" : "");
}

ActorCriticConfig small_config(const Variant& k) {
  ActorCriticConfig c = ActorCriticConfig::schema.defaults();
  c.hidden = {16};
  c.policy = k.policy;
  c.critic = k.critic;
  c.update_every = k.update_every;
  if (k.driving_options) {
    c.reward_scale = 0.1;
    c.td_clip = 1.0;
    c.squash = Squash::tanh;
    c.q_baseline = true;
    c.policy_init_scale = 0.01;
  }
  return c;
}

}  // namespace

// Determinism: same seed, same bits, and a resumed run continues bit for bit
// (with every kernel build of rl::nn; tests/nn checks the kernels at every
// buffer alignment).
TEST_CASE("actor_critic: same seed, same returns, save-load-save gives the same bytes",
          "[determinism]") {
  for (const Variant& k : kVariants) {
    INFO(variant_name(k));
    const ActorCriticConfig c = small_config(k);
    rl::cartpole::CartPole cartpole;
    rl::test::PointMass point;
    rl::sdk::Env& env = k.box ? static_cast<rl::sdk::Env&>(point) : cartpole;
    const auto os = env.observation_space(), as = env.action_space();
    ActorCritic a(c, os, as, 11), b(c, os, as, 11);
    const auto ra = rl::test::train(env, a, 4, 8);
    const auto rb = rl::test::train(env, b, 4, 8);
    for (size_t e = 0; e < ra.size(); ++e) REQUIRE(ra[e].episode_return == rb[e].episode_return);
    const std::string bytes = rl::test::save_bytes(a);
    ActorCritic fresh(c, os, as, 12);  // another seed: everything must come from the checkpoint
    rl::test::load_bytes(fresh, bytes);
    REQUIRE(rl::test::save_bytes(fresh) == bytes);
    const auto rc = rl::test::train(env, a, 5, 4);
    const auto rd = rl::test::train(env, fresh, 5, 4);
    for (size_t e = 0; e < rc.size(); ++e) REQUIRE(rc[e].episode_return == rd[e].episode_return);
  }
}

// Saved after 8 episodes, loaded into an instance of another seed: both
// continue with the same 4 episodes and end with the same bytes.
TEST_CASE("actor_critic: a run resumed from a checkpoint continues bit for bit", "[determinism]") {
  for (const Variant& k : kVariants) {
    INFO(variant_name(k));
    const ActorCriticConfig c = small_config(k);
    rl::cartpole::CartPole cartpole;
    rl::test::PointMass point;
    rl::sdk::Env& env = k.box ? static_cast<rl::sdk::Env&>(point) : cartpole;
    const auto os = env.observation_space(), as = env.action_space();
    ActorCritic a(c, os, as, 11);
    rl::test::train(env, a, 4, 8);
    ActorCritic fresh(c, os, as, 12);
    rl::test::load_bytes(fresh, rl::test::save_bytes(a));
    rl::test::train(env, a, 5, 4);
    rl::test::train(env, fresh, 5, 4);
    REQUIRE(rl::test::save_bytes(a) == rl::test::save_bytes(fresh));
  }
}

TEST_CASE("actor_critic: through the C ABI, including the refusal") {
  const rl::test::Plugin lib("librl_actor_critic.so", "actor_critic");
  const rl_plugin_descriptor_t* d = &lib.descriptor();
  REQUIRE(d != nullptr);
  const Space obs = Space::box(1, -2, 2), act = Space::box(1, -1, 1);
  const rl_space_t osc = obs.to_c(), asc = act.to_c();
  rl_agent_t* agent = nullptr;
  rl_error_t err{};
  auto refused = abi_params("deterministic", "V");
  const rl_params_t refused_c = refused.c();
  REQUIRE(lib.factory()->create_agent(lib.factory(), "actor_critic", &refused_c, &osc, &asc,
                                      nullptr, 1, &agent, &err) == RL_STATUS_INVALID_ARGUMENT);
  REQUIRE(std::string(err.message).find("ds'/da") != std::string::npos);

  auto ok = abi_params("deterministic", "Q");
  const rl_params_t ok_c = ok.c();
  REQUIRE(lib.factory()->create_agent(lib.factory(), "actor_critic", &ok_c, &osc, &asc, nullptr, 1,
                                      &agent, &err) == RL_STATUS_OK);
  rl::test::PointMass env;
  double o[1], next[1], a[1];
  env.reset(3, o);
  REQUIRE(agent->begin_episode(agent, 1, &err) == RL_STATUS_OK);
  for (int t = 0; t < 5; ++t) {
    REQUIRE(agent->act(agent, o, 1, 1, a, 1, &err) == RL_STATUS_OK);
    REQUIRE(a[0] >= -1.0);
    REQUIRE(a[0] <= 1.0);
    const auto r = env.step(a, next);
    const rl_transition_t tr{a, 1, r.reward, next, 1, 0, 0, {}};
    REQUIRE(agent->observe(agent, &tr, &err) == RL_STATUS_OK);
    o[0] = next[0];
  }
  REQUIRE(agent->end_episode(agent, RL_EPISODE_TIME_LIMIT, &err) == RL_STATUS_OK);
  const auto* metrics =
      static_cast<const rl_agent_metrics_t*>(agent->get_extension(agent, RL_EXT_AGENT_METRICS));
  REQUIRE(metrics != nullptr);
  size_t count = 0;
  REQUIRE(metrics->metrics(agent, nullptr, 0, &count, &err) == RL_STATUS_BUFFER_TOO_SMALL);
  REQUIRE(count == 5);
  REQUIRE(agent->get_extension(agent, RL_EXT_AGENT_STATE) != nullptr);
  agent->destroy(agent);
}
