#include "periodic_eval.hpp"

#include <cmath>
#include <filesystem>
#include <rl/host/calls.hpp>
#include <rl/host/checkpoint.hpp>
#include <rl/host/errors.hpp>
#include <rl/host/results.hpp>

namespace rl::host {

EvalRow score(const std::vector<EpisodeRecord>& records, const std::vector<std::string>& metrics) {
  // The same sums in the same order as the runner's summarise(), so that a
  // final evaluation of the same episodes gives the same figures, bit for bit.
  EvalRow row;
  row.metric_means.assign(metrics.size(), 0.0);
  double sum = 0, sum2 = 0, length = 0;
  for (const auto& r : records) {
    sum += r.episode_return;
    sum2 += r.episode_return * r.episode_return;
    length += static_cast<double>(r.steps);
    for (size_t i = 0; i < metrics.size(); ++i) row.metric_means[i] += r.metrics[i];
  }
  if (!records.empty()) {
    const double n = static_cast<double>(records.size());
    row.mean_return = sum / n;
    row.std_return = std::sqrt(std::max(0.0, sum2 / n - row.mean_return * row.mean_return));
    row.mean_length = length / n;
    for (auto& m : row.metric_means) m /= n;
  }
  for (size_t i = 0; i < metrics.size(); ++i)
    if (metrics[i] == "success") row.success_rate = row.metric_means[i];
  return row;
}

PeriodicEval::PeriodicEval(const Scenario& s, std::vector<std::string> metric_names,
                           const std::string& dir, const rl_agent_t* agent, std::string agent_name)
    : every_steps_(s.eval_every_steps),
      every_episodes_(s.eval_every_episodes),
      episodes_per_eval_(s.eval_episodes),
      max_steps_(s.eval_max_steps),
      keep_best_(s.eval_keep_best),
      metric_names_(std::move(metric_names)),
      agent_(agent),
      agent_name_(std::move(agent_name)),
      next_(every_steps_ > 0 ? every_steps_ : every_episodes_) {
  if (find_extension<rl_agent_state_t>(*agent_) == nullptr)
    throw UsageError(s.file + ": [eval] " + (every_steps_ > 0 ? "every_steps" : "every_episodes") +
                     ": " + agent_name_ +
                     " has no state extension (" RL_EXT_AGENT_STATE
                     "), so it cannot be evaluated during training without changing how it "
                     "trains; remove the key, or evaluate only at the end");
  if (!dir.empty()) file_ = (std::filesystem::path(dir) / "evals.csv").string();
}

bool PeriodicEval::due(int64_t episodes, int64_t steps) const {
  return (every_steps_ > 0 ? steps : episodes) >= next_;
}

const EvalRow& PeriodicEval::evaluate(EpisodeRunner& runner, const rl_env_t* env,
                                      const std::string& env_name, int64_t episodes,
                                      int64_t steps) {
  const auto start = std::chrono::steady_clock::now();
  const std::string state = save_agent_state(agent_, agent_name_);
  load_agent_state(agent_, state, agent_name_);
  std::vector<EpisodeRecord> records;
  for (int64_t k = 0; k < episodes_per_eval_; ++k) {
    EpisodeRecord rec = runner.run(false, k, max_steps_, -1);
    const auto m = episode_metrics(env, env_name);
    if (m.size() != metric_names_.size())
      throw PluginError(env_name + ": episode_metrics changed its number of metrics");
    for (const auto& x : m) rec.metrics.push_back(x.value);
    records.push_back(std::move(rec));
  }
  load_agent_state(agent_, state, agent_name_);

  EvalRow row = score(records, metric_names_);
  row.steps = steps;
  row.episodes = episodes;
  const int64_t at = every_steps_ > 0 ? steps : episodes;
  const int64_t every = every_steps_ > 0 ? every_steps_ : every_episodes_;
  next_ = (at / every + 1) * every;
  write_row(row);
  if (keep_best_ && (!best_ || row.mean_return > best_->mean_return)) {
    best_ = row;
    best_state_ = state;
  }
  rows_.push_back(std::move(row));
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return rows_.back();
}

void PeriodicEval::finish(EpisodeRunner& runner, const rl_env_t* env, const std::string& env_name,
                          int64_t episodes, int64_t steps) {
  if (rows_.empty() || rows_.back().steps != steps || rows_.back().episodes != episodes)
    evaluate(runner, env, env_name, episodes, steps);
}

PeriodicEvalInfo PeriodicEval::info() const {
  PeriodicEvalInfo p;
  p.every_steps = every_steps_;
  p.every_episodes = every_episodes_;
  p.rows = rows_;
  p.keep_best = keep_best_;
  p.wall_seconds = seconds_;
  return p;
}

// evals.csv is opened (and its header written) at the first evaluation, so
// that a run that stops before it (run --check-only) writes nothing.
void PeriodicEval::write_row(const EvalRow& r) {
  if (file_.empty()) return;
  if (!csv_.is_open()) {
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(file_).parent_path(), ec);
    if (ec)
      throw UsageError("cannot create the output folder for '" + file_ + "': " + ec.message());
    csv_.open(file_, std::ios::binary | std::ios::trunc);
    std::string header = "steps,episodes,mean_return,std_return,mean_length,success_rate";
    for (const auto& m : metric_names_) header += "," + m;
    csv_ << header << "\n";
  }
  std::string line = std::to_string(r.steps) + "," + std::to_string(r.episodes) + "," +
                     format_number(r.mean_return) + "," + format_number(r.std_return) + "," +
                     format_number(r.mean_length) + "," +
                     (r.success_rate ? format_number(*r.success_rate) : "");
  for (double m : r.metric_means) line += "," + format_number(m);
  csv_ << line << "\n";
  csv_.flush();
  if (!csv_) throw UsageError("cannot write '" + file_ + "'");
}

}  // namespace rl::host
