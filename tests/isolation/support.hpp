// What the isolation tests share: the test plugins, the worker, short
// limits, parameters with owned strings, and spawning an
// agent for the corridor of driver.hpp.
#pragma once

#include <memory>
#include <rl/isolation/isolated_agent.hpp>
#include <string>
#include <vector>

#include "driver.hpp"

namespace iso_test {

using rl::isolation::IsolatedAgent;
using rl::isolation::Limits;

inline std::string plugin(const char* name) {
  return std::string(RL_TEST_PLUGIN_DIR) + "/lib" + name + ".so";
}
inline const std::string kWorker = std::string(RL_BUILD_DIR) + "/bin/rlworker";

// Short limits keep the whole suite fast.
inline Limits short_limits() {
  Limits l;
  l.call_seconds = 2.0;  // generous: the test machine is shared
  l.run_seconds = 20.0;
  l.cpu_seconds = 3.0;
  l.memory_bytes = 256ull << 20;
  l.file_bytes = 8ull << 20;
  l.output_bytes = 1ull << 20;
  l.processes = 16;
  return l;
}

// Parameters with owned strings.
struct Params {
  std::vector<std::string> keep;
  std::vector<rl_param_value_t> items;
  Params& str(const char* name, const std::string& value) {
    keep.push_back(value);
    rl_param_value_t v{};
    v.name = name;
    v.type = RL_PARAM_STRING;
    items.push_back(v);
    return *this;
  }
  Params& integer(const char* name, int64_t value) {
    rl_param_value_t v{};
    v.name = name;
    v.type = RL_PARAM_INT;
    v.integer = value;
    items.push_back(v);
    return *this;
  }
  Params& real(const char* name, double value) {
    rl_param_value_t v{};
    v.name = name;
    v.type = RL_PARAM_REAL;
    v.real = value;
    items.push_back(v);
    return *this;
  }
  rl_params_t view() {
    size_t k = 0;
    for (auto& v : items)
      if (v.type == RL_PARAM_STRING) v.string = {keep[k].data(), keep[k].size()}, ++k;
    return {items.data(), items.size()};
  }
};

// An agent for `env`'s spaces in a worker; `host` as in AgentSpec.
inline std::unique_ptr<IsolatedAgent> spawn(const std::string& so, const char* id, Params params,
                                            uint64_t seed = 1, Limits limits = short_limits(),
                                            const rl_host_t* host = nullptr,
                                            const Corridor& env = Corridor{}) {
  rl::isolation::AgentSpec spec;
  spec.plugin_path = so;
  spec.agent_id = id;
  spec.params = params.view();
  spec.observation_space = env.observation_space_c();
  spec.action_space = Corridor::action_space_c();
  spec.seed = seed;
  spec.limits = limits;
  spec.worker_path = kWorker;
  spec.host = host;
  return IsolatedAgent::spawn(spec);
}

}  // namespace iso_test
