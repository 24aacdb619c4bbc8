// Checks of an agent, created with its default parameters for a set of
// standard spaces.
#include <cmath>
#include <memory>
#include <optional>
#include <rl/host/calls.hpp>
#include <rl/host/check.hpp>
#include <rl/host/errors.hpp>
#include <rl/host/handles.hpp>
#include <rl/host/metric_names.hpp>
#include <rl/host/params.hpp>
#include <rl/host/seeds.hpp>
#include <rl/host/spaces.hpp>

#include "agent_script.hpp"
#include "support.hpp"

namespace rl::host::check {

namespace {

constexpr double kLow3[] = {-1, -1, -1}, kHigh3[] = {1, 1, 1};
constexpr double kLow2[] = {-1, -1}, kHigh2[] = {1, 1};
constexpr rl_space_t kDiscrete6{RL_SPACE_DISCRETE, 0,      CheckHost::kModelStates, {}, 1,
                                nullptr,           nullptr};
constexpr rl_space_t kDiscrete3{RL_SPACE_DISCRETE, 0,      CheckHost::kModelActions, {}, 1,
                                nullptr,           nullptr};
constexpr rl_space_t kBox3{RL_SPACE_BOX, 1, 0, {3}, 3, kLow3, kHigh3};
constexpr rl_space_t kBox2{RL_SPACE_BOX, 1, 0, {2}, 2, kLow2, kHigh2};

struct Combo {
  std::string label;
  rl_space_t observation, action;
  const rl_env_t* env = nullptr;  // a real environment, whose model may be offered
};
const Combo kCombos[] = {
    {"d6/d3", kDiscrete6, kDiscrete3},
    {"b3/b2", kBox3, kBox2},
    {"b3/d3", kBox3, kDiscrete3},
    {"d6/b2", kDiscrete6, kBox2},
};

bool has_model(const rl_env_t* env) {
  return env != nullptr && find_extension<rl_env_tabular_model_t>(*env) != nullptr;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s.empty() ? "none" : s;
}

class AgentCheck {
 public:
  AgentCheck(const rl_plugin_factory_t& f, const rl_plugin_descriptor_t& d, const Options& o,
             Report& r, ParamSet params)
      : factory_(f), d_(d), options_(o), report_(r), scope_(d.id), params_(std::move(params)) {}

  void run(const std::vector<EnvSpaces>& envs) {
    int accepted = 0;
    std::vector<std::string> labels;
    std::vector<Combo> combos(std::begin(kCombos), std::end(kCombos));
    for (const auto& e : envs) combos.push_back({e.label, e.observation, e.action, e.env});
    for (const Combo& c : combos) {
      if (check_combo(c)) {
        ++accepted;
        labels.push_back(c.label);
      }
    }
    report_.expect(
        accepted > 0, scope_, "agent.accepts_some_space",
        accepted > 0
            ? "accepted " + join(labels) + " (d = discrete(6 or 3), b = box [-1, 1]^3 or ^2)"
            : std::string("refused every standard space combination (d6/d3, b3/b2, b3/d3, d6/b2)") +
                  (envs.empty()
                       ? "; an agent made for one environment can be checked with --env ENV.so"
                       : " and the spaces of every environment given"));
  }

 private:
  struct Created {
    AgentHandle agent;
    rl_status_t status = RL_STATUS_OK;
    std::string message;
  };

  Created create(const Combo& c, const CheckHost& host, uint64_t seed) {
    Created out;
    rl_agent_t* a = nullptr;
    rl_error_t err{};
    out.status = factory_.create_agent(&factory_, d_.id, params_.c(), &c.observation, &c.action,
                                       host.c(), seed, &a, &err);
    if (out.status != RL_STATUS_OK) {
      out.message = message(err);
      return out;
    }
    if (a == nullptr) {
      out.status = RL_STATUS_INTERNAL;
      out.message = "create returned ok but no instance";
      return out;
    }
    validate::Problems problems;
    validate::agent(*a, validate::who(&d_), problems);
    if (!problems.empty()) {
      out.status = RL_STATUS_INTERNAL;
      out.message = validate::join(problems);
      if (a->destroy != nullptr) a->destroy(a);  // else leaked: it cannot be destroyed
      return out;
    }
    out.agent.reset(a);
    return out;
  }

