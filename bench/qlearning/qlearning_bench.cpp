// Q-learning on FrozenLake 8x8, same algorithm and budget, four ways:
//   plugins             — the host's runner calling the gridworld and
//                         q_learning plugins through the C ABI (what `rlhost
//                         run` does), states and actions as integers
//                         (RL_EXT_ENV_DISCRETE, RL_EXT_AGENT_DISCRETE);
//   plugins_doubles     — the same through the double-valued calls;
//   monolithic          — one C++ loop over the same dynamics table,
//                         everything inlined, no plugin boundary;
//   monolithic_doubles  — that loop with the state, the action and the next
//                         state passed through memory as doubles, as the
//                         double-valued calls pass them: what the value
//                         representation alone costs;
//   plugins_streamed    — `plugins` writing episodes.csv as it goes, with the
//                         agent's training metrics read at every episode's
//                         end (RunOptions::stream_episodes, as rlhost run);
//   cli                 — `rlhost run SCENARIO --quiet --out DIR` itself, as a
//                         process: its CPU time less that of the same command
//                         with no training episodes.
// Reported: environment steps per second of training; the target ratios are
// plugins / monolithic and cli / monolithic.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <gridworld_env.hpp>
#include <nlohmann/json.hpp>
#include <rl/host/registry.hpp>
#include <rl/host/runner.hpp>
#include <rl/host/scenario.hpp>
#include <rl/host/seeds.hpp>
#include <rl/sdk.hpp>
#include <string>
#include <vector>

namespace {

const std::string kScenario =
    std::string(RL_SOURCE_DIR) + "/bench/scenarios/frozenlake8x8-q-learning.toml";

const std::string kOut = std::string(RL_BUILD_DIR) + "/bench_tmp/qlearning";

void BM_QLearningPlugins(benchmark::State& state, int how) {
  const rl::host::Scenario s = rl::host::load_scenario(kScenario);
  rl::host::Registry registry({RL_PLUGIN_DIR});
  rl::host::RunOptions options;
  options.discrete_calls = how != 1;
  options.stream_episodes = how == 2;
  options.checkpoint_dir = kOut + "-streamed";
  for (auto _ : state) {
    const rl::host::RunResult r = rl::host::run_scenario(s, registry, options);
    state.SetIterationTime(r.train.wall_seconds);
    state.counters["steps"] = static_cast<double>(r.train.steps);
    state.counters["steps_per_second"] = static_cast<double>(r.train.steps) / r.train.wall_seconds;
  }
}

// CPU seconds (user + system) of the children waited for so far.
double children_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return seconds(u.ru_utime) + seconds(u.ru_stime);
}

// CPU seconds of `command` run as a child process.
double cpu_of(const std::string& command) {
  const double before = children_cpu_seconds();
  const int status = std::system(command.c_str());
  // 0, or 1 for the empty run (its expectation of 20,000 episodes fails).
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) > 1) return -1;
  return children_cpu_seconds() - before;
}

// `rlhost run` as a process. Manual time: its training's CPU time, i.e. the
// process's CPU time less that of the same command with --check-only
// (start-up: loading and creating both plugins; a scenario that trains
// nothing is refused); counters: the wall time summary.json gives
// (train.wall_seconds) and the start-up CPU time.
void BM_QLearningCli(benchmark::State& state, int) {
  const std::string command = std::string(RL_HOST_EXE) + " run " + kScenario + " --quiet --out " +
                              kOut + "-cli > /dev/null";
  const std::string empty =
      std::string(RL_HOST_EXE) + " run " + kScenario + " --check-only --quiet > /dev/null";
  for (auto _ : state) {
    const double whole = cpu_of(command), start_up = cpu_of(empty);
    if (whole < 0 || start_up < 0) {
      state.SkipWithError("rlhost run failed");
      return;
    }
    std::ifstream in(kOut + "-cli/summary.json");
    const auto summary = nlohmann::json::parse(in);
    const double wall = summary["train"]["wall_seconds"].get<double>();
    const double steps = summary["train"]["steps"].get<double>();
    state.SetIterationTime(whole - start_up);
    state.counters["steps"] = steps;
    state.counters["steps_per_cpu_second"] = steps / (whole - start_up);
    state.counters["train_wall_ms"] = 1e3 * wall;
    state.counters["start_up_cpu_ms"] = 1e3 * start_up;
  }
}

