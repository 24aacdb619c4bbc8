// Helpers shared by the checks: seeded sampling from a space, byte streams
// over strings, a host (rl_host_t) of the checker's own with an optional
// tiny tabular MDP, and small formatting aids.
#pragma once

#include <rl/plugin.h>

#include <rl/host/calls.hpp>
#include <rl/host/check.hpp>
#include <rl/host/host_services.hpp>
#include <rl/host/params.hpp>
#include <rl/sdk/random.hpp>
#include <rl/sdk/streams.hpp>
#include <string>
#include <vector>

namespace rl::host::check {

// A value drawn from `space`: a uniform index for a discrete space; for a
// box, uniform within finite bounds, and a standard normal (shifted past a
// finite bound) in an unbounded direction.
std::vector<double> sample(const rl_space_t& space, sdk::Rng& rng);

// A value that lies outside `space`: index n for a discrete space, one past
// a finite bound (or NaN when the box is unbounded) for a box.
std::vector<double> outside(const rl_space_t& space);

// The parameters a plugin is checked with: its defaults, overridden by the
// options' --set values that apply to it. Throws UsageError (a bad or
// missing value) or PluginError (a broken schema) as build_params does.
ParamSet check_params(const rl_plugin_descriptor_t& d, const Options& options, const char* section);

// The plugin's message, or "(no message)".
std::string message(const rl_error_t& err);
// "call order (2)".
std::string status_text(rl_status_t status);

// Equal element by element, bit for bit (so NaN equals the same NaN).
bool same_bits(const std::vector<double>& a, const std::vector<double>& b);
// "[0.5, 1, -2]".
std::string values_text(const std::vector<double>& v);

// The rl_host_t the checker hands to instances: a HostServices named
// "rlhost check" that drops what plugins log (the report says enough). It
// may offer RL_HOST_EXT_ENV_MODEL: for a built-in MDP of kModelStates
// states and kModelActions actions (a slippery chain, see support.cpp), or
// an environment instance's RL_EXT_ENV_TABULAR_MODEL.
class CheckHost {
 public:
  static constexpr uint64_t kModelStates = 6;
  static constexpr uint64_t kModelActions = 3;
  static CheckHost without_model() { return CheckHost(false, nullptr); }
  static CheckHost with_builtin_model() { return CheckHost(true, nullptr); }
  // `env` must offer the tabular model and outlive the host.
  static CheckHost with_env_model(const rl_env_t* env) { return CheckHost(false, env); }
  CheckHost(const CheckHost& other) : CheckHost(other.builtin_, other.env_) {}
  CheckHost& operator=(const CheckHost&) = delete;
  const rl_host_t* c() const { return services_.c(); }
  bool offers_model() const { return services_.offers_model(); }
  // "the built-in 6-state MDP" or "the model of env 'gridworld'".
  std::string model_text() const;

 private:
  CheckHost(bool builtin, const rl_env_t* env);
  HostServices services_{"rlhost check"};
  bool builtin_;
  const rl_env_t* env_;
};

// The built-in MDP's outcomes of (s, a), as CheckHost reports them.
std::vector<rl_model_outcome_t> model_outcomes(uint64_t state, uint64_t action);

// Reads the metric names through an episode_metrics-style call
// `call(out, capacity, &count, &err)`, first with capacity 0 (which must
// answer BUFFER_TOO_SMALL and the count, or OK when there are none), then
// with the count asked for. On a broken protocol returns false and says why.
template <class Call>
bool read_metric_names(Call&& call, std::vector<std::string>& names, std::string& why) {
  rl_error_t err{};
  size_t count = 0;
  std::vector<rl_metric_t> buffer;  // empty: capacity 0 first
  bool retried = false;             // the first call answered buffer too small
  const rl_status_t st = read_counted(buffer, count, err, call, [&](size_t asked) {
    retried = true;
    return asked != 0;
  });
  if (!retried) {
    if (st != RL_STATUS_OK) {
      why = "failed with " + status_text(st) + ": " + message(err);
      return false;
    }
    if (count != 0) {
      why = "capacity 0 returned ok with count " + std::to_string(count) +
            " instead of buffer too small";
      return false;
    }
  } else if (buffer.empty()) {
    why = "capacity 0 returned buffer too small but set count to 0";
    return false;
  } else if (st != RL_STATUS_OK) {
    why = "capacity " + std::to_string(buffer.size()) + " (the count it asked for) returned " +
          status_text(st) + ": " + message(err);
    return false;
  } else if (count != buffer.size()) {
    why = "asked for " + std::to_string(buffer.size()) + " entries, then wrote " +
          std::to_string(count);
    return false;
  }
  names.clear();
  for (const auto& m : buffer) {
    if (m.name == nullptr) {
      why = "a metric has a NULL name";
      return false;
    }
    names.emplace_back(m.name);
  }
  return true;
}

}  // namespace rl::host::check
