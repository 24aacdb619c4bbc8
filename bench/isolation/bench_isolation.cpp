// Isolation's price: one round trip per ABI call. Measures
//   BM_RoundTrip/*        one greedy act call, in process vs isolated
//   BM_QLearningSteps/*   tabular Q-learning on a 16-cell corridor (act + observe per step)
//   BM_HostQLearning/*    the host runner on gridworld FrozenLake 4x4 with td's q_learning
//                         (bench_host_run.cpp): rlhost run vs rlhost run --isolate
// The Q-learning agent is tests/isolation's iso_good plugin (build the
// tests too). Targets (issue 6): median round trip <= 2 us, >= 300,000 steps/s.
#include <benchmark/benchmark.h>
#include <dlfcn.h>

#include <memory>
#include <rl/isolation/isolated_agent.hpp>
#include <string>

#include "driver.hpp"

namespace {

const std::string kPlugin = std::string(RL_TEST_PLUGIN_DIR) + "/libiso_good.so";

struct Params {
  rl_param_value_t items[3] = {};
  Params() {
    const char* names[] = {"alpha", "gamma", "epsilon"};
    const double values[] = {0.5, 0.9, 0.1};
    for (int i = 0; i < 3; ++i) {
      items[i].name = names[i];
      items[i].type = RL_PARAM_REAL;
      items[i].real = values[i];
    }
  }
  rl_params_t view() const { return {items, 3}; }
};

// An agent either loaded here or in a worker.
struct Subject {
  void* lib = nullptr;
  rl_agent_t* local = nullptr;
  std::unique_ptr<rl::isolation::IsolatedAgent> isolated;
  const rl_agent_t* agent = nullptr;

  Subject(bool isolate, const iso_test::Corridor& env) {
    Params p;
    const rl_params_t params = p.view();
    const rl_space_t obs = env.observation_space_c(), act = iso_test::Corridor::action_space_c();
    if (isolate) {
      rl::isolation::AgentSpec spec;
      spec.plugin_path = kPlugin;
      spec.agent_id = "q_learning";
      spec.params = params;
      spec.observation_space = obs;
      spec.action_space = act;
      spec.seed = 1;
      spec.worker_path = std::string(RL_BUILD_DIR) + "/bin/rlworker";
      isolated = rl::isolation::IsolatedAgent::spawn(spec);
      agent = isolated->agent();
    } else {
      lib = ::dlopen(kPlugin.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (lib == nullptr) return;
      const auto* entry =
          static_cast<const rl_plugin_entry_t*>(::dlsym(lib, RL_PLUGIN_ENTRY_SYMBOL));
      const auto* f =
          static_cast<const rl_plugin_factory_t*>(entry->get_factory(RL_PLUGIN_FACTORY_ID));
      rl_error_t err{};
      if (f->create_agent(f, "q_learning", &params, &obs, &act, nullptr, 1, &local, &err) ==
          RL_STATUS_OK)
        agent = local;
    }
  }
  ~Subject() {
    if (local != nullptr) local->destroy(local);
    if (lib != nullptr) ::dlclose(lib);
  }
};

void BM_RoundTrip(benchmark::State& state) {
  iso_test::Corridor env;
  Subject s(state.range(0) != 0, env);
  if (s.agent == nullptr) return state.SkipWithError("agent not created");
  rl_error_t err{};
  s.agent->begin_episode(s.agent, 0, &err);
  const double observation = 3;
  double action = 0;
  for (auto _ : state) {
    // One greedy act: the observation goes out, the action comes back.
    if (s.agent->act(s.agent, &observation, 1, 0, &action, 1, &err) != RL_STATUS_OK)
      return state.SkipWithError(err.message);
    benchmark::DoNotOptimize(action);
  }
}
BENCHMARK(BM_RoundTrip)
    ->Arg(0)
    ->Arg(1)
    ->ArgNames({"isolated"})
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_QLearningSteps(benchmark::State& state) {
  iso_test::Corridor env;
  env.length = 16;
  Subject s(state.range(0) != 0, env);
  if (s.agent == nullptr) return state.SkipWithError("agent not created");
  uint64_t steps = 0;
  for (auto _ : state) {
    const auto r = iso_test::run(s.agent, env, 1, 200, true);
    if (!r.ok) return state.SkipWithError(r.message.c_str());
    steps += r.steps;
  }
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
// Steps per wall-clock second (the worker runs beside this thread).
BENCHMARK(BM_QLearningSteps)
    ->Arg(0)
    ->Arg(1)
    ->ArgNames({"isolated"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