  // An act before begin_episode (a call-order error for a conforming agent).
  static rl_status_t act_before_begin(const rl_agent_t* a, const Combo& c) {
    std::vector<double> o(c.observation.size, 0.0), act(c.action.size, 0.0);
    rl_error_t err{};
    return a->act(a, o.data(), o.size(), 0, act.data(), act.size(), &err);
  }

  // RL_EXT_AGENT_DISCRETE must choose what act chooses, call for call.
  void discrete_calls(const Combo& c, const std::string& p, uint64_t seed, uint64_t env_seed,
                      const ScriptRun& reference) {
    Created d = create(c, *host_, seed);
    if (!d.agent) return;
    const rl_agent_t* a = d.agent.get();
    const auto* ext = find_extension<rl_agent_discrete_t>(*a);
    if (ext == nullptr) {
      report_.skip(scope_, p + "discrete_calls",
                   "no " RL_EXT_AGENT_DISCRETE " extension for these spaces");
      return;
    }
    if (c.observation.kind != RL_SPACE_DISCRETE || c.action.kind != RL_SPACE_DISCRETE ||
        ext->act == nullptr || ext->observe == nullptr) {
      report_.fail(scope_, p + "discrete_calls",
                   ext->act == nullptr || ext->observe == nullptr
                       ? "the extension has a NULL function"
                       : "offered for " + describe_space(c.observation) + " -> " +
                             describe_space(c.action) + ", which are not both discrete");
      return;
    }
    act_before_begin(a, c);  // the same history as the reference
    const ScriptRun rd = run_script(a, c.observation, c.action, env_seed, {}, ext);
    const std::string diff = rd.error.empty() ? first_difference(reference, rd) : rd.error;
    report_.expect(diff.empty(), scope_, p + "discrete_calls",
                   diff.empty() ? "the integer act/observe chose the same " +
                                      std::to_string(rd.actions.size()) + " actions as act/observe"
                                : "the integer calls differ from act/observe: " + diff);
  }

