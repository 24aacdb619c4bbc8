// rl/isolation/isolated_agent.hpp — an agent plugin run in a sandboxed worker.
//
//   auto info = rl::isolation::inspect_plugin("sub.so", limits);   // descriptors, no dlopen here
//   auto agent = rl::isolation::IsolatedAgent::spawn({"sub.so", "q_learning", params,
//                                                   obs, act, seed, limits});
//   const rl_agent_t* a = agent->agent();   // use like an in-process agent
//   ...
//   agent->close();  const Outcome& o = agent->outcome();
//
// Every call of the proxy goes to the worker process and back. On a breach
// (deadline, CPU, memory, output, forbidden system call, crash, bad reply)
// the worker's process group is killed, the verdict recorded, and this and
// every later call returns RL_STATUS_INTERNAL with the verdict's message.
// When `host` offers the environment's tabular model (RL_HOST_EXT_ENV_MODEL,
// for DP agents), spawn() reads it whole (validated, at most
// wire::kMaxModel = 64 MiB encoded) and sends it with the configuration; the
// worker offers the same extension to the agent from its copy. A model too
// large or broken is not offered: an agent that asks for it and then fails to
// create gets internal_error with the reason. The proxy
// offers RL_EXT_AGENT_STATE, RL_EXT_AGENT_METRICS and (for a discrete action
// space) RL_EXT_AGENT_TABULAR_VALUES when the agent has them.
#pragma once

#include <rl/plugin.h>

#include <memory>
#include <rl/isolation/limits.hpp>
#include <string>
#include <vector>

namespace rl::isolation {

struct AgentSpec {
  std::string plugin_path;  // the .so file
  std::string agent_id;
  rl_params_t params{};  // borrowed for spawn()
  rl_space_t observation_space{};
  rl_space_t action_space{};
  uint64_t seed = 0;
  Limits limits{};
  std::string worker_path;  // the rlworker executable; empty: next to this program
  // The host services given to the agent in process: only their environment
  // model (if offered) crosses the boundary, copied. Borrowed for spawn().
  const rl_host_t* host = nullptr;
};

class IsolatedAgent {
 public:
  // Starts the worker, loads the plugin in its sandbox and creates the agent.
  // Never throws for the plugin's faults: check outcome() and agent() (NULL
  // when the agent could not be created).
  static std::unique_ptr<IsolatedAgent> spawn(const AgentSpec& spec);
  ~IsolatedAgent();
  IsolatedAgent(const IsolatedAgent&) = delete;
  IsolatedAgent& operator=(const IsolatedAgent&) = delete;

  // The proxy, or NULL if creation failed. Valid until this object dies.
  const rl_agent_t* agent() const;
  // True while the worker serves calls.
  bool alive() const;
  // Destroys the agent, ends the worker and reaps it. Idempotent.
  void close();
  // The record so far; final after close().
  const Outcome& outcome() const;
  // When create_agent returned RL_STATUS_INVALID_ARGUMENT (it refused its
  // parameters or spaces): its message; the outcome then stays ok. Else "".
  const std::string& refusal() const;

  struct Impl;

 private:
  explicit IsolatedAgent(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// A plugin library's descriptors, copied out of a sandboxed worker.
struct ParamSpecInfo {
  std::string name, default_value, doc;
  bool has_default = false;
  uint32_t type = 0, flags = 0;
  double min = 0, max = 0;
  std::vector<std::string> choices;
};
struct DescriptorInfo {
  rl_version_t abi_version{};
  std::string id, name, version, description;
  uint32_t kind = 0;
  std::vector<ParamSpecInfo> params;
};
struct PluginInfo {
  Outcome outcome;  // ok, or load_error / runtime_error / time_limit ...
  rl_version_t abi_version{};
  std::vector<DescriptorInfo> descriptors;
};

// Loads `plugin_path` in a sandboxed worker and reads its entry and
// descriptors: load_error for a missing dependency, a missing entry symbol or
// an ABI major other than the host's; the host never dlopens the file.
PluginInfo inspect_plugin(const std::string& plugin_path, const Limits& limits,
                          const std::string& worker_path = "");

// The rlworker executable next to the running program.
std::string default_worker_path();

}  // namespace rl::isolation
