// Both plugins through the C ABI, as the host sees them: dlopen, the entry
// symbol, the factory, descriptors with a shared vehicle schema, create with
// parameters, call order, errors as values, determinism, extensions, and a
// whole LQR episode driven through the function pointers.
#include <rl/plugin.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <rl/sdk/streams.hpp>
#include <string>
#include <support/plugins.hpp>
#include <vector>

#include "c_params.hpp"

namespace {

// The one plugin of a built library, loaded by the host's loader.
struct Library {
  rl::test::Plugin plugin;
  const rl_plugin_factory_t* factory;

  Library(const char* file, const char* id) : plugin(file, id), factory(plugin.factory()) {
    const rl::host::PluginLibrary& lib = *plugin.ref().library;
    REQUIRE(lib.abi_version().major == RL_ABI_VERSION_MAJOR);
    REQUIRE(factory->count(factory) == 1);
  }
  const rl_plugin_descriptor_t& descriptor() const { return plugin.descriptor(); }
};

}  // namespace

TEST_CASE("driving and lqr: descriptors share the vehicle schema") {
  const Library driving("librl_driving.so", "driving"), lqr("librl_lqr.so", "lqr");
  const auto& d = driving.descriptor();
  const auto& a = lqr.descriptor();
  REQUIRE(std::string(d.id) == "driving");
  REQUIRE(d.kind == RL_PLUGIN_ENVIRONMENT);
  REQUIRE(std::string(a.id) == "lqr");
  REQUIRE(a.kind == RL_PLUGIN_AGENT);
  // The first parameters of both are the vehicle's, with the same defaults.
  size_t shared = 0;
  while (shared < d.param_count && shared < a.param_count &&
         std::strcmp(d.params[shared].name, a.params[shared].name) == 0) {
    REQUIRE(std::string(d.params[shared].default_value) == a.params[shared].default_value);
    REQUIRE(d.params[shared].type == a.params[shared].type);
    ++shared;
  }
  REQUIRE(shared == 14);
  for (const auto* desc : {&d, &a})
    for (size_t i = 0; i < desc->param_count; ++i) {
      INFO(desc->params[i].name);
      REQUIRE(desc->params[i].doc != nullptr);
      REQUIRE(std::strlen(desc->params[i].doc) > 10);
    }
}

TEST_CASE("driving through the ABI: spaces, call order, bad input, determinism, PNG") {
  const Library lib("librl_driving.so", "driving");
  const auto handle = lib.plugin.env();
  const rl_env_t* env = handle.get();
  rl_error_t err{};
  rl_space_t obs_space{}, act_space{};
  REQUIRE(env->observation_space(env, &obs_space, &err) == RL_STATUS_OK);
  REQUIRE(env->action_space(env, &act_space, &err) == RL_STATUS_OK);
  REQUIRE(obs_space.kind == RL_SPACE_BOX);
  REQUIRE(obs_space.size == 5);
  REQUIRE(act_space.size == 2);
  REQUIRE(act_space.low[0] == -1.0);
  REQUIRE(act_space.high[1] == 1.0);

  double obs[5];
  rl_step_result_t r{};
  const double action[2] = {0.09, 0.0};
  REQUIRE(env->step(env, action, 2, obs, 5, &r, &err) == RL_STATUS_CALL_ORDER);
  REQUIRE(env->reset(env, 7, obs, 4, &err) == RL_STATUS_INVALID_ARGUMENT);
  REQUIRE(env->reset(env, 7, obs, 5, &err) == RL_STATUS_OK);
  const double outside[2] = {1.5, 0.0};
  REQUIRE(env->step(env, outside, 2, obs, 5, &r, &err) == RL_STATUS_INVALID_ARGUMENT);

  // Same seed, same episode, bit for bit.
  std::vector<double> first, second;
  for (auto* out : {&first, &second}) {
    REQUIRE(env->reset(env, 7, obs, 5, &err) == RL_STATUS_OK);
    for (int k = 0; k < 50; ++k) {
      REQUIRE(env->step(env, action, 2, obs, 5, &r, &err) == RL_STATUS_OK);
      out->insert(out->end(), obs, obs + 5);
      out->push_back(r.reward);
      if (r.terminated) break;
    }
  }
  REQUIRE(first == second);
  REQUIRE(first.size() >= 6 * 10);

  // Metrics: fixed names, success among them, too-small buffers reported.
  size_t count = 0;
  REQUIRE(env->episode_metrics(env, nullptr, 0, &count, &err) == RL_STATUS_BUFFER_TOO_SMALL);
  REQUIRE(count == 7);
  std::vector<rl_metric_t> metrics(count);
  REQUIRE(env->episode_metrics(env, metrics.data(), count, &count, &err) == RL_STATUS_OK);
  REQUIRE(std::string(metrics[5].name) == "success");

  const auto* png =
      static_cast<const rl_env_render_png_t*>(env->get_extension(env, RL_EXT_ENV_RENDER_PNG));
  REQUIRE(png != nullptr);
  std::string bytes;
  REQUIRE(png->render(env, rl::sdk::StringSink(bytes).stream(), &err) == RL_STATUS_OK);
  REQUIRE(bytes.compare(0, 4, "\x89PNG") == 0);
  REQUIRE(env->get_extension(env, RL_EXT_ENV_TABULAR_MODEL) == nullptr);
}

