// REINFORCE: learning (a bandit; CartPole with baseline over 5 seeds),
// determinism, checkpoints, parameter errors and the C ABI.
#include "reinforce.hpp"

#include <catch2/catch.hpp>
#include <string>
#include <support/checkpoint.hpp>
#include <support/play.hpp>
#include <support/plugins.hpp>

#include "bandit.hpp"
#include "cartpole.hpp"
#include "param_list.hpp"

using rl::pg::Reinforce;
using rl::pg::ReinforceConfig;

namespace {

// The CartPole setting of the learning test and of
// scenarios/policy_gradient/reinforce_baseline_cartpole.toml.
ReinforceConfig cartpole_config() {
  ReinforceConfig c = ReinforceConfig::schema.defaults();
  c.hidden = {64, 64};
  c.activation = rl::pg::Activation::tanh;
  c.baseline = true;
  c.lr = 0.004;
  c.baseline_lr = 0.02;
  c.gamma = 0.99;
  return c;
}

}  // namespace

TEST_CASE("reinforce: learns the better arm of a two-armed bandit") {
  // Budget: 150 one-step episodes, lr 0.01, seeds 1-3, with and without baseline.
  for (bool baseline : {false, true}) {
    for (uint64_t seed = 1; seed <= 3; ++seed) {
      ReinforceConfig c = ReinforceConfig::schema.defaults();
      c.hidden = {8};
      c.lr = 0.01;
      c.baseline = baseline;
      rl::test::TwoArmedBandit env;
      Reinforce agent(c, env.observation_space(), env.action_space(), seed);
      const auto first = rl::test::train(env, agent, seed, 150);
      double late = 0;
      for (size_t k = 100; k < 150; ++k) late += first[k].episode_return;
      INFO("baseline " << baseline << ", seed " << seed << ": arm 1 in " << late
                       << " of the last 50");
      REQUIRE(late >= 45);
      REQUIRE(rl::test::evaluate(env, agent, seed, 5) == 1.0);
    }
  }
}

TEST_CASE("reinforce with baseline balances CartPole: eval >= 450 for at least 4 of 5 seeds") {
  // Budget: 300 training episodes per seed (agent and run seeds 1-5, episodes
  // seeded as a run seeds them), then 10 greedy evaluation episodes;
  // CartPole-v1 truncates at 500 steps. Measured: at 200 episodes only seeds 2
  // and 4 reach 500 (1: 58, 3: 196, 5: 114), while the scenario
  // reinforce_baseline_cartpole.toml, whose agent seeds are derived, passes 4
  // of 5 at 200: 200 episodes is the edge of this budget. At 300, seed 3
  // ends at 256 and the others at 500.
  int passed = 0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    rl::cartpole::CartPole env;
    Reinforce agent(cartpole_config(), env.observation_space(), env.action_space(), seed);
    rl::test::train(env, agent, seed, 300);
    const double eval = rl::test::evaluate(env, agent, seed, 10);
    WARN("reinforce+baseline, CartPole, seed " << seed << ", 300 episodes: eval mean return "
                                               << eval);
    if (eval >= 450.0) ++passed;
  }
  REQUIRE(passed >= 4);
}

TEST_CASE("reinforce: same seed, same run") {
  auto run = [](uint64_t seed) {
    rl::cartpole::CartPole env;
    Reinforce agent(cartpole_config(), env.observation_space(), env.action_space(), seed);
    std::vector<double> returns;
    for (const auto& e : rl::test::train(env, agent, 9, 15)) returns.push_back(e.episode_return);
    return returns;
  };
  REQUIRE(run(3) == run(3));
  REQUIRE(run(3) != run(4));
}

TEST_CASE("reinforce: save, load and save again give the same bytes, the run continues exactly") {
  for (bool box : {false, true}) {
    ReinforceConfig c = cartpole_config();
    c.hidden = {16};
    rl::cartpole::CartPole env;
    const auto obs = env.observation_space();
    const auto act = box ? rl::sdk::Space::box(1, -1.0, 1.0) : env.action_space();
    Reinforce a(c, obs, act, 5);
    if (!box) rl::test::train(env, a, 1, 10);
    const std::string bytes = rl::test::save_bytes(a);
    Reinforce b(c, obs, act, 99);  // another seed: everything must come from the checkpoint
    rl::test::load_bytes(b, bytes);
    REQUIRE(rl::test::save_bytes(b) == bytes);
    if (!box) {
      const auto ra = rl::test::train(env, a, 2, 5);
      const auto rb = rl::test::train(env, b, 2, 5);
      for (size_t k = 0; k < ra.size(); ++k) REQUIRE(ra[k].episode_return == rb[k].episode_return);
      REQUIRE(rl::test::save_bytes(a) == rl::test::save_bytes(b));
    }
  }
}

TEST_CASE("reinforce: a checkpoint of other parameters is refused") {
  rl::cartpole::CartPole env;
  ReinforceConfig small = cartpole_config(), large = cartpole_config();
  small.hidden = {8};
  large.hidden = {16};
  Reinforce a(small, env.observation_space(), env.action_space(), 1);
  Reinforce b(large, env.observation_space(), env.action_space(), 1);
  REQUIRE_THROWS(rl::test::load_bytes(b, rl::test::save_bytes(a)));
}

