#include <chrono>
#include <cmath>
#include <deque>
#include <numeric>
#include <rl/host/calls.hpp>
#include <rl/host/agent_source.hpp>
#include <rl/host/checkpoint.hpp>
#include <rl/host/errors.hpp>
#include <rl/host/status.hpp>
#include <rl/host/handles.hpp>
#include <rl/host/host_services.hpp>
#include <rl/host/spaces.hpp>
#include <rl/host/params.hpp>
#include "progress.hpp"
#include <rl/host/results.hpp>
#include <rl/host/runner.hpp>
#include <rl/host/seeds.hpp>
#include "streams.hpp"
#include "suggest.hpp"
#include <sstream>

namespace rl::host {

namespace {

std::string who(const PluginRef& ref) {
  return std::string(kind_name(ref.descriptor->kind)) + " '" + ref.descriptor->id + "'";
}

std::string value_text(const rl_space_t& s, const double* v) {
  std::ostringstream out;
  if (s.kind == RL_SPACE_DISCRETE) {
    out << v[0];
  } else {
    out << "[";
    for (uint64_t i = 0; i < s.size; ++i) out << (i ? ", " : "") << v[i];
    out << "]";
  }
  return out.str();
}

// The environment's metric names (fixed per instance).
std::vector<rl_metric_t> read_metrics(const rl_env_t* env, const std::string& name) {
  std::vector<rl_metric_t> out(8);
  size_t count = 0;
  rl_error_t err{};
  require_ok(read_counted(out, count, err,
                          [env](rl_metric_t* m, size_t capacity, size_t* n, rl_error_t* e) {
                            return env->episode_metrics(env, m, capacity, n, e);
                          }),
             err, name, "episode_metrics");
  out.resize(count);
  return out;
}

// One phase's figures from its episode records.
PhaseSummary summarise(const std::vector<EpisodeRecord>& records, bool training,
                       size_t metric_count, double wall_seconds) {
  PhaseSummary p;
  p.wall_seconds = wall_seconds;
  p.metric_means.assign(metric_count, 0.0);
  double sum = 0, sum2 = 0, length = 0;
  for (const auto& r : records) {
    if (r.training != training) continue;
    ++p.episodes;
    p.steps += r.steps;
    sum += r.episode_return;
    sum2 += r.episode_return * r.episode_return;
    length += static_cast<double>(r.steps);
    for (size_t i = 0; i < metric_count; ++i) p.metric_means[i] += r.metrics[i];
  }
  if (p.episodes > 0) {
    const double n = static_cast<double>(p.episodes);
    p.mean_return = sum / n;
    p.std_return = std::sqrt(std::max(0.0, sum2 / n - p.mean_return * p.mean_return));
    p.mean_length = length / n;
    for (auto& m : p.metric_means) m /= n;
  }
  return p;
}

class Episodes {
 public:
  Episodes(const rl_env_t* env, const rl_agent_t* agent, const std::string& env_name,
           const std::string& agent_name, const rl_space_t& obs_space, const rl_space_t& act_space,
           uint64_t seed, bool discrete_calls)
      : env_(env),
        agent_(agent),
        env_name_(env_name),
        agent_name_(agent_name),
        obs_space_(obs_space),
        act_space_(act_space),
        seed_(seed),
        obs_(obs_space.size),
        next_obs_(obs_space.size),
        action_(act_space.size) {
    if (!discrete_calls || obs_space.kind != RL_SPACE_DISCRETE ||
        act_space.kind != RL_SPACE_DISCRETE)
      return;
    const auto* de = find_extension<rl_env_discrete_t>(*env);
    const auto* da = find_extension<rl_agent_discrete_t>(*agent);
    if (de != nullptr && de->step != nullptr && da != nullptr && da->act != nullptr &&
        da->observe != nullptr) {
      discrete_env_ = de;
      discrete_agent_ = da;
    }
  }

