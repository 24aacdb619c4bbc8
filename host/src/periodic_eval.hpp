// periodic_eval.hpp — [eval] every_steps / every_episodes: greedy
// evaluations during training, streamed to evals.csv, and the agent state
// that scored best (for [eval] keep = "best").
//
// Each evaluation runs the final evaluation's episodes (eval.episodes, the
// reset seeds derive(seed, "eval", k), eval.max_steps_per_episode) on the
// training agent between two training episodes:
//
//   S = save(agent); load(agent, S); eval episodes 0..n-1; load(agent, S)
//
// The last load puts back everything training depends on (the agent's state
// extension saves all it needs to continue exactly, as checkpoints rely on),
// so training goes on as if nothing had happened; the environment needs
// nothing, since every training episode starts with its own seeded reset.
// The first load makes the evaluated agent one restored from S, exactly as
// the final evaluation with keep = "best" and `rlhost eval` restore it, so
// that they reproduce this evaluation's score.
#pragma once

#include <rl/plugin.h>

#include <chrono>
#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <rl/host/episodes.hpp>
#include <rl/host/runner.hpp>
#include <rl/host/scenario.hpp>
#include <string>
#include <vector>

namespace rl::host {

class PeriodicEval {
 public:
  // `dir`: the run's folder for evals.csv ("" writes none). Throws
  // UsageError when the agent has no state extension.
  PeriodicEval(const Scenario& s, std::vector<std::string> metric_names, const std::string& dir,
               const rl_agent_t* agent, std::string agent_name);
  PeriodicEval(const PeriodicEval&) = delete;
  PeriodicEval& operator=(const PeriodicEval&) = delete;

  // At an episode boundary after `episodes` training episodes and `steps`
  // training steps: is an evaluation due (the first boundary after every
  // every_steps steps, or every every_episodes episodes)?
  bool due(int64_t episodes, int64_t steps) const;
  // Evaluates now (see above), appends the row to evals.csv and flushes it.
  const EvalRow& evaluate(EpisodeRunner& runner, const rl_env_t* env, const std::string& env_name,
                          int64_t episodes, int64_t steps);
  // At the end of training: evaluates the final agent unless the last
  // evaluation was at this step already.
  void finish(EpisodeRunner& runner, const rl_env_t* env, const std::string& env_name,
              int64_t episodes, int64_t steps);

  const std::vector<EvalRow>& rows() const { return rows_; }
  bool keep_best() const { return keep_best_; }
  // The best evaluation so far (highest mean return; the earliest of equals)
  // and the agent state it evaluated. Empty before the first evaluation.
  const std::optional<EvalRow>& best() const { return best_; }
  const std::string& best_state() const { return best_state_; }
  // What RunResult::periodic_eval reports.
  PeriodicEvalInfo info() const;

 private:
  void write_row(const EvalRow& row);

  int64_t every_steps_, every_episodes_, episodes_per_eval_, max_steps_;
  bool keep_best_;
  std::vector<std::string> metric_names_;
  const rl_agent_t* agent_;
  std::string agent_name_;
  std::string file_;
  std::ofstream csv_;
  int64_t next_ = 0;  // steps (or episodes) of the next evaluation
  std::vector<EvalRow> rows_;
  std::optional<EvalRow> best_;
  std::string best_state_;
  double seconds_ = 0.0;
};

// The figures of a run of evaluation episodes, computed exactly as the final
// evaluation's summary (rl::host::PhaseSummary) computes them.
EvalRow score(const std::vector<EpisodeRecord>& records, const std::vector<std::string>& metrics);

}  // namespace rl::host