TEST_CASE("reinforce: bad parameters are refused with the name, the value and what is allowed") {
  rl::cartpole::CartPole env;
  ReinforceConfig c = ReinforceConfig::schema.defaults();
  c.lr = 0.0;
  REQUIRE_THROWS_WITH(Reinforce(c, env.observation_space(), env.action_space(), 1),
                      Catch::Contains("'lr'") && Catch::Contains("> 0"));
  rl::test::ParamList p;
  p.ints("hidden", {64, 0})
      .string("activation", "tanh")
      .real("lr", 0.001)
      .real("baseline_lr", 0.01)
      .real("gamma", 0.99)
      .boolean("baseline", false)
      .real("entropy_coef", 0)
      .boolean("normalize_returns", false)
      .boolean("discount_gradient", false)
      .real("log_std_init", 0)
      .string("optimizer", "adam");
  const rl_params_t params = p.c();
  REQUIRE_THROWS_WITH(Reinforce(rl::sdk::Params(&params), env.observation_space(),
                                env.action_space(), rl::sdk::Host(nullptr), 1),
                      Catch::Contains("'hidden'") && Catch::Contains("0"));
  REQUIRE_THROWS_WITH(Reinforce(ReinforceConfig::schema.defaults(), rl::sdk::Space::discrete(4),
                                env.action_space(), 1),
                      Catch::Contains("observation"));
}

TEST_CASE("reinforce: through the C ABI") {
  const rl::test::Plugin lib("librl_reinforce.so", "reinforce");
  const rl_plugin_descriptor_t* d = &lib.descriptor();
  REQUIRE(d != nullptr);
  REQUIRE(d->kind == RL_PLUGIN_AGENT);
  std::vector<std::string> names;
  for (size_t i = 0; i < d->param_count; ++i) {
    names.push_back(d->params[i].name);
    REQUIRE(d->params[i].doc != nullptr);
    REQUIRE(d->params[i].default_value != nullptr);
  }
  for (const char* want :
       {"hidden", "lr", "baseline_lr", "gamma", "baseline", "entropy_coef", "normalize_returns"})
    REQUIRE(std::find(names.begin(), names.end(), want) != names.end());

  rl::test::ParamList p;
  p.ints("hidden", {16})
      .string("activation", "tanh")
      .real("lr", 0.001)
      .real("baseline_lr", 0.01)
      .real("gamma", 0.99)
      .boolean("baseline", true)
      .real("entropy_coef", 0)
      .boolean("normalize_returns", false)
      .boolean("discount_gradient", false)
      .real("log_std_init", 0)
      .string("optimizer", "adam");
  const rl_params_t params = p.c();
  rl::cartpole::CartPole env;
  const auto os = env.observation_space(), as = env.action_space();
  const rl_space_t osc = os.to_c(), asc = as.to_c();
  rl_agent_t* agent = nullptr;
  rl_error_t err{};
  REQUIRE(lib.factory()->create_agent(lib.factory(), "reinforce", &params, &osc, &asc, nullptr, 7,
                                      &agent, &err) == RL_STATUS_OK);
  double obs[4], next[4], action[1];
  env.reset(1, obs);
  REQUIRE(agent->begin_episode(agent, 1, &err) == RL_STATUS_OK);
  for (;;) {
    REQUIRE(agent->act(agent, obs, 4, 1, action, 1, &err) == RL_STATUS_OK);
    const auto r = env.step(action, next);
    const rl_transition_t t{action, 1, r.reward, next, 4, r.terminated, r.truncated, {}};
    REQUIRE(agent->observe(agent, &t, &err) == RL_STATUS_OK);
    std::copy(next, next + 4, obs);
    if (r.terminated || r.truncated) break;
  }
  REQUIRE(agent->end_episode(agent, RL_EPISODE_TERMINATED, &err) == RL_STATUS_OK);
  const auto* metrics =
      static_cast<const rl_agent_metrics_t*>(agent->get_extension(agent, RL_EXT_AGENT_METRICS));
  REQUIRE(metrics != nullptr);
  rl_metric_t m[8];
  size_t count = 0;
  REQUIRE(metrics->metrics(agent, m, 8, &count, &err) == RL_STATUS_OK);
  REQUIRE(std::string(m[0].name) == "policy_loss");
  REQUIRE(std::string(m[1].name) == "value_loss");
  REQUIRE(m[1].value > 0.0);  // the baseline was fitted once
  REQUIRE(agent->get_extension(agent, RL_EXT_AGENT_STATE) != nullptr);
  agent->destroy(agent);

  // An unknown optimizer name reaches the error slot, naming the parameter.
  rl::test::ParamList bad;
  bad.ints("hidden", {16})
      .string("activation", "tanh")
      .real("lr", 0.001)
      .real("baseline_lr", 0.01)
      .real("gamma", 0.99)
      .boolean("baseline", true)
      .real("entropy_coef", 0)
      .boolean("normalize_returns", false)
      .boolean("discount_gradient", false)
      .real("log_std_init", 0)
      .string("optimizer", "rmsprop");
  const rl_params_t bad_params = bad.c();
  REQUIRE(lib.factory()->create_agent(lib.factory(), "reinforce", &bad_params, &osc, &asc, nullptr,
                                      7, &agent, &err) == RL_STATUS_INVALID_ARGUMENT);
  REQUIRE(std::string(err.message).find("optimizer") != std::string::npos);
}