TEST_CASE("driving and lqr through the ABI: bad parameters are errors with a message") {
  const Library driving("librl_driving.so", "driving"), lqr("librl_lqr.so", "lqr");
  const auto env = driving.plugin.try_env(driving.plugin.params("initial_state = [0.0, 0.0]"));
  REQUIRE(env.status == RL_STATUS_INVALID_ARGUMENT);
  REQUIRE(env.message.find("initial_state") != std::string::npos);

  const double low[2] = {-1, -1}, high[2] = {1, 1};
  const double inf = INFINITY;
  const double olow[5] = {-inf, -inf, -inf, -inf, -inf}, ohigh[5] = {inf, inf, inf, inf, inf};
  rl_space_t obs{RL_SPACE_BOX, 1, 0, {5}, 5, olow, ohigh};
  rl_space_t act{RL_SPACE_BOX, 1, 0, {2}, 2, low, high};
  const auto agent = lqr.plugin.try_agent(obs, act, 1, lqr.plugin.params("r = [1.0]"));
  REQUIRE(agent.status == RL_STATUS_INVALID_ARGUMENT);
  REQUIRE(agent.message.find("'r' = [1]") != std::string::npos);
}

TEST_CASE("lqr drives the driving env through the ABI for 400 steps without leaving the lane") {
  const Library driving("librl_driving.so", "driving"), lqr("librl_lqr.so", "lqr");
  const auto env_handle = driving.plugin.env();
  const rl_env_t* env = env_handle.get();
  const auto agent_handle =
      lqr.plugin.agent(rl::test::observation_space(env), rl::test::action_space(env), 3);
  const rl_agent_t* agent = agent_handle.get();
  rl_error_t err{};
  double obs[5], action[2];
  rl_step_result_t r{};
  REQUIRE(agent->act(agent, obs, 5, 0, action, 2, &err) == RL_STATUS_CALL_ORDER);
  REQUIRE(env->reset(env, 12345, obs, 5, &err) == RL_STATUS_OK);
  REQUIRE(agent->begin_episode(agent, 0, &err) == RL_STATUS_OK);
  int steps = 0;
  for (; steps < 400; ++steps) {
    REQUIRE(agent->act(agent, obs, 5, 0, action, 2, &err) == RL_STATUS_OK);
    REQUIRE(env->step(env, action, 2, obs, 5, &r, &err) == RL_STATUS_OK);
    if (r.terminated) break;
  }
  REQUIRE(agent->end_episode(agent, RL_EPISODE_TIME_LIMIT, &err) == RL_STATUS_OK);
  REQUIRE(steps == 400);
  REQUIRE(std::abs(obs[0]) < 0.5);
}
