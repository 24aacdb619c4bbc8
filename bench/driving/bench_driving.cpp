// Steps per second of the `driving` environment through the C ABI: dlopen the
// plugin, look up rl_plugin_entry, create the environment from its schema's
// defaults (disturbances on), then time reset/step through the function
// pointers. Target (issue 4): >= 1,000,000 steps/s on one core.
//
//   build-driving/bin/bench_driving [--benchmark_min_time=2]
#include <benchmark/benchmark.h>
#include <dlfcn.h>
#include <rl/plugin.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "c_params.hpp"

namespace {

struct Plugin {
  void* handle = nullptr;
  const rl_plugin_factory_t* factory = nullptr;
  const rl_plugin_descriptor_t* descriptor = nullptr;

  Plugin() {
    const std::string path = std::string(RL_PLUGIN_DIR) + "/librl_driving.so";
    handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) fail(dlerror());
    const auto* entry =
        static_cast<const rl_plugin_entry_t*>(dlsym(handle, RL_PLUGIN_ENTRY_SYMBOL));
    if (entry == nullptr) fail("no rl_plugin_entry");
    factory = static_cast<const rl_plugin_factory_t*>(entry->get_factory(RL_PLUGIN_FACTORY_ID));
    descriptor = factory->descriptor(factory, 0);
  }
  ~Plugin() { dlclose(handle); }

  rl_env_t* create(rl::test::CParams& params) const {
    rl_env_t* env = nullptr;
    rl_error_t err{};
    if (factory->create_env(factory, "driving", params.get(), nullptr, &env, &err) != RL_STATUS_OK)
      fail(err.message);
    return env;
  }
  [[noreturn]] static void fail(const char* message) {
    std::fprintf(stderr, "bench_driving: %s\n", message);
    std::exit(1);
  }
};

const Plugin& plugin() {
  static const Plugin p;
  return p;
}

// Steps with a fixed near-steady-state action; resets when an episode ends or
// after 400 steps (the scenario's episode length), as a runner would.
void run_steps(benchmark::State& state, rl::test::CParams& params) {
  rl_env_t* env = plugin().create(params);
  double obs[5];
  const double action[2] = {0.0889, 0.0075};
  rl_step_result_t result{};
  rl_error_t err{};
  uint64_t seed = 1;
  int in_episode = 0;
  env->reset(env, seed, obs, 5, &err);
  for (auto _ : state) {
    if (env->step(env, action, 2, obs, 5, &result, &err) != RL_STATUS_OK) Plugin::fail(err.message);
    benchmark::DoNotOptimize(obs);
    if (result.terminated || ++in_episode == 400) {
      env->reset(env, ++seed, obs, 5, &err);
      in_episode = 0;
    }
  }
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  env->destroy(env);
}

void BM_DrivingStep(benchmark::State& state) {
  rl::test::CParams params(*plugin().descriptor);
  run_steps(state, params);
}
BENCHMARK(BM_DrivingStep);

void BM_DrivingStepNoDisturbance(benchmark::State& state) {
  rl::test::CParams params(*plugin().descriptor);
  params.set_real("ramp_std", 0.0).set_real("accel_noise_std", 0.0);
  run_steps(state, params);
}
BENCHMARK(BM_DrivingStepNoDisturbance);

void BM_DrivingReset(benchmark::State& state) {
  rl::test::CParams params(*plugin().descriptor);
  rl_env_t* env = plugin().create(params);
  double obs[5];
  rl_error_t err{};
  uint64_t seed = 0;
  for (auto _ : state) {
    env->reset(env, ++seed, obs, 5, &err);
    benchmark::DoNotOptimize(obs);
  }
  state.counters["resets/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  env->destroy(env);
}
BENCHMARK(BM_DrivingReset);

}  // namespace

BENCHMARK_MAIN();
