// TD3 on Pendulum-v1: the target, checked directly on the classes.
// Budget: 20,000 training steps per seed (100 episodes of 200 steps), 64-64
// hidden layers, batch 100, all other hyper-parameters the defaults; then 10
// greedy evaluation episodes. Seeds 1..5; at least 4 of 5 must reach an eval
// mean return ≥ −200 (published TD3: about −150 at 20k steps).
#include "loop.hpp"

#include <pendulum.hpp>
#include <td3.hpp>

#include <catch2/catch.hpp>

#include <cstdio>

TEST_CASE("td3 learns Pendulum-v1 in 20,000 steps for at least 4 of 5 seeds", "[learning]") {
  rl::td3::Config config = rl::td3::Config::schema.defaults();
  config.hidden = {64, 64};
  config.batch_size = 100;
  int reached = 0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    rl::pendulum::Pendulum env;
    rl::td3::Td3 agent(config, env.observation_space(), env.action_space(), seed);
    rl::test::run(env, agent, true, 20000, 0, seed);
    const auto eval = rl::test::run(env, agent, false, 0, 10, seed);
    const double mean_return = rl::test::mean(eval.returns);
    std::printf("td3 pendulum seed %llu: eval mean return %.1f, success %.1f\n",
                static_cast<unsigned long long>(seed), mean_return, rl::test::mean(eval.success));
    if (mean_return >= -200.0) ++reached;
  }
  CHECK(reached >= 4);
}
