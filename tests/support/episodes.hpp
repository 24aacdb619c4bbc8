// Episodes between an environment and an agent as `rlhost run` plays them,
// through the host's own rl::host::EpisodeRunner: the same calls, the same
// checks and the same seeds, so a test sees the episodes a scenario with the
// same seed would see.
//
//   rl::test::Session s(rl::test::Plugin("librl_gridworld.so", "gridworld"),
//                       "preset = \"frozenlake4x4\"",
//                       rl::test::Plugin("librl_td.so", "q_learning"), "", 7);
//   s.episodes().train(500, 100);
//   const double mean = rl::test::mean_return(s.episodes().evaluate(100, 100));
#pragma once

#include <rl/plugin.h>

#include <cstdint>
#include <optional>
#include <rl/host/episodes.hpp>
#include <rl/host/handles.hpp>
#include <rl/host/host_services.hpp>
#include <string_view>
#include <vector>

#include "support/plugins.hpp"

namespace rl::test {

using host::EpisodeRecord;

// Over instances made elsewhere, which must outlive it. Training episodes
// are numbered on from 0 across calls, evaluation episodes from 0 in each
// evaluate(), as in a run. Every record carries the env's episode metrics.
class Episodes {
 public:
  Episodes(const rl_env_t* env, const rl_agent_t* agent, uint64_t seed, bool discrete_calls = true);

  // Episode `index`, as EpisodeRunner::run, with the metrics filled in.
  EpisodeRecord run(bool training, int64_t index, int64_t max_steps, int64_t step_budget = -1);
  // The next `episodes` training episodes.
  std::vector<EpisodeRecord> train(int64_t episodes, int64_t max_steps);
  // Training episodes until `steps` steps in all (the last one cut short and
  // aborted), as a scenario's train_steps.
  std::vector<EpisodeRecord> train_steps(int64_t steps, int64_t max_steps);
  // Evaluation episodes 0 .. episodes-1.
  std::vector<EpisodeRecord> evaluate(int64_t episodes, int64_t max_steps);
  // The next training episode is number `index` (a run resumed there).
  void continue_from(int64_t index) { next_training_ = index; }

  const host::EpisodeRunner& runner() const { return runner_; }
  // The index of the env's metric `name` in EpisodeRecord::metrics, or -1.
  int metric(std::string_view name) const;

 private:
  const rl_env_t* env_;
  std::vector<std::string> metric_names_;
  host::EpisodeRunner runner_;
  int64_t next_training_ = 0;
};

// An environment and an agent created as `rlhost run` creates them for a
// scenario with this seed (the agent's seed derive(seed, "agent"), the env's
// tabular model offered to the agent), and their episodes.
class Session {
 public:
  Session(const Plugin& env, std::string_view env_overrides, const Plugin& agent,
          std::string_view agent_overrides, uint64_t seed, bool discrete_calls = true);

  const rl_env_t* env() const { return env_.get(); }
  const rl_agent_t* agent() const { return agent_.get(); }
  Episodes& episodes() { return *episodes_; }

 private:
  host::HostServices env_host_, agent_host_;
  host::EnvHandle env_;
  host::AgentHandle agent_;
  std::optional<Episodes> episodes_;
};

double mean_return(const std::vector<EpisodeRecord>& episodes);
// Each episode's return, in order.
std::vector<double> returns(const std::vector<EpisodeRecord>& episodes);
// The mean of metric `index` (see Episodes::metric) over the episodes.
double mean_metric(const std::vector<EpisodeRecord>& episodes, int index);

}  // namespace rl::test
