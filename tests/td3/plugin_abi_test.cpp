// The two plugins through the C ABI, loaded and created as the host does,
// with the schema's defaults: one episode through the host's episode loop.
#include <catch2/catch.hpp>
#include <string>
#include <support/episodes.hpp>

TEST_CASE("pendulum and td3 plugins: created through the factory, run one episode") {
  const rl::test::Plugin pendulum("librl_pendulum.so", "pendulum");
  const rl::test::Plugin td3("librl_td3.so", "td3");
  REQUIRE(pendulum.factory()->count(pendulum.factory()) == 1);
  REQUIRE(td3.factory()->count(td3.factory()) == 1);

  rl::test::Session s(pendulum, "", td3, "", 7);
  const rl_env_t* env = s.env();
  const rl_agent_t* agent = s.agent();
  const rl_space_t obs_space = rl::test::observation_space(env);
  const rl_space_t act_space = rl::test::action_space(env);
  CHECK(obs_space.size == 3);
  CHECK(act_space.high[0] == 2.0);
  CHECK(agent->get_extension(agent, RL_EXT_AGENT_STATE) != nullptr);
  CHECK(agent->get_extension(agent, RL_EXT_AGENT_METRICS) != nullptr);
  CHECK(env->get_extension(env, RL_EXT_ENV_STATE) != nullptr);

  // Pendulum truncates itself at 200 steps, well inside the host's limit.
  const rl::test::EpisodeRecord e = s.episodes().run(true, 0, 1000);
  CHECK(e.steps == 200);
  CHECK(e.metrics.size() == 1);
  CHECK(s.episodes().metric("success") == 0);

  // A discrete action space is refused with a message, not a crash.
  rl_space_t discrete{};
  discrete.kind = RL_SPACE_DISCRETE;
  discrete.n = 3;
  discrete.size = 1;
  const auto refused = td3.try_agent(obs_space, discrete, 7, td3.params());
  CHECK(refused.status == RL_STATUS_INVALID_ARGUMENT);
  CHECK(refused.message.find("discrete") != std::string::npos);
}
