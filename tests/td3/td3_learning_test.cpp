// TD3 on Pendulum-v1: the target, through the plugins and the host's
// episode loop and seeds (the episodes `rlhost run` sees with these seeds).
// Budget: 20,000 training steps per seed (100 episodes of 200 steps), 64-64
// hidden layers, batch 100, all other hyper-parameters the defaults; then 10
// greedy evaluation episodes. Seeds 1..5; at least 4 of 5 must reach an eval
// mean return ≥ −200 (published TD3: about −150 at 20k steps).
#include <catch2/catch.hpp>
#include <cstdio>
#include <support/episodes.hpp>

TEST_CASE("td3 learns Pendulum-v1 in 20,000 steps for at least 4 of 5 seeds", "[learning]") {
  const rl::test::Plugin pendulum("librl_pendulum.so", "pendulum");
  const rl::test::Plugin td3("librl_td3.so", "td3");
  int reached = 0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    rl::test::Session s(pendulum, "", td3, "hidden = [64, 64]\nbatch_size = 100", seed);
    s.episodes().train_steps(20000, 1000);
    const auto eval = s.episodes().evaluate(10, 1000);
    const double mean_return = rl::test::mean_return(eval);
    std::printf("td3 pendulum seed %llu: eval mean return %.1f, success %.1f\n",
                static_cast<unsigned long long>(seed), mean_return,
                rl::test::mean_metric(eval, s.episodes().metric("success")));
    if (mean_return >= -200.0) ++reached;
  }
  CHECK(reached >= 4);
}
