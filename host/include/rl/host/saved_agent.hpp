// rl/host/saved_agent.hpp — what a run folder keeps so that its agent can be
// evaluated again (rlhost eval RUN_DIR): agent.state (the trained agent),
// agent-best.state (with [eval] keep = "best": the state that scored best in
// the periodic evaluations) and scenario.toml (the scenario as the run
// resolved it).
//
// A state file is the line "rlhost-agent-state/1", then a JSON header (its
// byte count as a decimal line, then the text) naming the agent, its
// parameters and spaces, the environment and the training behind the state,
// then the agent's RL_EXT_AGENT_STATE bytes (their count as a decimal line,
// then the bytes).
#pragma once

#include <cstdint>
#include <optional>
#include <rl/host/scenario.hpp>
#include <string>

namespace rl::host {

struct SavedAgent {
  std::string agent_id, agent_params;  // params as "name=json;..."
  std::string env_id, env_params;
  std::string observation_space, action_space;  // as describe_space writes them
  uint64_t seed = 0;
  int64_t steps = 0, episodes = 0;  // training steps and episodes behind the state
  std::string state;                // the agent's saved bytes
};

void write_saved_agent(const std::string& path, const SavedAgent& saved);
// Throws UsageError naming the file when it is missing, not a state file or
// cut short.
SavedAgent read_saved_agent(const std::string& path);

}  // namespace rl::host
