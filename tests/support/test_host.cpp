#include "support/test_host.hpp"

#include <cstdio>

namespace rl::test {

TestHost::TestHost() {
  services_.offer_model(&source_);
  services_.set_log_level(RL_LOG_DEBUG);
  services_.set_log_sink([this](uint32_t, const char* message) {
    log.emplace_back(message != nullptr ? message : "");
  });
}

TestHost::TestHost(uint64_t s, uint64_t a, Model model) : TestHost() {
  states = s;
  actions = a;
  outcomes = std::move(model);
}

rl_status_t TestHost::Source::size(uint64_t& s, uint64_t& a, rl_error_t&) {
  s = owner_.states;
  a = owner_.actions;
  return RL_STATUS_OK;
}

rl_status_t TestHost::Source::outcomes(uint64_t s, uint64_t a, Outcomes& out, rl_error_t& err) {
  ++owner_.calls;
  if (owner_.fail_with != RL_STATUS_OK) {
    std::snprintf(err.message, sizeof err.message, "the model broke");
    return owner_.fail_with;
  }
  out = owner_.outcomes(s, a);
  return RL_STATUS_OK;
}

rl_model_outcome_t model_outcome(double probability, uint64_t next, double reward, bool terminal) {
  rl_model_outcome_t o{};
  o.probability = probability;
  o.next_state = next;
  o.reward = reward;
  o.terminal = terminal ? 1 : 0;
  return o;
}

}  // namespace rl::test