  // Returns true when the agent accepted this combination.
  bool check_combo(const Combo& c) {
    const std::string p = "agent[" + c.label + "].";
    const uint64_t seed = derive(options_.seed, "agent");
    // An agent that plans with the environment's model refuses a host that
    // offers none; then it gets the built-in MDP (discrete spaces only).
    host_ = std::make_unique<CheckHost>(CheckHost::without_model());
    Created a = create(c, *host_, seed);
    if (a.status == RL_STATUS_UNSUPPORTED) {
      if (has_model(c.env)) {
        host_ = std::make_unique<CheckHost>(CheckHost::with_env_model(c.env));
        a = create(c, *host_, seed);
      } else if (c.env == nullptr && c.observation.kind == RL_SPACE_DISCRETE &&
                 c.action.kind == RL_SPACE_DISCRETE) {
        host_ = std::make_unique<CheckHost>(CheckHost::with_builtin_model());
        a = create(c, *host_, seed);
      }
    }
    const std::string spaces = describe_space(c.observation) + " -> " + describe_space(c.action);
    if (a.status == RL_STATUS_INVALID_ARGUMENT || a.status == RL_STATUS_UNSUPPORTED) {
      report_.skip(scope_, p + "create",
                   "refused " + spaces + " (" + status_text(a.status) + "): " + a.message);
      return false;
    }
    if (a.status != RL_STATUS_OK) {
      report_.fail(scope_, p + "create",
                   spaces + ": create returned " + status_text(a.status) + ": " + a.message);
      return false;
    }
    report_.pass(
        scope_, p + "create",
        spaces + (host_->offers_model() ? ", with " + host_->model_text() + " offered by the host"
                                        : ""));

    // Call order: act before begin_episode.
    {
      const rl_status_t st = act_before_begin(a.agent.get(), c);
      report_.expect(st == RL_STATUS_CALL_ORDER, scope_, p + "act_before_begin",
                     "act before begin_episode returned " + status_text(st) +
                         (st == RL_STATUS_CALL_ORDER ? "" : ", expected call order (2)"));
    }

    Created b = create(c, *host_, seed);
    if (!b.agent) {
      report_.fail(scope_, p + "create",
                   "a second instance failed: " + status_text(b.status) + ": " + b.message);
      return true;
    }
    // Put the second through the same failed call so both see the same history.
    act_before_begin(b.agent.get(), c);
    const uint64_t env_seed = derive(options_.seed, "synthetic", 0);
    const ScriptRun ra = run_script(a.agent.get(), c.observation, c.action, env_seed);
    const ScriptRun rb = run_script(b.agent.get(), c.observation, c.action, env_seed);
    report_.expect(
        ra.error.empty(), scope_, p + "training",
        ra.error.empty()
            ? "probe, " + std::to_string(ra.steps) +
                  " training transitions and an evaluation episode against a synthetic environment"
            : ra.error);
    report_.expect(ra.outside.empty(), scope_, p + "actions_in_space",
                   ra.outside.empty()
                       ? "all " + std::to_string(ra.actions.size()) + " actions inside " +
                             describe_space(c.action) + " (explore 1 and 0)"
                       : ra.outside);
    if (!ra.error.empty()) return true;
    const std::string diff = first_difference(ra, rb);
    report_.expect(diff.empty(), scope_, p + "same_seed",
                   diff.empty() ? "two instances with seed " + std::to_string(seed) +
                                      " fed the same " + std::to_string(ra.actions.size()) +
                                      " observations chose identical actions"
                                : "two instances with the same seed differ at " + diff);
    discrete_calls(c, p, seed, env_seed, ra);
    state(c, p, a.agent.get());
    metrics(c, p);
    extension_structs(p, a.agent.get());
    values(c, p);
    return true;
  }

  // Every extension the agent offers has all its members (the host treats
  // one with a NULL member as absent, with a warning).
  void extension_structs(const std::string& p, const rl_agent_t* a) {
    std::vector<std::string> problems;
    auto probe = [&](const char* id, const char* member) {
      if (member) problems.push_back(std::string(id) + ": " + member + " is NULL");
    };
    probe(RL_EXT_AGENT_STATE, extension_null_member<rl_agent_state_t>(*a));
    probe(RL_EXT_AGENT_METRICS, extension_null_member<rl_agent_metrics_t>(*a));
    probe(RL_EXT_AGENT_DISCRETE, extension_null_member<rl_agent_discrete_t>(*a));
    probe(RL_EXT_AGENT_TABULAR_VALUES, extension_null_member<rl_agent_tabular_values_t>(*a));
    report_.expect(problems.empty(), scope_, p + "extension_structs",
                   problems.empty() ? "every extension offered has all its functions"
                                    : validate::who(&d_) + ": " + join(problems) +
                                          " (the host treats the extension as absent)");
  }

