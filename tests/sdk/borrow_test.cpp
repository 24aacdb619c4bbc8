// rl::sdk::borrow_env / borrow_agent: an object the caller keeps, as a C
// instance that checks the call order as a created one does and leaves the
// object alive when destroyed.
#include <catch2/catch.hpp>
#include <rl/sdk.hpp>

namespace {

const rl_plugin_descriptor_t kEnv = {RL_ABI_VERSION_INIT,   "e", "E",     "0.0.0",
                                     RL_PLUGIN_ENVIRONMENT, "",  nullptr, 0};
const rl_plugin_descriptor_t kAgent = {RL_ABI_VERSION_INIT, "a", "A",     "0.0.0",
                                       RL_PLUGIN_AGENT,     "",  nullptr, 0};

struct Counter : rl::sdk::Env, rl::sdk::AnsiRender {
  int resets = 0;
  rl::sdk::Space observation_space() const override { return rl::sdk::Space::discrete(3); }
  rl::sdk::Space action_space() const override { return rl::sdk::Space::discrete(2); }
  void reset(uint64_t, std::span<double> obs) override {
    ++resets;
    obs[0] = 0;
  }
  rl::sdk::StepResult step(std::span<const double>, std::span<double> obs) override {
    obs[0] = 1;
    return {1.0, true, false};
  }
  std::string render_ansi() const override { return "x"; }
};

struct Always : rl::sdk::Agent {
  int episodes = 0;
  void act(std::span<const double>, bool, std::span<double> action) override { action[0] = 1; }
  void end_episode(rl_episode_end_t) override { ++episodes; }
};

}  // namespace

TEST_CASE(
    "sdk: a borrowed env is the caller's object, with the checks and extensions of a created one") {
  Counter env;
  rl_env_t* c = rl::sdk::borrow_env(&kEnv, env);
  REQUIRE(c->descriptor == &kEnv);
  rl_error_t err{};
  double obs = -1, action = 1;
  rl_step_result_t r{};
  CHECK(c->step(c, &action, 1, &obs, 1, &r, &err) == RL_STATUS_CALL_ORDER);  // before reset
  REQUIRE(c->reset(c, 7, &obs, 1, &err) == RL_STATUS_OK);
  CHECK(env.resets == 1);
  CHECK(c->get_extension(c, RL_EXT_ENV_RENDER_ANSI) != nullptr);
  c->destroy(c);
  CHECK(env.resets == 1);  // still alive: destroy left it
}

TEST_CASE("sdk: a borrowed agent is the caller's object") {
  Always agent;
  const auto space = rl::sdk::Space::discrete(2);
  rl_agent_t* c = rl::sdk::borrow_agent(&kAgent, agent, space, space);
  rl_error_t err{};
  const double obs = 0;
  double action = -1;
  CHECK(c->act(c, &obs, 1, 1, &action, 1, &err) == RL_STATUS_CALL_ORDER);  // outside an episode
  REQUIRE(c->begin_episode(c, 1, &err) == RL_STATUS_OK);
  REQUIRE(c->act(c, &obs, 1, 1, &action, 1, &err) == RL_STATUS_OK);
  CHECK(action == 1);
  REQUIRE(c->end_episode(c, RL_EPISODE_ABORTED, &err) == RL_STATUS_OK);
  c->destroy(c);
  CHECK(agent.episodes == 1);
}
