// rl/host/checkpoint.hpp — a training run saved at an episode boundary, so
// that `rlhost run --resume DIR` continues it exactly.
//
// What a run's state is at an episode boundary: the agent's state (through
// RL_EXT_AGENT_STATE: parameters, optimiser moments, buffers, generator), the
// host's counters (next episode, steps so far) and the episodes recorded so
// far. The environment needs nothing: every episode starts with
// reset(derive(seed, "train", k)), which fixes it whatever came before. The
// host draws no random numbers of its own.
#pragma once

#include <rl/plugin.h>

#include <cstdint>
#include <optional>
#include <rl/host/runner.hpp>
#include <string>
#include <vector>

namespace rl::host {

struct TrainCheckpoint {
  std::string env_id, agent_id;
  std::string env_params, agent_params;  // canonical JSON texts, checked on resume
  uint64_t seed = 0;
  int64_t next_episode = 0;             // index of the next training episode
  int64_t steps = 0;                    // training steps so far
  double wall_seconds = 0.0;            // training time so far
  std::vector<EpisodeRecord> episodes;  // the training episodes so far (read_checkpoint)
  std::string agent_state;              // the agent's saved bytes
};

// The checkpoint inside a run's output folder: checkpoint.bin (written
// atomically) holds all but the episode records, which go to the append-only
// checkpoint-episodes.bin, so that a checkpoint costs time in proportion to
// the episodes since the last one. checkpoint.bin says how many records are
// valid; records appended after it (a run killed in between) are ignored.
std::string checkpoint_path(const std::string& run_dir);

// Writes c into run_dir with `episodes` as its records (c.episodes is not
// read): appends episodes[first_new..] to the records file (first_new = 0
// rewrites it), then replaces checkpoint.bin.
void write_checkpoint(const std::string& run_dir, const TrainCheckpoint& c,
                      const std::vector<EpisodeRecord>& episodes, size_t first_new);
// Reads run_dir's checkpoint; std::nullopt when there is none. Throws
// UsageError naming the file when it is not a checkpoint or is cut short.
std::optional<TrainCheckpoint> read_checkpoint(const std::string& run_dir);

// The agent's state through its RL_EXT_AGENT_STATE; throw UsageError when
// it has none, PluginError when the call fails.
std::string save_agent_state(const rl_agent_t* agent, const std::string& who);
void load_agent_state(const rl_agent_t* agent, const std::string& bytes, const std::string& who);

// How a run was started, kept in DIR/run.json so that --resume can start it
// again the same way.
struct RunInvocation {
  std::string scenario_path;  // absolute
  std::string scenario_text;  // the file's bytes when the run started
  std::vector<std::pair<std::string, std::string>> overrides;  // --set and friends, in order
  std::string agent_override;                                  // --agent, or empty
  int64_t checkpoint_every = 0;
  int64_t render_episodes = 0;
  bool isolate = false;  // --isolate
};
void write_invocation(const std::string& dir, const RunInvocation& inv);
// Throws UsageError naming DIR when it holds no run.json of a checkpointed run.
RunInvocation read_invocation(const std::string& dir);

}  // namespace rl::host
