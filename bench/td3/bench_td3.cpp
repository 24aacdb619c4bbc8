// TD3 throughput on Pendulum-v1 (issue 5): a whole 20,000-step training run
// with one update per environment step (64-64, batch 100), and updates per
// second for 64-64/batch 100 and 256-256/batch 256. Single thread. The rates
// are per CPU second (the machine is shared; wall time is reported beside).
// RL_NN_KERNELS=generic|avx2|avx512 runs another kernel build (lib_nn).
//   taskset -c 1 bench_td3 --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <pendulum.hpp>
#include <td3.hpp>
#include <vector>

namespace {

// 20,000 environment steps (100 Pendulum episodes), 1,000 of them warm-up.
void BM_Td3PendulumRun(benchmark::State& state) {
  const int64_t steps = 20000;
  for (auto _ : state) {
    rl::pendulum::Pendulum env;
    rl::td3::Config config = rl::td3::Config::schema.defaults();  // hidden [64, 64], batch 100
    rl::td3::Td3 agent(config, env.observation_space(), env.action_space(), 1);
    std::vector<double> obs(3), next(3), action(1);
    int64_t done = 0;
    for (uint64_t episode = 0; done < steps; ++episode) {
      agent.begin_episode(true);
      env.reset(episode, obs);
      for (;;) {
        agent.act(obs, true, action);
        const auto r = env.step(action, next);
        agent.observe({action, r.reward, next, r.terminated, r.truncated});
        obs = next;
        if (++done >= steps || r.terminated || r.truncated) break;
      }
      agent.end_episode(RL_EPISODE_TRUNCATED);
    }
    benchmark::DoNotOptimize(agent.critic_loss());
  }
  state.counters["env_steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Td3PendulumRun)->Unit(benchmark::kSecond)->Iterations(1);

// Updates alone, from a buffer filled with 5,000 random Pendulum transitions.
void BM_Td3Update(benchmark::State& state) {
  rl::pendulum::Pendulum env;
  rl::td3::Config config = rl::td3::Config::schema.defaults();
  config.hidden = {static_cast<int>(state.range(0)), static_cast<int>(state.range(0))};
  config.batch_size = state.range(1);
  config.warmup_steps = 1 << 30;  // observe() only fills the buffer
  rl::td3::Td3 agent(config, env.observation_space(), env.action_space(), 1);
  std::vector<double> obs(3), next(3), action(1);
  env.reset(1, obs);
  for (int k = 0; k < 5000; ++k) {
    agent.act(obs, true, action);
    const auto r = env.step(action, next);
    agent.observe({action, r.reward, next, r.terminated, r.truncated});
    obs = next;
    if (r.truncated) env.reset(static_cast<uint64_t>(k), obs);
  }
  for (auto _ : state) agent.update();
  state.SetLabel(rl::nn::kernel_isa());
  state.counters["updates_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Td3Update)->Args({64, 100})->Args({256, 256})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
