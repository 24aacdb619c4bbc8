// The rl_host_t handed to plugins in tests that serve a tabular model with
// no environment behind it (an MDP written in the test, a model that fails
// on purpose) and keep the plugins' log for the test to read: the host's
// rl::host::HostServices, named "rl-test", over a model source made of the
// fields below. Where the model comes from a real environment, use
// HostServices::offer_env_model (as rl::test::Session does).
#pragma once

#include <rl/plugin.h>

#include <cstdint>
#include <functional>
#include <rl/host/host_services.hpp>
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

  const rl_host_t* c() const { return services_.c(); }
  sdk::Host sdk() const { return sdk::Host(services_.c()); }

  uint64_t states = 0, actions = 0;
  Model outcomes;
  // What the model's outcomes() returns instead, with "the model broke", if not OK.
  rl_status_t fail_with = RL_STATUS_OK;
  // Calls of the model's outcomes() so far.
  uint64_t calls = 0;
  // Every message the plugins logged, in order.
  std::vector<std::string> log;

 private:
  // The fields above as HostServices' model source.
  class Source final : public host::ModelSource {
   public:
    explicit Source(TestHost& owner) : owner_(owner) {}
    bool available() const override { return static_cast<bool>(owner_.outcomes); }
    rl_status_t size(uint64_t& states, uint64_t& actions, rl_error_t& err) override;
    rl_status_t outcomes(uint64_t state, uint64_t action, Outcomes& out, rl_error_t& err) override;

   private:
    TestHost& owner_;
  };
  Source source_{*this};
  host::HostServices services_{"rl-test", "0"};
};

// One outcome of a tabular model.
rl_model_outcome_t model_outcome(double probability, uint64_t next, double reward, bool terminal);

}  // namespace rl::test