  // RL_EXT_AGENT_TABULAR_VALUES after training: one finite value and one
  // greedy action inside the action space per state.
  void values(const Combo& c, const std::string& p) {
    Created m = create(c, *host_, derive(options_.seed, "agent"));
    if (!m.agent) return;
    const rl_agent_t* a = m.agent.get();
    const auto* ext = find_extension<rl_agent_tabular_values_t>(*a);
    if (ext == nullptr) {
      report_.skip(scope_, p + "tabular_values",
                   "no usable " RL_EXT_AGENT_TABULAR_VALUES " extension");
      return;
    }
    const ScriptRun r =
        run_script(a, c.observation, c.action, derive(options_.seed, "synthetic", 3));
    if (!r.error.empty()) {
      report_.fail(scope_, p + "tabular_values",
                   "training before reading values failed: " + r.error);
      return;
    }
    rl_error_t err{};
    uint64_t n = 0;
    rl_status_t st = ext->states(a, &n, &err);
    if (st != RL_STATUS_OK || n > (uint64_t{1} << 26)) {
      report_.fail(scope_, p + "tabular_values",
                   st != RL_STATUS_OK ? "states returned " + status_text(st) + ": " + message(err)
                                      : "states says " + std::to_string(n) + ", more than 2^26");
      return;
    }
    std::vector<double> v(n);
    std::vector<int64_t> g(n);
    st = ext->values(a, v.data(), v.size(), &err);
    if (st == RL_STATUS_OK) st = ext->greedy_actions(a, g.data(), g.size(), &err);
    if (st != RL_STATUS_OK) {
      report_.fail(
          scope_, p + "tabular_values",
          "reading values or greedy actions returned " + status_text(st) + ": " + message(err));
      return;
    }
    std::string problem;
    for (uint64_t i = 0; i < n && problem.empty(); ++i) {
      if (!std::isfinite(v[i]))
        problem = "v(" + std::to_string(i) + ") = " + std::to_string(v[i]) + " is not finite";
      else if (c.action.kind == RL_SPACE_DISCRETE &&
               !(g[i] >= 0 && static_cast<uint64_t>(g[i]) < c.action.n))
        problem = "the greedy action of state " + std::to_string(i) + " is " +
                  std::to_string(g[i]) + ", outside " + describe_space(c.action);
    }
    report_.expect(problem.empty(), scope_, p + "tabular_values",
                   problem.empty() ? std::to_string(n) +
                                         " states after training: finite values, greedy actions "
                                         "inside the action space"
                                   : problem);
  }

  void state(const Combo& c, const std::string& p, const rl_agent_t* a) {
    const auto* ext = find_extension<rl_agent_state_t>(*a);
    if (ext == nullptr) {
      report_.skip(scope_, p + "state_round_trip", "no " RL_EXT_AGENT_STATE " extension");
      return;
    }
    if (!ext->save || !ext->load) {
      report_.fail(scope_, p + "state_round_trip", "the extension has a NULL function");
      return;
    }
    // The copy is created with another seed: the checkpoint must carry the generator.
    Created copy = create(c, *host_, derive(options_.seed, "agent copy"));
    if (!copy.agent) {
      report_.fail(scope_, p + "state_round_trip", "creating the copy failed: " + copy.message);
      return;
    }
    std::string x, y;
    rl::sdk::StringSink ox(x), oy(y);
    rl::sdk::StringSource ix(x);
    rl_error_t err{};
    const char* what = "save after training";
    rl_status_t st = ext->save(a, ox.stream(), &err);
    if (st == RL_STATUS_OK)
      st = ext->load(copy.agent.get(), ix.stream(), &err), what = "load into a new instance";
    if (st == RL_STATUS_OK)
      st = ext->save(copy.agent.get(), oy.stream(), &err), what = "save of the loaded instance";
    if (st != RL_STATUS_OK) {
      report_.fail(scope_, p + "state_round_trip",
                   std::string(what) + " returned " + status_text(st) + ": " + message(err));
      return;
    }
    report_.expect(x == y, scope_, p + "state_round_trip",
                   x == y ? "save -> load -> save: identical " + std::to_string(x.size()) + " bytes"
                          : "save gave " + std::to_string(x.size()) + " bytes, save after load " +
                                std::to_string(y.size()) + " bytes that differ");
    const uint64_t env_seed = derive(options_.seed, "synthetic", 1);
    const ScriptRun ra = run_script(a, c.observation, c.action, env_seed);
    const ScriptRun rc = run_script(copy.agent.get(), c.observation, c.action, env_seed);
    std::string diff = !ra.error.empty()   ? "the original: " + ra.error
                       : !rc.error.empty() ? "the loaded copy: " + rc.error
                                           : first_difference(ra, rc);
    report_.expect(diff.empty(), scope_, p + "state_resume",
                   diff.empty()
                       ? "the loaded copy (created with another seed) acts identically for " +
                             std::to_string(ra.actions.size()) + " further actions"
                       : "after load: " + diff);
  }

