// The rl_host_t handed to plugins in tests that need what the host's
// rl::host::HostServices cannot give on its own: a tabular model with no
// environment behind it (an MDP written in the test, a model that fails on
// purpose) and the plugin's log kept for the test to read. Where the model
// comes from a real environment, use HostServices::offer_env_model (as
// rl::test::Session does).
#pragma once

#include <rl/plugin.h>

#include <cstdint>
#include <functional>
#include <rl/sdk/host.hpp>
#include <string>
#include <vector>

namespace rl::test {

class TestHost {
 public:
  using Outcomes = std::vector<rl_model_outcome_t>;
  using Model = std::function<Outcomes(uint64_t state, uint64_t action)>;

  // No model.
  TestHost();
  // Offers RL_HOST_EXT_ENV_MODEL: `states` x `actions`, outcomes(s, a).
  TestHost(uint64_t states, uint64_t actions, Model outcomes);
  TestHost(const TestHost&) = delete;
  TestHost& operator=(const TestHost&) = delete;

  const rl_host_t* c() const { return &host_; }
  sdk::Host sdk() const { return sdk::Host(&host_); }

  uint64_t states = 0, actions = 0;
  Model outcomes;
  // What the model's outcomes() returns instead, with "the model broke", if not OK.
  rl_status_t fail_with = RL_STATUS_OK;
  // Calls of the model's outcomes() so far.
  uint64_t calls = 0;
  // Every message the plugins logged, in order.
  std::vector<std::string> log;

 private:
  static TestHost& of(const rl_host_t* host);
  static const void* get_extension(const rl_host_t* host, const char* id);
  static void log_message(const rl_host_t* host, uint32_t level, const char* message);
  static rl_status_t model_size(const rl_host_t* host, uint64_t* s, uint64_t* a, rl_error_t* err);
  static rl_status_t model_outcomes(const rl_host_t* host, uint64_t s, uint64_t a,
                                    rl_model_outcome_t* out, size_t capacity, size_t* count,
                                    rl_error_t* err);
  rl_host_t host_{};
};

// One outcome of a tabular model.
rl_model_outcome_t model_outcome(double probability, uint64_t next, double reward, bool terminal);

}  // namespace rl::test
