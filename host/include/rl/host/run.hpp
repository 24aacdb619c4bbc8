// rl/host/run.hpp — one run of a scenario, step by step: what run_scenario
// (rl/host/runner.hpp) does, for callers that want the pieces.
//
//   Run run(scenario, registry, options);  // both plugins created
//   if (options.resume) run.resume();      // from options.checkpoint_dir
//   if (!run.train()) ...;                 // halted after options.halt_after checkpoints
//   run.evaluate();
//   RunResult result = std::move(run).result();
#pragma once

#include <rl/plugin.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <rl/host/agent_source.hpp>
#include <rl/host/episodes.hpp>
#include <rl/host/handles.hpp>
#include <rl/host/host_services.hpp>
#include <rl/host/params.hpp>
#include <rl/host/registry.hpp>
#include <rl/host/runner.hpp>
#include <rl/host/scenario.hpp>
#include <string>

namespace rl::host {

class PeriodicEval;
struct SavedAgent;

class Run {
 public:
  // Resolves both plugins, checks their parameters, creates the environment
  // and then the agent (seeded derive(seed, "agent")) and reads the spaces
  // and metric names. `scenario`, `registry` and `options` must outlive the
  // run. Throws UsageError for scenario problems (and for checkpoint_every
  // with an agent that has no state extension), PluginError for plugin
  // failures.
  Run(const Scenario& scenario, Registry& registry, const RunOptions& options);
  ~Run();
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;

  // Continues from options.checkpoint_dir's checkpoint: the agent's state,
  // the training episodes and counters. Returns false when there is none.
  // Throws UsageError when it was written by another run.
  bool resume();

  // Trains to the scenario's budget (episodes, or steps), checkpointing as
  // options.checkpoint_every says and evaluating as [eval] every_steps /
  // every_episodes say (evals.csv). Returns false when it stopped early after
  // options.halt_after checkpoints (continue with resume()). At the end,
  // writes scenario.toml and, for an agent with a state extension,
  // agent.state (and agent-best.state with keep = "best") into
  // options.checkpoint_dir when it is set.
  bool train();
  int64_t train_episodes() const { return episode_; }  // training episodes so far
  int64_t train_steps() const { return steps_; }       // training steps so far

  // The evaluation episodes: no exploration, no learning; renders the first
  // options.render_episodes of them when the environment can. With [eval]
  // keep = "best", first restores the best periodic evaluation's state.
  void evaluate();

  // Instead of training (rlhost eval): restores a saved agent from `file`.
  // Throws UsageError when it was saved by another agent, other agent
  // parameters or other spaces.
  void restore_agent(const SavedAgent& saved, const std::string& file);

  RunResult result() &&;

 private:
  class Checkpointer;
  void finish_episode(EpisodeRecord rec);
  void keep_agent_files() const;  // run_files.cpp
  void choose_kept_agent();       // run_files.cpp: [eval] keep

  const Scenario& s_;
  const RunOptions& options_;
  PluginRef env_ref_;
  InProcessAgents in_process_;
  AgentSource& agents_;
  RunResult out_;
  ParamSet env_params_, agent_params_;
  std::string env_name_, agent_name_;
  HostServices env_host_, agent_host_;
  EnvHandle env_;
  rl_space_t obs_space_{}, act_space_{};
  AgentHandle agent_;
  std::optional<EpisodeRunner> episodes_;
  int64_t episode_ = 0, steps_ = 0;         // training so far
  double wall_before_ = 0.0;                // training time before a resume
  std::unique_ptr<PeriodicEval> periodic_;  // [eval] every_steps / every_episodes
};

}  // namespace rl::host
