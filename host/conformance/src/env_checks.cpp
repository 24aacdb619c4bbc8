// The core checks of an environment (created with its default parameters
// and --set values): call order, determinism, observations, metrics.
#include <cmath>
#include <optional>
#include <rl/host/check.hpp>
#include <rl/host/errors.hpp>
#include <rl/host/handles.hpp>
#include <rl/host/metric_names.hpp>
#include <rl/host/params.hpp>
#include <rl/host/spaces.hpp>
#include <rl/host/validate.hpp>

#include "env_context.hpp"
#include "env_runner.hpp"

namespace rl::host::check {

namespace {

class EnvCoreCheck : EnvContext {
 public:
  using EnvContext::EnvContext;

  bool run() {
    EnvHandle env = create(true);
    if (!env || !spaces(env.get(), true)) return false;
    step_before_reset();
    reset_same_seed();
    trajectory();
    step_after_end_and_metrics();
    invalid_action();
    return true;
  }

 private:
  void step_before_reset() {
    EnvHandle env = create();
    if (!env) return;
    sdk::Rng rng(options_.seed);
    const auto a = sample(act_, rng);
    std::vector<double> o(obs_.size);
    rl_step_result_t r{};
    rl_error_t err{};
    const rl_status_t st = env->step(env.get(), a.data(), a.size(), o.data(), o.size(), &r, &err);
    report_.expect(st == RL_STATUS_CALL_ORDER, scope_, "env.step_before_reset",
                   "step before the first reset returned " + status_text(st) +
                       (st == RL_STATUS_CALL_ORDER ? "" : ", expected call order (2)"));
  }

  void reset_same_seed() {
    EnvHandle env = create();
    if (!env) return;
    for (uint64_t k = 0; k < 5; ++k) {
      const uint64_t seed = options_.seed + k;
      std::vector<double> first(obs_.size), second(obs_.size);
      rl_error_t err{};
      rl_status_t st = env->reset(env.get(), seed, first.data(), first.size(), &err);
      if (st == RL_STATUS_OK) st = env->reset(env.get(), seed, second.data(), second.size(), &err);
      if (st != RL_STATUS_OK) {
        report_.fail(scope_, "env.reset_same_seed",
                     "reset(" + std::to_string(seed) + ") returned " + status_text(st) + ": " +
                         message(err));
        return;
      }
      if (!same_bits(first, second)) {
        report_.fail(scope_, "env.reset_same_seed",
                     "two resets with seed " + std::to_string(seed) + " gave " +
                         values_text(first) + " and " + values_text(second));
        return;
      }
    }
    report_.pass(scope_, "env.reset_same_seed",
                 "5 seeds, each reset twice: identical first observations");
  }

  void trajectory() {
    EnvHandle a = create(), b = create();
    if (!a || !b) return;
    EnvRunner ra(a.get(), obs_, act_, options_.seed), rb(b.get(), obs_, act_, options_.seed);
    const int64_t n = options_.trajectory_steps;
    if (!ra.run(n) || !rb.run(n)) {
      report_.fail(scope_, "env.trajectory", (ra.error().empty() ? rb.error() : ra.error()));
      return;
    }
    const std::string diff = first_difference(ra.events(), rb.events());
    report_.expect(
        diff.empty(), scope_, "env.trajectory_deterministic",
        diff.empty()
            ? std::to_string(n) +
                  " seeded random steps on two instances: identical observations, rewards and flags"
            : "two instances, same seeds and actions, differ at " + diff);
    std::string bad_obs, bad_reward;
    size_t episodes = 0;
    for (size_t i = 0; i < ra.events().size(); ++i) {
      const EnvEvent& e = ra.events()[i];
      episodes += e.is_reset;
      if (bad_obs.empty() && !rl_space_contains(&obs_, e.observation.data()))
        bad_obs = (e.is_reset ? "reset" : "step") + std::string(" (call ") + std::to_string(i + 1) +
                  ") gave " + values_text(e.observation) + ", outside " + describe_space(obs_);
      if (bad_reward.empty() && !std::isfinite(e.reward))
        bad_reward =
            "step (call " + std::to_string(i + 1) + ") gave reward " + std::to_string(e.reward);
    }
    report_.expect(bad_obs.empty(), scope_, "env.observation_in_space",
                   bad_obs.empty() ? "all " + std::to_string(ra.events().size()) +
                                         " observations finite and inside " + describe_space(obs_)
                                   : bad_obs);
    report_.expect(bad_reward.empty(), scope_, "env.reward_finite",
                   bad_reward.empty()
                       ? "all rewards finite (" + std::to_string(episodes) + " episodes)"
                       : bad_reward);
  }

  std::optional<std::vector<std::string>> metric_names(const rl_env_t* env, const char* when) {
    std::vector<std::string> names;
    std::string why;
    auto call = [env](rl_metric_t* out, size_t cap, size_t* count, rl_error_t* err) {
      return env->episode_metrics(env, out, cap, count, err);
    };
    if (!read_metric_names(call, names, why)) {
      if (metrics_problem_.empty())
        metrics_problem_ = std::string("episode_metrics ") + when + ": " + why;
      return std::nullopt;
    }
    return names;
  }