  // Runs one episode of at most `max_steps` steps (and at most `step_budget`
  // when >= 0). Returns its record (metrics filled by the caller).
  EpisodeRecord run(bool training, int64_t index, int64_t max_steps, int64_t step_budget) {
    rl_error_t err{};
    const uint64_t reset_seed =
        derive(seed_, training ? "train" : "eval", static_cast<uint64_t>(index));
    require_ok(env_->reset(env_, reset_seed, obs_.data(), obs_.size(), &err), err, env_name_,
                 "reset");
    require_ok(agent_->begin_episode(agent_, training, &err), err, agent_name_, "begin_episode");

    EpisodeRecord rec{training, index, 0, 0.0, {}};
    const int64_t limit = step_budget >= 0 ? std::min(max_steps, step_budget) : max_steps;
    const rl_step_result_t r =
        discrete_env_ != nullptr
            ? steps(DiscreteCalls(*this, first_state()), training, index, limit, rec, err)
            : steps(DoubleCalls(*this), training, index, limit, rec, err);
    uint32_t reason = RL_EPISODE_TIME_LIMIT;
    if (r.terminated)
      reason = RL_EPISODE_TERMINATED;
    else if (r.truncated)
      reason = RL_EPISODE_TRUNCATED;
    else if (step_budget >= 0 && rec.steps >= step_budget && step_budget < max_steps)
      reason = RL_EPISODE_ABORTED;
    require_ok(agent_->end_episode(agent_, reason, &err), err, agent_name_, "end_episode");
    return rec;
  }

 private:
  const rl_env_t* env_;
  const rl_agent_t* agent_;
  const std::string& env_name_;
  const std::string& agent_name_;
  // The hot loop: the agent's act, the action's check, the env's step and
  // (training) the agent's observe, nothing else. `calls` makes them with
  // values as doubles or, when both sides offer it, as integers.
  template <class Calls>
  rl_step_result_t steps(Calls calls, bool training, int64_t index, int64_t limit,
                         EpisodeRecord& rec, rl_error_t& err) {
    rl_step_result_t r{};
    while (rec.steps < limit) {
      calls.act(training, err);
      if (!calls.action_in_space()) [[unlikely]]
        invalid_action(calls.action_text(), training, index, rec.steps);
      r = {};
      calls.step(r, err);
      ++rec.steps;
      rec.episode_return += r.reward;
      if (training)
        calls.observe(r, !r.terminated && (r.truncated || rec.steps >= limit), err);
      calls.advance();
      if (r.terminated || r.truncated) break;
    }
    return r;
  }

  // Per-step calls with observations and actions as doubles (any spaces).
  class DoubleCalls {
   public:
    explicit DoubleCalls(Episodes& e)
        : e_(e), obs_(e.obs_.data()), next_(e.next_obs_.data()), action_(e.action_.data()) {
      t_.action = action_;
      t_.action_length = e.action_.size();
      t_.observation_length = e.obs_.size();
    }
    void act(bool explore, rl_error_t& err) {
      require_ok(e_.agent_->act(e_.agent_, obs_, t_.observation_length, explore, action_,
                                  t_.action_length, &err),
                   err, e_.agent_name_, "act");
    }
    bool action_in_space() const { return space_contains(e_.act_space_, action_); }
    std::string action_text() const { return value_text(e_.act_space_, action_); }
    void step(rl_step_result_t& r, rl_error_t& err) {
      require_ok(e_.env_->step(e_.env_, action_, t_.action_length, next_, t_.observation_length,
                                 &r, &err),
                   err, e_.env_name_, "step");
    }
    void observe(const rl_step_result_t& r, bool truncated, rl_error_t& err) {
      t_.reward = r.reward;
      t_.next_observation = next_;
      t_.terminated = r.terminated;
      t_.truncated = truncated;
      require_ok(e_.agent_->observe(e_.agent_, &t_, &err), err, e_.agent_name_, "observe");
    }
    void advance() { std::swap(obs_, next_); }

   private:
    Episodes& e_;
    double *obs_, *next_, *action_;
    rl_transition_t t_{};
  };

  // The same with integer states and actions (RL_EXT_ENV_DISCRETE and
  // RL_EXT_AGENT_DISCRETE), which spares both sides a conversion per value.
  class DiscreteCalls {
   public:
    DiscreteCalls(Episodes& e, uint64_t state) : e_(e), state_(state) {}
    void act(bool explore, rl_error_t& err) {
      require_ok(e_.discrete_agent_->act(e_.agent_, state_, explore, &action_, &err), err,
                   e_.agent_name_, "act");
    }
    bool action_in_space() const { return action_ < e_.act_space_.n; }
    std::string action_text() const { return std::to_string(action_); }
    void step(rl_step_result_t& r, rl_error_t& err) {
      require_ok(e_.discrete_env_->step(e_.env_, action_, &next_, &r, &err), err, e_.env_name_,
                   "step");
      if (next_ >= e_.obs_space_.n) [[unlikely]]
        e_.invalid_state(std::to_string(next_), "step");
    }
    void observe(const rl_step_result_t& r, bool truncated, rl_error_t& err) {
      const rl_discrete_transition_t t{action_, r.reward, next_, r.terminated, truncated, {}};
      require_ok(e_.discrete_agent_->observe(e_.agent_, &t, &err), err, e_.agent_name_,
                   "observe");
    }
    void advance() { state_ = next_; }