// Passes `value` through memory as a double and back, as the double-valued
// ABI calls do (the compiler may not see through it).
uint32_t through_double(uint32_t value) {
  double d = value;
  asm volatile("" : "+m"(d));
  return static_cast<uint32_t>(d);
}

void BM_QLearningMonolithic(benchmark::State& state, bool doubles) {
  const rl::host::Scenario s = rl::host::load_scenario(kScenario);
  // The same FrozenLake 8x8 dynamics table the plugin uses.
  rl_string_t preset{"frozenlake8x8", 13};
  rl_param_value_t p{};
  p.name = "preset";
  p.type = RL_PARAM_STRING;
  p.string = preset;
  const rl_params_t params{&p, 1};
  rl::gridworld::GridWorld env{rl::sdk::Params(&params), rl::sdk::Host(nullptr)};
  double obs[1];
  env.reset(0, obs);
  const uint32_t start = env.position();
  const rl::gridworld::Dynamics& dynamics = env.dynamics();
  const uint32_t A = dynamics.actions();
  const double alpha = 0.1, gamma = 0.99, epsilon = 0.1;
  const int64_t episodes = s.train_episodes, max_steps = s.train_max_steps;

  for (auto _ : state) {
    std::vector<double> q(static_cast<size_t>(dynamics.states()) * A, 0.0);
    rl::sdk::Rng agent_rng(rl::host::derive(s.seed, "agent")), env_rng;
    const auto greedy = [&](uint32_t st) {
      const double* row = &q[st * A];
      return static_cast<uint32_t>(std::max_element(row, row + A) - row);
    };
    const auto begin = std::chrono::steady_clock::now();
    int64_t steps = 0;
    for (int64_t k = 0; k < episodes; ++k) {
      env_rng.reseed(rl::host::derive(s.seed, "train", static_cast<uint64_t>(k)));
      uint32_t st = start;
      for (int64_t t = 0; t < max_steps; ++t) {
        if (doubles) st = through_double(st);
        uint32_t a =
            agent_rng.uniform() < epsilon ? static_cast<uint32_t>(agent_rng.below(A)) : greedy(st);
        if (doubles) a = through_double(a);
        const auto& o = dynamics.sample(st, a, env_rng.uniform());
        const uint32_t next = doubles ? through_double(o.next) : o.next;
        ++steps;
        const double target = o.reward + (o.terminal ? 0.0 : gamma * q[next * A + greedy(next)]);
        q[st * A + a] += alpha * (target - q[st * A + a]);
        st = next;
        if (o.terminal) break;
      }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    benchmark::DoNotOptimize(q.data());
    state.SetIterationTime(seconds);
    state.counters["steps"] = static_cast<double>(steps);
    state.counters["steps_per_second"] = static_cast<double>(steps) / seconds;
  }
}

}  // namespace

#define RL_QLEARNING_BENCH(name, function, flag) \
  BENCHMARK_CAPTURE(function, name, flag)        \
      ->UseManualTime()                          \
      ->Iterations(1)                            \
      ->Repetitions(7)                           \
      ->ReportAggregatesOnly(true)               \
      ->Unit(benchmark::kMillisecond)
RL_QLEARNING_BENCH(plugins, BM_QLearningPlugins, 0);
RL_QLEARNING_BENCH(plugins_doubles, BM_QLearningPlugins, 1);
RL_QLEARNING_BENCH(plugins_streamed, BM_QLearningPlugins, 2);
RL_QLEARNING_BENCH(cli, BM_QLearningCli, 0);
RL_QLEARNING_BENCH(monolithic, BM_QLearningMonolithic, false);
RL_QLEARNING_BENCH(monolithic_doubles, BM_QLearningMonolithic, true);

BENCHMARK_MAIN();
