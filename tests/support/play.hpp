// Episodes between an environment object and an agent object that a test
// constructed itself (not a library's factory), played by the host's own
// episode loop (rl::test::Episodes over rl::host::EpisodeRunner): the same
// calls, checks and seeds as `rlhost run` with this seed. The objects are
// borrowed (rl::sdk::borrow_env, borrow_agent) and stay the test's.
//
//   rl::test::PointMass env;
//   ActorCritic agent(config, env.observation_space(), env.action_space(), seed);
//   rl::test::train(env, agent, seed, 300, 30);
//   const double eval = rl::test::evaluate(env, agent, seed, 20, 30);
#pragma once

#include <rl/plugin.h>

#include <cstdint>
#include <rl/host/handles.hpp>
#include <rl/sdk.hpp>
#include <vector>

#include "support/episodes.hpp"

namespace rl::test {

// What the borrowed objects report as their plugin ("env 'test_env'").
extern const rl_plugin_descriptor_t kTestEnvDescriptor;
extern const rl_plugin_descriptor_t kTestAgentDescriptor;

inline constexpr int64_t kNoStepLimit = 1000000;

// `env` as a C instance (it must outlive the handle).
template <class E>
host::EnvHandle borrowed(E& env) {
  return host::EnvHandle(sdk::borrow_env(&kTestEnvDescriptor, env));
}

// `env` and `agent` (made for env's spaces) must outlive it.
template <class E, class A>
class Play {
 public:
  Play(E& env, A& agent, uint64_t seed, bool discrete_calls = true)
      : env_(borrowed(env)),
        agent_(sdk::borrow_agent(&kTestAgentDescriptor, agent, env.observation_space(),
                                 env.action_space())),
        episodes_(env_.get(), agent_.get(), seed, discrete_calls) {}

  Episodes& episodes() { return episodes_; }

 private:
  host::EnvHandle env_;
  host::AgentHandle agent_;
  Episodes episodes_;
};

// Training episodes 0 .. episodes-1 of a run with this seed.
template <class E, class A>
std::vector<EpisodeRecord> train(E& env, A& agent, uint64_t seed, int64_t episodes,
                                 int64_t max_steps = kNoStepLimit) {
  return Play<E, A>(env, agent, seed).episodes().train(episodes, max_steps);
}

// Training episodes until `steps` steps in all, as a scenario's train.steps.
template <class E, class A>
std::vector<EpisodeRecord> train_steps(E& env, A& agent, uint64_t seed, int64_t steps,
                                       int64_t max_steps = kNoStepLimit) {
  return Play<E, A>(env, agent, seed).episodes().train_steps(steps, max_steps);
}

// Evaluation episodes 0 .. episodes-1 of a run with this seed.
template <class E, class A>
std::vector<EpisodeRecord> evaluation(E& env, A& agent, uint64_t seed, int64_t episodes,
                                      int64_t max_steps = kNoStepLimit) {
  return Play<E, A>(env, agent, seed).episodes().evaluate(episodes, max_steps);
}

// Their mean return.
template <class E, class A>
double evaluate(E& env, A& agent, uint64_t seed, int64_t episodes,
                int64_t max_steps = kNoStepLimit) {
  return mean_return(evaluation(env, agent, seed, episodes, max_steps));
}

}  // namespace rl::test
