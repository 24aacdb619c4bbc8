// Checks of an environment's optional extensions: saved state, tabular
// model, ANSI rendering, integer steps. A missing extension is a SKIP.
#include <cmath>
#include <rl/host/calls.hpp>
#include <rl/host/spaces.hpp>
#include <rl/host/validate.hpp>
#include <rl/sdk/format.hpp>

#include "env_context.hpp"
#include "env_runner.hpp"
#include "model_step.hpp"

namespace rl::host::check {

namespace {

// "1e-9" for RL_MODEL_PROBABILITY_TOLERANCE: its value, the exponent without
// a leading zero.
std::string format_tolerance(double x) {
  std::string t = rl::sdk::format_number(x);
  const size_t e = t.find("e-0");
  if (e != std::string::npos) t.erase(e + 2, 1);
  return t;
}

class EnvExtensionCheck : EnvContext {
 public:
  using EnvContext::EnvContext;

  void run() {
    EnvHandle env = create();
    if (!env || !spaces(env.get())) return;
    extension_structs(env.get());
    state();
    tabular_model();
    render_ansi();
    discrete_steps();
  }

 private:
  void state() {
    EnvHandle a = create(), b = create();
    if (!a || !b) return;
    const auto* ext = find_extension<rl_env_state_t>(*a);
    if (ext == nullptr) {
      report_.skip(scope_, "env.state_round_trip", "no usable " RL_EXT_ENV_STATE " extension");
      return;
    }
    EnvRunner ra(a.get(), obs_, act_, options_.seed);
    bool ok = ra.run(7) && (!ra.episode_over() || ra.reset());
    std::vector<double> o(obs_.size);
    rl_error_t err{};
    if (ok && b->reset(b.get(), options_.seed + 1000, o.data(), o.size(), &err) != RL_STATUS_OK) {
      report_.fail(scope_, "env.state_round_trip",
                   "reset of the second instance failed: " + message(err));
      return;
    }
    if (!ok) {
      report_.fail(scope_, "env.state_round_trip", ra.error());
      return;
    }
    std::string x, y;
    rl::sdk::StringSink ox(x), oy(y);
    rl::sdk::StringSource ix(x);
    rl_status_t st = ext->save(a.get(), ox.stream(), &err);
    const char* what = "save";
    if (st == RL_STATUS_OK)
      st = ext->load(b.get(), ix.stream(), &err), what = "load into a second instance";
    if (st == RL_STATUS_OK)
      st = ext->save(b.get(), oy.stream(), &err), what = "save of the loaded instance";
    if (st != RL_STATUS_OK) {
      report_.fail(scope_, "env.state_round_trip",
                   std::string(what) + " returned " + status_text(st) + ": " + message(err));
      return;
    }
    report_.expect(x == y, scope_, "env.state_round_trip",
                   x == y ? "save -> load -> save: identical " + std::to_string(x.size()) + " bytes"
                          : "save gave " + std::to_string(x.size()) + " bytes, save after load " +
                                std::to_string(y.size()) + " bytes that differ");
    EnvRunner rb = ra;
    rb.retarget(b.get());
    ra.clear_events();
    rb.clear_events();
    if (!ra.run(50) || !rb.run(50)) {
      report_.fail(scope_, "env.state_resume", ra.error().empty() ? rb.error() : ra.error());
      return;
    }
    const std::string diff = first_difference(ra.events(), rb.events());
    report_.expect(diff.empty(), scope_, "env.state_resume",
                   diff.empty() ? "the loaded copy continues identically for 50 steps"
                                : "the loaded copy diverges at " + diff);
  }

