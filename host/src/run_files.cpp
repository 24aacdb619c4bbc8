// What a run leaves in its folder for `rlhost eval` (rl/host/saved_agent.hpp),
// and how rlhost eval restores it.
#include <filesystem>
#include <rl/host/calls.hpp>
#include <rl/host/checkpoint.hpp>
#include <rl/host/errors.hpp>
#include <rl/host/results.hpp>
#include <rl/host/run.hpp>
#include <rl/host/saved_agent.hpp>

#include "periodic_eval.hpp"

namespace fs = std::filesystem;

namespace rl::host {

namespace {

std::string params_text(const std::vector<std::pair<std::string, std::string>>& params) {
  std::string out;
  for (const auto& [name, value] : params) out += name + "=" + value + ";";
  return out;
}

}  // namespace

void Run::keep_agent_files() const {
  const std::string& dir = options_.checkpoint_dir;
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UsageError("cannot create the output folder '" + dir + "': " + ec.message());
  if (find_extension<rl_agent_state_t>(*agent_) == nullptr) return;
  SavedAgent saved;
  saved.agent_id = out_.agent_id;
  saved.agent_params = params_text(out_.agent_params);
  saved.env_id = out_.env_id;
  saved.env_params = params_text(out_.env_params);
  saved.observation_space = out_.observation_space;
  saved.action_space = out_.action_space;
  saved.seed = s_.seed;
  saved.steps = steps_;
  saved.episodes = episode_;
  saved.state = save_agent_state(agent_.get(), agent_name_);
  write_saved_agent((fs::path(dir) / "agent.state").string(), saved);
  if (periodic_ && periodic_->keep_best() && periodic_->best()) {
    saved.steps = periodic_->best()->steps;
    saved.episodes = periodic_->best()->episodes;
    saved.state = periodic_->best_state();
    write_saved_agent((fs::path(dir) / "agent-best.state").string(), saved);
  }
}

void Run::restore_agent(const SavedAgent& saved, const std::string& file) {
  auto differ = [&](const std::string& what, const std::string& then, const std::string& now) {
    if (then != now)
      throw UsageError(file + " holds " + what + " '" + then + "', but this scenario's is '" + now +
                       "': rlhost eval evaluates the saved agent as it was trained (only the "
                       "environment's parameters may change, not the agent or its spaces)");
  };
  differ("an agent", saved.agent_id, out_.agent_id);
  differ("agent parameters", saved.agent_params, params_text(out_.agent_params));
  differ("an observation space", saved.observation_space, out_.observation_space);
  differ("an action space", saved.action_space, out_.action_space);
  load_agent_state(agent_.get(), saved.state, agent_name_);
  periodic_.reset();  // nothing to train, nothing to choose from
  out_.train.metric_means.assign(out_.metric_names.size(), 0.0);  // no training: all 0
  out_.evaluated_agent = EvaluatedAgent{file, saved.steps, saved.episodes, std::nullopt};
}

void Run::choose_kept_agent() {
  out_.periodic_eval = periodic_->info();
  EvaluatedAgent used{"last", steps_, episode_, std::nullopt};
  const auto& rows = periodic_->rows();
  if (!rows.empty() && rows.back().steps == steps_ && rows.back().episodes == episode_)
    used.periodic_mean_return = rows.back().mean_return;
  if (periodic_->keep_best() && periodic_->best()) {
    const EvalRow& best = *periodic_->best();
    load_agent_state(agent_.get(), periodic_->best_state(), agent_name_);
    used = EvaluatedAgent{"best", best.steps, best.episodes, best.mean_return};
  }
  out_.evaluated_agent = used;
}

}  // namespace rl::host