  void metrics(const Combo& c, const std::string& p) {
    Created m = create(c, *host_, derive(options_.seed, "agent"));
    if (!m.agent) return;
    const rl_agent_t* a = m.agent.get();
    const auto* ext = find_extension<rl_agent_metrics_t>(*a);
    if (ext == nullptr) {
      report_.skip(scope_, p + "metrics", "no usable " RL_EXT_AGENT_METRICS " extension");
      return;
    }
    auto call = [&](rl_metric_t* out, size_t cap, size_t* count, rl_error_t* err) {
      return ext->metrics(a, out, cap, count, err);
    };
    std::vector<std::vector<std::string>> seen;
    std::vector<std::string> names;
    std::string why;
    if (!read_metric_names(call, names, why)) {
      report_.fail(scope_, p + "metrics", "after create: " + why);
      return;
    }
    seen.push_back(names);
    const ScriptRun r =
        run_script(a, c.observation, c.action, derive(options_.seed, "synthetic", 2));
    if (!r.error.empty()) {
      report_.fail(scope_, p + "metrics", "training before reading metrics failed: " + r.error);
      return;
    }
    if (!read_metric_names(call, names, why)) {
      report_.fail(scope_, p + "metrics", "after training: " + why);
      return;
    }
    seen.push_back(names);
    for (size_t i = 1; i < seen.size(); ++i)
      if (seen[i] != seen[0]) {
        report_.fail(scope_, p + "metrics",
                     "names after create (" + join(seen[0]) +
                         ") differ from the names after training (" + join(seen[i]) + ")");
        return;
      }
    report_.pass(scope_, p + "metrics",
                 "buffer protocol honoured; the same names after create and after training: " +
                     join(seen[0]));
    declared_names(*a, seen[0], p);
  }

  // RL_EXT_AGENT_METRIC_NAMES: sound names, exactly those the metrics report
  // (the host's own checks, rl/host/metric_names.hpp).
  void declared_names(const rl_agent_t& a, const std::vector<std::string>& reported,
                      const std::string& p) {
    const std::string who = validate::who(a.descriptor);
    try {
      const auto declared = declared_metric_names(a, who);
      if (!declared) {
        report_.skip(scope_, p + "metric_names",
                     "no usable " RL_EXT_AGENT_METRIC_NAMES " extension");
        return;
      }
      require_declared_names(reported, *declared, who, "training metrics");
    } catch (const std::exception& e) {
      report_.fail(scope_, p + "metric_names", e.what());
      return;
    }
    report_.pass(scope_, p + "metric_names",
                 "declares the names its metrics report: " + join(reported));
  }

  const rl_plugin_factory_t& factory_;
  const rl_plugin_descriptor_t& d_;
  const Options& options_;
  Report& report_;
  std::string scope_;
  ParamSet params_;
  std::unique_ptr<CheckHost> host_;
};

}  // namespace

void check_agent(const rl_plugin_factory_t& factory, const rl_plugin_descriptor_t& d,
                 const Options& options, Report& report, const std::vector<EnvSpaces>& envs) {
  ParamSet params;
  try {
    params = check_params(d, options, "agent.params");
  } catch (const UsageError& e) {
    report.skip(d.id, "agent", std::string("needs parameters to be created: ") + e.what());
    return;
  } catch (const PluginError& e) {
    report.skip(d.id, "agent",
                std::string("the schema is invalid (see the param lines): ") + e.what());
    return;
  }
  AgentCheck(factory, d, options, report, std::move(params)).run(envs);
}

}  // namespace rl::host::check
