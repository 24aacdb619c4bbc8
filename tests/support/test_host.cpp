#include "support/test_host.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace rl::test {

TestHost::TestHost() {
  host_.abi_version = RL_ABI_VERSION_INIT;
  host_.name = "rl-test";
  host_.version = "0";
  host_.host_data = this;
  host_.get_extension = &get_extension;
  host_.log = &log_message;
}

TestHost::TestHost(uint64_t s, uint64_t a, Model model) : TestHost() {
  states = s;
  actions = a;
  outcomes = std::move(model);
}

TestHost& TestHost::of(const rl_host_t* host) { return *static_cast<TestHost*>(host->host_data); }

const void* TestHost::get_extension(const rl_host_t* host, const char* id) {
  static constexpr rl_host_env_model_t kModel{&model_size, &model_outcomes};
  if (id != nullptr && std::strcmp(id, RL_HOST_EXT_ENV_MODEL) == 0 && of(host).outcomes)
    return &kModel;
  return nullptr;
}

void TestHost::log_message(const rl_host_t* host, uint32_t, const char* message) {
  of(host).log.emplace_back(message != nullptr ? message : "");
}

rl_status_t TestHost::model_size(const rl_host_t* host, uint64_t* s, uint64_t* a, rl_error_t*) {
  *s = of(host).states;
  *a = of(host).actions;
  return RL_STATUS_OK;
}

rl_status_t TestHost::model_outcomes(const rl_host_t* host, uint64_t s, uint64_t a,
                                     rl_model_outcome_t* out, size_t capacity, size_t* count,
                                     rl_error_t* err) {
  TestHost& self = of(host);
  ++self.calls;
  if (self.fail_with != RL_STATUS_OK) {
    std::snprintf(err->message, sizeof err->message, "the model broke");
    return self.fail_with;
  }
  const Outcomes o = self.outcomes(s, a);
  *count = o.size();
  if (capacity < o.size()) return RL_STATUS_BUFFER_TOO_SMALL;
  std::copy(o.begin(), o.end(), out);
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