   private:
    Episodes& e_;
    uint64_t state_, next_ = 0, action_ = 0;
  };

  // The reset's observation as a state, for the discrete calls.
  uint64_t first_state() const {
    if (!space_contains(obs_space_, obs_.data()))
      invalid_state(value_text(obs_space_, obs_.data()), "reset");
    return static_cast<uint64_t>(obs_[0]);
  }
  [[noreturn]] void invalid_state(const std::string& state, const char* call) const {
    throw PluginError(env_name_ + ": " + call + " returned the observation " + state +
                      ", outside the observation space " + describe_space(obs_space_));
  }
  [[noreturn]] void invalid_action(const std::string& action, bool training, int64_t index,
                                   int64_t step) const {
    throw PluginError(agent_name_ + " returned the action " + action +
                      ", outside the action space " +
                      describe_space(act_space_) + " (" + (training ? "training" : "evaluation") +
                      " episode " + std::to_string(index) + ", step " + std::to_string(step) + ")");
  }

  const rl_space_t& obs_space_;
  const rl_space_t& act_space_;
  uint64_t seed_;
  std::vector<double> obs_, next_obs_, action_;
  // Both offered, and both spaces discrete: the steps go through these.
  const rl_env_discrete_t* discrete_env_ = nullptr;
  const rl_agent_discrete_t* discrete_agent_ = nullptr;
};

void read_agent_metrics(const rl_agent_t* agent, const std::string& name, RunResult& out) {
  const auto* ext = find_extension<rl_agent_metrics_t>(*agent);
  if (ext == nullptr) return;
  std::vector<rl_metric_t> m(16);
  size_t count = 0;
  rl_error_t err{};
  require_ok(read_counted(m, count, err,
                          [&](rl_metric_t* out, size_t capacity, size_t* n, rl_error_t* e) {
                            return ext->metrics(agent, out, capacity, n, e);
                          }),
             err, name, "training metrics");
  for (size_t i = 0; i < count; ++i) out.agent_metrics.emplace_back(m[i].name, m[i].value);
}

void read_tabular_values(const rl_agent_t* agent, const std::string& name, RunResult& out) {
  const auto* ext = find_extension<rl_agent_tabular_values_t>(*agent);
  if (ext == nullptr) return;
  rl_error_t err{};
  uint64_t n = 0;
  require_ok(ext->states(agent, &n, &err), err, name, "tabular values: states");
  std::vector<double> v(n);
  std::vector<int64_t> a(n);
  require_ok(ext->values(agent, v.data(), v.size(), &err), err, name, "tabular values");
  require_ok(ext->greedy_actions(agent, a.data(), a.size(), &err), err, name, "greedy actions");
  out.values = std::move(v);
  out.policy = std::move(a);
}

std::string render_png(const rl_env_t* env, const std::string& name) {
  const auto* ext = find_extension<rl_env_render_png_t>(*env);
  if (ext == nullptr) return "";
  std::string bytes;
  StringOut out(bytes);
  rl_error_t err{};
  require_ok(ext->render(env, &out.c, &err), err, name, "render_png");
  return bytes;
}

// "name=value;..." of a plugin's resolved parameters, to tell runs apart.
std::string params_text(const std::vector<std::pair<std::string, std::string>>& params) {
  std::string out;
  for (const auto& [name, value] : params) out += name + "=" + value + ";";
  return out;
}

// A checkpoint continues only the run it was written by.
void check_same_run(const TrainCheckpoint& c, const TrainCheckpoint& now, const std::string& file) {
  auto differ = [&](const char* what, const std::string& then, const std::string& today) {
    throw UsageError(file + " was written by another run: its " + what + " is '" + then +
                     "', this run's is '" + today + "'");
  };
  if (c.env_id != now.env_id) differ("environment", c.env_id, now.env_id);
  if (c.agent_id != now.agent_id) differ("agent", c.agent_id, now.agent_id);
  if (c.env_params != now.env_params) differ("env.params", c.env_params, now.env_params);
  if (c.agent_params != now.agent_params) differ("agent.params", c.agent_params, now.agent_params);
  if (c.seed != now.seed) differ("seed", std::to_string(c.seed), std::to_string(now.seed));
}

}  // namespace

RunResult run_scenario(const Scenario& s, Registry& registry, const RunOptions& options) {
  RunResult out;
  const PluginRef env_ref = registry.resolve(s.env.plugin, s.env.id, RL_PLUGIN_ENVIRONMENT, s.dir);
  const std::string agent_plugin = options.agent_override.value_or(s.agent.plugin);
  InProcessAgents in_process(registry);
  AgentSource& agent_source = options.agent_source ? *options.agent_source : in_process;
  const rl_plugin_descriptor_t& agent_descriptor =
      agent_source.resolve(agent_plugin, options.agent_override ? std::string() : s.agent.id,
                           options.agent_override ? std::string() : s.dir);

  const ParamSet env_params = build_params(*env_ref.descriptor, s.env.params, "env.params", s.file);
  const ParamSet agent_params =
      build_params(agent_descriptor, s.agent.params, "agent.params", s.file);
  for (size_t i = 0; i < env_params.size(); ++i)
    out.env_params.emplace_back(env_params.name(i), env_params.json(i));
  for (size_t i = 0; i < agent_params.size(); ++i)
    out.agent_params.emplace_back(agent_params.name(i), agent_params.json(i));
  out.env_id = env_ref.descriptor->id;
  out.agent_id = agent_descriptor.id;
  out.env_file = env_ref.library->path();
  out.agent_file = agent_source.file();
  const std::string env_name = who(env_ref);
  const std::string agent_name = std::string("agent '") + agent_descriptor.id + "'";

  HostServices env_host, agent_host;
  EnvHandle env = create_env(env_ref, env_params, env_host);
  rl_space_t obs_space{}, act_space{};
  rl_error_t err{};
  require_ok(env->observation_space(env.get(), &obs_space, &err), err, env_name,
               "observation_space");
  require_ok(env->action_space(env.get(), &act_space, &err), err, env_name, "action_space");
  validate_space(obs_space, env_name, "observation");
  validate_space(act_space, env_name, "action");
  out.observation_space = describe_space(obs_space);
  out.action_space = describe_space(act_space);
  agent_host.offer_env_model(env.get());
  AgentHandle agent =
      agent_source.create(agent_params, obs_space, act_space, agent_host, derive(s.seed, "agent"));

  for (const auto& m : read_metrics(env.get(), env_name)) out.metric_names.emplace_back(m.name);
  const size_t metric_count = out.metric_names.size();

  Episodes episodes(env.get(), agent.get(), env_name, agent_name, obs_space, act_space, s.seed,
                    options.discrete_calls);
  auto finish_episode = [&](EpisodeRecord rec) {
    const auto m = read_metrics(env.get(), env_name);
    if (m.size() != metric_count)
      throw PluginError(env_name + ": episode_metrics changed its number of metrics");
    for (const auto& x : m) rec.metrics.push_back(x.value);
    out.episodes.push_back(std::move(rec));
  };

  // Training: an episode budget, or a step budget.
  {
    const bool by_steps = s.train_steps >= 0;
    int64_t k = 0, steps = 0;
    double wall_before = 0.0;
    if (options.checkpoint_every > 0 && find_extension<rl_agent_state_t>(*agent) == nullptr)
      throw UsageError("--checkpoint-every: " + agent_name + " has no state extension (" +
                       RL_EXT_AGENT_STATE + "), so its runs cannot be checkpointed");
    TrainCheckpoint mark{out.env_id,
                         out.agent_id,
                         params_text(out.env_params),
                         params_text(out.agent_params),
                         s.seed,
                         0,
                         0,
                         0.0,
                         {},
                         {}};
    if (options.resume) {
      if (auto c = read_checkpoint(options.checkpoint_dir)) {
        check_same_run(*c, mark, checkpoint_path(options.checkpoint_dir));
        load_agent_state(agent.get(), c->agent_state, agent_name);
        out.episodes = std::move(c->episodes);
        k = c->next_episode;
        steps = c->steps;
        wall_before = c->wall_seconds;
      }
    }
    Progress progress(options.progress, "train", by_steps ? s.train_steps : s.train_episodes,
                      by_steps);
    std::deque<double> recent;
    double recent_sum = 0;
    auto remember = [&](double episode_return) {
      recent.push_back(episode_return);
      recent_sum += episode_return;
      if (recent.size() > 100) {
        recent_sum -= recent.front();
        recent.pop_front();
      }
    };
    for (const auto& e : out.episodes) remember(e.episode_return);
    const auto start = std::chrono::steady_clock::now();
    const int64_t every = options.checkpoint_every;
    int64_t next_checkpoint = every > 0 ? (steps / every + 1) * every : 0, written = 0;
    size_t records_written = 0;
    auto training_left = [&] { return by_steps ? steps < s.train_steps : k < s.train_episodes; };
    auto checkpoint = [&] {
      mark.next_episode = k;
      mark.steps = steps;
      mark.wall_seconds =
          wall_before +
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      mark.agent_state = save_agent_state(agent.get(), agent_name);
      write_checkpoint(options.checkpoint_dir, mark, out.episodes,
                       written == 0 ? 0 : records_written);
      records_written = out.episodes.size();
      ++written;
    };
    while (training_left()) {
      EpisodeRecord rec =
          episodes.run(true, k, s.train_max_steps, by_steps ? s.train_steps - steps : -1);
      ++k;
      steps += rec.steps;
      remember(rec.episode_return);
      finish_episode(std::move(rec));
      progress.update(k, steps, recent_sum / static_cast<double>(recent.size()));
      if (every > 0 && steps >= next_checkpoint) {
        checkpoint();
        next_checkpoint = (steps / every + 1) * every;
        if (options.halt_after > 0 && written >= options.halt_after && training_left()) {
          progress.finish();
          throw Halted("halted after the checkpoint at training step " + std::to_string(steps) +
                       " (" + std::to_string(k) + " episodes)");
        }
      }
    }
    progress.finish();
    // The final checkpoint: a resumed finished run only evaluates again.
    if (every > 0 && (written == 0 || mark.steps != steps)) checkpoint();
    const double wall =
        wall_before +
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.train = summarise(out.episodes, true, metric_count, wall);
    const int64_t n = out.train.episodes, last = std::max<int64_t>(1, n / 10);
    double sum = 0;
    for (int64_t i = std::max<int64_t>(0, n - last); i < n; ++i)
      sum += out.episodes[i].episode_return;
    out.train_last_mean_return = n > 0 ? sum / static_cast<double>(std::min(n, last)) : 0.0;
  }
  read_agent_metrics(agent.get(), agent_name, out);

  // Evaluation: no exploration, no learning.
  {
    Progress progress(options.progress, "eval", s.eval_episodes, false);
    const auto start = std::chrono::steady_clock::now();
    int64_t steps = 0;
    for (int64_t k = 0; k < s.eval_episodes; ++k) {
      EpisodeRecord rec = episodes.run(false, k, s.eval_max_steps, -1);
      steps += rec.steps;
      progress.update(k + 1, steps, rec.episode_return);
      if (k < options.render_episodes) {
        std::string png = render_png(env.get(), env_name);
        if (!png.empty())
          out.renders.emplace_back("eval-" + std::to_string(k) + ".png", std::move(png));
      }
      finish_episode(std::move(rec));
    }
    progress.finish();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.eval = summarise(out.episodes, false, metric_count, wall);
  }
  read_tabular_values(agent.get(), agent_name, out);
  return out;
}

std::vector<std::pair<std::string, double>> figures(const RunResult& r) {
  std::vector<std::pair<std::string, double>> f = {
      {"train.episodes", static_cast<double>(r.train.episodes)},
      {"train.steps", static_cast<double>(r.train.steps)},
      {"train.mean_return", r.train.mean_return},
      {"train.last_mean_return", r.train_last_mean_return},
      {"eval.episodes", static_cast<double>(r.eval.episodes)},
      {"eval.mean_return", r.eval.mean_return},
      {"eval.std_return", r.eval.std_return},
      {"eval.mean_length", r.eval.mean_length},
  };
  for (size_t i = 0; i < r.metric_names.size(); ++i) {
    if (r.metric_names[i] == "success") f.emplace_back("eval.success_rate", r.eval.metric_means[i]);
  }
  for (size_t i = 0; i < r.metric_names.size(); ++i) {
    f.emplace_back("eval.metrics." + r.metric_names[i], r.eval.metric_means[i]);
    f.emplace_back("train.metrics." + r.metric_names[i], r.train.metric_means[i]);
  }
  for (const auto& [name, value] : r.agent_metrics) f.emplace_back("train.metrics." + name, value);
  return f;
}

std::vector<ExpectationResult> check_expectations(const Scenario& s, const RunResult& r) {
  const auto f = figures(r);
  std::vector<ExpectationResult> out;
  for (const auto& e : s.expect) {
    const auto it =
        std::find_if(f.begin(), f.end(), [&](const auto& p) { return p.first == e.figure; });
    if (it == f.end()) {
      std::vector<std::string> names;
      for (const auto& p : f) names.push_back(p.first);
      throw UsageError(e.where + ": this run has no figure '" + e.figure + "'" +
                       did_you_mean(e.figure, names) + "; it has: " + join(names, ", "));
    }
    ExpectationResult x{e, it->second, true};
    if (e.min && !(x.value >= *e.min)) x.passed = false;
    if (e.max && !(x.value <= *e.max)) x.passed = false;
    out.push_back(std::move(x));
  }
  return out;
}

}  // namespace rl::host