  void tabular_model() {
    EnvHandle env = create();
    if (!env) return;
    const auto* m = find_extension<rl_env_tabular_model_t>(*env);
    if (m == nullptr) {
      report_.skip(scope_, "env.model_size", "no usable " RL_EXT_ENV_TABULAR_MODEL " extension");
      report_.skip(scope_, "env.model_step", "no usable " RL_EXT_ENV_TABULAR_MODEL " extension");
      return;
    }
    uint64_t states = 0, actions = 0;
    rl_error_t err{};
    const rl_status_t st = m->size(env.get(), &states, &actions, &err);
    if (st != RL_STATUS_OK) {
      report_.fail(scope_, "env.model_size",
                   "size returned " + status_text(st) + ": " + message(err));
      return;
    }
    std::string size_problem;
    if (obs_.kind != RL_SPACE_DISCRETE || act_.kind != RL_SPACE_DISCRETE)
      size_problem = "a tabular model needs discrete observation and action spaces";
    else if (states != obs_.n || actions != act_.n)
      size_problem = std::to_string(states) + " states x " + std::to_string(actions) +
                     " actions, but the spaces are " + describe_space(obs_) + " and " +
                     describe_space(act_);
    report_.expect(size_problem.empty(), scope_, "env.model_size",
                   size_problem.empty() ? std::to_string(states) + " states x " +
                                              std::to_string(actions) + " actions, as the spaces"
                                        : size_problem);
    if (!size_problem.empty()) return;

    std::string buffer_problem, probability_problem, next_problem;
    std::vector<rl_model_outcome_t> out;
    for (uint64_t s = 0; s < states; ++s) {
      for (uint64_t a = 0; a < actions; ++a) {
        const std::string sa = "(s " + std::to_string(s) + ", a " + std::to_string(a) + ")";
        size_t count = 0;
        rl_model_outcome_t probe[1];
        rl_status_t r = m->outcomes(env.get(), s, a, probe, 0, &count, &err);
        if (r != RL_STATUS_BUFFER_TOO_SMALL || count == 0) {
          if (buffer_problem.empty())
            buffer_problem = sa + ": capacity 0 returned " + status_text(r) + " with count " +
                             std::to_string(count) +
                             ", expected buffer too small (4) and the count";
          if (r != RL_STATUS_BUFFER_TOO_SMALL) count = 64;
          if (count == 0) count = 64;
        }
        out.assign(count, rl_model_outcome_t{});
        size_t written = 0;
        r = m->outcomes(env.get(), s, a, out.data(), out.size(), &written, &err);
        if (r != RL_STATUS_OK || written > out.size()) {
          if (buffer_problem.empty())
            buffer_problem = sa + ": capacity " + std::to_string(count) + " returned " +
                             status_text(r) + ": " + message(err);
          continue;
        }
        double sum = 0.0;
        for (size_t i = 0; i < written; ++i) {
          const auto& o = out[i];
          if (probability_problem.empty() &&
              !(o.probability >= 0.0 && std::isfinite(o.probability)))
            probability_problem = sa + ": outcome " + std::to_string(i) + " has probability " +
                                  std::to_string(o.probability);
          if (probability_problem.empty() && !std::isfinite(o.reward))
            probability_problem =
                sa + ": outcome " + std::to_string(i) + " has reward " + std::to_string(o.reward);
          if (next_problem.empty() && o.next_state >= states)
            next_problem = sa + ": next state " + std::to_string(o.next_state) + " of " +
                           std::to_string(states);
          sum += o.probability;
        }
        if (probability_problem.empty() && std::fabs(sum - 1.0) > RL_MODEL_PROBABILITY_TOLERANCE)
          probability_problem = sa + ": probabilities sum to " + std::to_string(sum);
      }
    }
    const std::string all = "all " + std::to_string(states * actions) + " (s, a)";
    report_.expect(buffer_problem.empty(), scope_, "env.model_buffer_too_small",
                   buffer_problem.empty()
                       ? all + ": capacity 0 answers buffer too small with the count"
                       : buffer_problem);
    report_.expect(probability_problem.empty(), scope_, "env.model_probabilities",
                   probability_problem.empty()
                       ? all + ": probabilities >= 0 summing to 1 (within " +
                             format_tolerance(RL_MODEL_PROBABILITY_TOLERANCE) + "), finite rewards"
                       : probability_problem);
    report_.expect(next_problem.empty(), scope_, "env.model_next_states",
                   next_problem.empty()
                       ? all + ": next states in [0, " + std::to_string(states) + ")"
                       : next_problem);
    if (!buffer_problem.empty() || !probability_problem.empty() || !next_problem.empty()) {
      report_.skip(scope_, "env.model_step", "the model itself is not sound (see above)");
      return;
    }
    const ModelStepResult r = check_model_against_step(*env, *m, states, actions, options_.seed);
    report_.expect(r.ok, scope_, "env.model_step", r.detail);
  }