  void step_after_end_and_metrics() {
    EnvHandle env = create();
    if (!env) return;
    EnvRunner r(env.get(), obs_, act_, options_.seed);
    bool ended = false;
    std::vector<std::vector<std::string>> seen;
    std::vector<std::string> when;
    auto record = [&](const char* w) {
      if (auto n = metric_names(env.get(), w)) seen.push_back(*n), when.push_back(w);
    };
    if (!r.reset()) {
      report_.fail(scope_, "env.step_after_end", r.error());
      return;
    }
    record("after reset");
    const bool stepped = r.step();
    if (stepped && !r.episode_over()) record("after a step");
    bool ok = stepped;
    if (ok && !r.episode_over()) {
      for (int64_t i = 1; i < options_.episode_budget && ok && !r.episode_over(); ++i)
        ok = r.step();
    }
    ended = ok && r.episode_over();
    if (!ok) {
      report_.fail(scope_, "env.step_after_end", r.error());
    } else if (!ended) {
      report_.skip(
          scope_, "env.step_after_end",
          "no episode ended within " + std::to_string(options_.episode_budget) + " random steps");
    } else {
      record("after the episode ended");
      sdk::Rng rng(options_.seed);
      const auto a = sample(act_, rng);
      std::vector<double> o(obs_.size);
      rl_step_result_t res{};
      rl_error_t err{};
      const rl_status_t st =
          env->step(env.get(), a.data(), a.size(), o.data(), o.size(), &res, &err);
      report_.expect(st == RL_STATUS_CALL_ORDER, scope_, "env.step_after_end",
                     "step after the episode ended (" + std::to_string(r.events().size() - 1) +
                         " steps) returned " + status_text(st) +
                         (st == RL_STATUS_CALL_ORDER ? "" : ", expected call order (2)"));
    }
    if (r.reset()) record("after a second reset");

    if (!metrics_problem_.empty()) {
      report_.fail(scope_, "env.metrics_protocol", metrics_problem_);
    } else if (seen.empty()) {
      report_.skip(scope_, "env.metrics_protocol", "episode_metrics was never reached");
      return;
    } else {
      report_.pass(scope_, "env.metrics_protocol",
                   "capacity 0 answers buffer too small with the count; the full buffer is filled");
    }
    if (seen.empty()) return;
    std::string changed;
    for (size_t i = 1; i < seen.size() && changed.empty(); ++i)
      if (seen[i] != seen[0])
        changed = "names " + when[0] + " (" + join(seen[0], ", ") + ") differ " + when[i] + " (" +
                  join(seen[i], ", ") + ")";
    report_.expect(changed.empty(), scope_, "env.metrics_fixed_names",
                   changed.empty() ? "the same " + std::to_string(seen[0].size()) +
                                         " names in the same order " + std::to_string(seen.size()) +
                                         " times: " + join(seen[0], ", ")
                                   : changed);
    declared_names(*env, seen[0]);
    bool success = false;
    for (const auto& n : seen[0]) success = success || n == "success";
    report_.expect(success, scope_, "env.metrics_success",
                   success ? "reports \"success\""
                           : "does not report \"success\" (names: " + join(seen[0], ", ") + ")");
  }

  // RL_EXT_ENV_METRIC_NAMES: sound names, exactly those episode_metrics
  // reports (the host's own checks, rl/host/metric_names.hpp).
  void declared_names(const rl_env_t& env, const std::vector<std::string>& reported) {
    const std::string who = validate::who(env.descriptor);
    try {
      const auto declared = declared_metric_names(env, who);
      if (!declared) {
        report_.skip(scope_, "env.metric_names", "no usable " RL_EXT_ENV_METRIC_NAMES " extension");
        return;
      }
      require_declared_names(reported, *declared, who, "episode_metrics");
    } catch (const std::exception& e) {
      report_.fail(scope_, "env.metric_names", e.what());
      return;
    }
    report_.pass(scope_, "env.metric_names",
                 "declares the names episode_metrics reports: " + join(reported, ", "));
  }

  static std::string join(const std::vector<std::string>& v, const std::string& sep) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
    return s.empty() ? "none" : s;
  }

  void invalid_action() {
    EnvHandle env = create();
    if (!env) return;
    std::vector<double> o(obs_.size);
    rl_error_t err{};
    rl_status_t st = env->reset(env.get(), options_.seed, o.data(), o.size(), &err);
    if (st != RL_STATUS_OK) {
      report_.fail(scope_, "env.invalid_action",
                   "reset returned " + status_text(st) + ": " + message(err));
      return;
    }
    const auto a = outside(act_);
    rl_step_result_t r{};
    st = env->step(env.get(), a.data(), a.size(), o.data(), o.size(), &r, &err);
    report_.expect(st == RL_STATUS_INVALID_ARGUMENT, scope_, "env.invalid_action",
                   "step(" + values_text(a) + ") outside " + describe_space(act_) + " returned " +
                       status_text(st) +
                       (st == RL_STATUS_INVALID_ARGUMENT ? "" : ", expected invalid argument (1)"));
  }

  std::string metrics_problem_;
};

}  // namespace

bool check_env_core(const rl_plugin_factory_t& f, const rl_plugin_descriptor_t& d, const Options& o,
                    Report& r, const ParamSet& params) {
  return EnvCoreCheck(f, d, o, r, params).run();
}

void check_env(const rl_plugin_factory_t& factory, const rl_plugin_descriptor_t& d,
               const Options& options, Report& report) {
  ParamSet params;
  try {
    params = check_params(d, options, "env.params");
  } catch (const UsageError& e) {
    report.skip(d.id, "env", std::string("needs parameters to be created: ") + e.what());
    return;
  } catch (const PluginError& e) {
    report.skip(d.id, "env",
                std::string("the schema is invalid (see the param lines): ") + e.what());
    return;
  }
  if (check_env_core(factory, d, options, report, params))
    check_env_extensions(factory, d, options, report, params);
}

}  // namespace rl::host::check
