// Throws simulated to rest per second, per backend, for a draw on an empty
// sheet and a take-out among 8 stones (benchmarks), and first the
// rest-position error of the fast integrator against the 1 ms fixed-step
// reference, next to the reference's own change when its step is cut to
// 0.25 ms (printed table).
//
//   bench_curling [--benchmark_filter=draw]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "curling_env.hpp"

using namespace rl::curling;

namespace {

// 8 stones in and in front of the house, [x, y, team] rows; the take-out aims
// at (0.05, 0.2).
rl::sdk::RealMatrix eight_stones() {
  return {{0.05, 0.2, 1, -0.6, 0.9,  1, 0.7, -0.5, 0, -0.3, 2.6,  1,
           0.4,  3.8, 0, -1.1, -0.3, 0, 1.2, 1.4,  1, 0.0,  -1.3, 0},
          3};
}

CurlingConfig config(Backend backend, bool takeout, bool fixed_step) {
  CurlingConfig c = CurlingConfig::schema.defaults();
  c.backend = backend;
  c.integrator = fixed_step ? Integrator::fixed_step : Integrator::fast;
  if (takeout) c.layout = eight_stones();
  return c;  // default noise: every seed throws a slightly different stone
}

// Draw: 2.0888 m/s with a little spin; take-out: 3 m/s at the front stone.
std::array<double, 3> action(bool takeout) {
  if (takeout) return {(3.0 - 1.5) / 2.5 * 2 - 1, 0.05 / 28.1 / 0.06, 0.3};
  return {(2.0888 - 1.5) / 2.5 * 2 - 1, 0.0, 0.0};
}

// Largest and median rest-position distance between two integrations of the
// same 20 noisy throws (seeds 0-19), over every stone in play in both.
struct Spread {
  double median, max;
  int in_play_mismatches;
};

Spread spread(Backend backend, bool takeout, bool fixed_a, double dt_a, bool fixed_b, double dt_b) {
  CurlingConfig ca = config(backend, takeout, fixed_a), cb = config(backend, takeout, fixed_b);
  PhysicsConfig pa = ca.physics(), pb = cb.physics();
  pa.dt = dt_a;
  pb.dt = dt_b;
  CurlingEnv a(ca, pa), b(cb, pb);
  std::array<double, 60> obs{};
  const auto act = action(takeout);
  std::vector<double> worst;
  int mismatches = 0;
  for (int seed = 0; seed < 20; ++seed) {
    a.reset(seed, obs);
    a.step(act, obs);
    b.reset(seed, obs);
    b.step(act, obs);
    const auto& p = a.physics().stones();
    const auto& q = b.physics().stones();
    double w = 0.0;
    for (size_t i = 0; i < p.size(); ++i) {
      if (p[i].in_play != q[i].in_play) ++mismatches;
      if (p[i].in_play && q[i].in_play)
        w = std::max(w, std::hypot(p[i].x - q[i].x, p[i].y - q[i].y));
    }
    worst.push_back(w);
  }
  std::sort(worst.begin(), worst.end());
  return {(worst[9] + worst[10]) / 2, worst.back(), mismatches};
}

void print_errors() {
  std::printf("rest-position error over 20 noisy throws (median / max, m; in-play mismatches)\n");
  for (Backend backend : {Backend::box2d, Backend::ode})
    for (bool takeout : {false, true}) {
      const Spread fast = spread(backend, takeout, false, 1e-3, true, 1e-3);
      const Spread ref = spread(backend, takeout, true, 1e-3, true, 2.5e-4);
      std::printf(
          "  %-5s %-9s fast vs 1 ms: %.4f / %.4f (%d)   1 ms vs 0.25 ms: %.4f / %.4f (%d)\n",
          backend == Backend::ode ? "ode" : "box2d", takeout ? "takeout8" : "draw", fast.median,
          fast.max, fast.in_play_mismatches, ref.median, ref.max, ref.in_play_mismatches);
    }
  std::fflush(stdout);
}

void throws(benchmark::State& state, Backend backend, bool takeout, bool fixed_step) {
  CurlingEnv env(config(backend, takeout, fixed_step));
  std::array<double, 60> obs{};
  const auto a = action(takeout);
  uint64_t seed = 0;
  size_t engine_steps = 0;
  for (auto _ : state) {
    env.reset(seed++, obs);
    env.step(a, obs);
    engine_steps += env.physics().engine_steps();
    benchmark::DoNotOptimize(obs.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["engine_steps"] = benchmark::Counter(static_cast<double>(engine_steps) /
                                                      static_cast<double>(state.iterations()));
}

}  // namespace

BENCHMARK_CAPTURE(throws, draw_box2d, Backend::box2d, false, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(throws, draw_ode, Backend::ode, false, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(throws, takeout8_box2d, Backend::box2d, true, false)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(throws, takeout8_ode, Backend::ode, true, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(throws, draw_box2d_fixed_1ms, Backend::box2d, false, true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(throws, draw_ode_fixed_1ms, Backend::ode, false, true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(throws, takeout8_box2d_fixed_1ms, Backend::box2d, true, true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(throws, takeout8_ode_fixed_1ms, Backend::ode, true, true)
    ->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  print_errors();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