  // Every extension the environment offers has all its members: one whose
  // struct has a NULL member is treated as absent by the host (with a
  // warning), which is a FAIL here.
  void extension_structs(const rl_env_t* env) {
    std::vector<std::string> problems;
    auto probe = [&](const char* id, const char* member) {
      if (member) problems.push_back(std::string(id) + ": " + member + " is NULL");
    };
    probe(RL_EXT_ENV_TABULAR_MODEL, extension_null_member<rl_env_tabular_model_t>(*env));
    probe(RL_EXT_ENV_RENDER_ANSI, extension_null_member<rl_env_render_ansi_t>(*env));
    probe(RL_EXT_ENV_RENDER_PNG, extension_null_member<rl_env_render_png_t>(*env));
    probe(RL_EXT_ENV_STATE, extension_null_member<rl_env_state_t>(*env));
    probe(RL_EXT_ENV_DISCRETE, extension_null_member<rl_env_discrete_t>(*env));
    std::string text;
    for (const auto& p : problems) text += (text.empty() ? "" : "; ") + p;
    report_.expect(problems.empty(), scope_, "env.extension_structs",
                   problems.empty() ? "every extension offered has all its functions"
                                    : validate::who(&d_) + ": " + text +
                                          " (the host treats the extension as absent)");
  }

  // RL_EXT_ENV_DISCRETE must give what step gives, value for value.
  void discrete_steps() {
    EnvHandle a = create(), b = create();
    if (!a || !b) return;
    const auto* ext = find_extension<rl_env_discrete_t>(*b);
    if (ext == nullptr) {
      report_.skip(scope_, "env.discrete_steps", "no " RL_EXT_ENV_DISCRETE " extension");
      return;
    }
    if (obs_.kind != RL_SPACE_DISCRETE || act_.kind != RL_SPACE_DISCRETE) {
      report_.fail(scope_, "env.discrete_steps",
                   "offered, but the spaces are " + describe_space(obs_) + " -> " +
                       describe_space(act_) + ", not both discrete");
      return;
    }
    EnvRunner ra(a.get(), obs_, act_, options_.seed), rb(b.get(), obs_, act_, options_.seed);
    rb.use_discrete(ext);
    const int64_t n = options_.trajectory_steps;
    if (!ra.run(n) || !rb.run(n)) {
      report_.fail(scope_, "env.discrete_steps", ra.error().empty() ? rb.error() : ra.error());
      return;
    }
    const std::string diff = first_difference(ra.events(), rb.events());
    report_.expect(diff.empty(), scope_, "env.discrete_steps",
                   diff.empty() ? std::to_string(n) +
                                      " seeded random steps: the integer steps gave the same "
                                      "states, rewards and flags as step"
                                : "step and the integer step differ at " + diff);
  }

  void render_ansi() {
    EnvHandle env = create();
    if (!env) return;
    const auto* ext = find_extension<rl_env_render_ansi_t>(*env);
    if (ext == nullptr) {
      report_.skip(scope_, "env.render_ansi", "no " RL_EXT_ENV_RENDER_ANSI " extension");
      return;
    }
    EnvRunner r(env.get(), obs_, act_, options_.seed);
    if (!r.run(3)) {
      report_.fail(scope_, "env.render_ansi", r.error());
      return;
    }
    std::string text;
    rl::sdk::StringSink out(text);
    rl_error_t err{};
    const rl_status_t st = ext->render(env.get(), out.stream(), &err);
    report_.expect(st == RL_STATUS_OK, scope_, "env.render_ansi",
                   st == RL_STATUS_OK
                       ? "rendered " + std::to_string(text.size()) + " bytes after 3 steps"
                       : "render returned " + status_text(st) + ": " + message(err));
  }
};

}  // namespace

void check_env_extensions(const rl_plugin_factory_t& f, const rl_plugin_descriptor_t& d,
                          const Options& o, Report& r, const ParamSet& params) {
  EnvExtensionCheck(f, d, o, r, params).run();
}

}  // namespace rl::host::check
