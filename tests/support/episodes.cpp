#include "support/episodes.hpp"

#include <rl/host/seeds.hpp>

namespace rl::test {

namespace {

std::string name_of(const char* kind, const rl_plugin_descriptor_t* d) {
  return std::string(kind) + " '" + (d != nullptr ? d->id : "?") + "'";
}

}  // namespace

Episodes::Episodes(const rl_env_t* env, const rl_agent_t* agent, uint64_t seed, bool discrete_calls)
    : env_(env),
      runner_(env, agent, name_of("env", env->descriptor), name_of("agent", agent->descriptor),
              observation_space(env), action_space(env), seed, discrete_calls) {
  for (const auto& m : host::episode_metrics(env, name_of("env", env->descriptor)))
    metric_names_.emplace_back(m.name);
}

EpisodeRecord Episodes::run(bool training, int64_t index, int64_t max_steps, int64_t step_budget) {
  EpisodeRecord r = runner_.run(training, index, max_steps, step_budget);
  for (const auto& m : host::episode_metrics(env_, name_of("env", env_->descriptor)))
    r.metrics.push_back(m.value);
  return r;
}

std::vector<EpisodeRecord> Episodes::train(int64_t episodes, int64_t max_steps) {
  std::vector<EpisodeRecord> out;
  for (int64_t k = 0; k < episodes; ++k) out.push_back(run(true, next_training_++, max_steps));
  return out;
}

std::vector<EpisodeRecord> Episodes::train_steps(int64_t steps, int64_t max_steps) {
  std::vector<EpisodeRecord> out;
  for (int64_t done = 0; done < steps; done += out.back().steps)
    out.push_back(run(true, next_training_++, max_steps, steps - done));
  return out;
}

std::vector<EpisodeRecord> Episodes::evaluate(int64_t episodes, int64_t max_steps) {
  std::vector<EpisodeRecord> out;
  for (int64_t k = 0; k < episodes; ++k) out.push_back(run(false, k, max_steps));
  return out;
}

int Episodes::metric(std::string_view name) const {
  for (size_t i = 0; i < metric_names_.size(); ++i)
    if (metric_names_[i] == name) return static_cast<int>(i);
  return -1;
}

Session::Session(const Plugin& env, std::string_view env_overrides, const Plugin& agent,
                 std::string_view agent_overrides, uint64_t seed, bool discrete_calls)
    : env_(env.env(env_overrides, env_host_.c())) {
  agent_host_.offer_env_model(env_.get());
  agent_ = agent.agent(observation_space(env_.get()), action_space(env_.get()),
                       host::derive(seed, "agent"), agent_overrides, agent_host_.c());
  episodes_.emplace(env_.get(), agent_.get(), seed, discrete_calls);
}

double mean_return(const std::vector<EpisodeRecord>& episodes) {
  double total = 0;
  for (const auto& e : episodes) total += e.episode_return;
  return episodes.empty() ? 0.0 : total / static_cast<double>(episodes.size());
}

std::vector<double> returns(const std::vector<EpisodeRecord>& episodes) {
  std::vector<double> out;
  for (const auto& e : episodes) out.push_back(e.episode_return);
  return out;
}

double mean_metric(const std::vector<EpisodeRecord>& episodes, int index) {
  double total = 0;
  for (const auto& e : episodes) total += e.metrics.at(static_cast<size_t>(index));
  return episodes.empty() ? 0.0 : total / static_cast<double>(episodes.size());
}

}  // namespace rl::test
