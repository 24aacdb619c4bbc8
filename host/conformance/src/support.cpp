#include "support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <rl/host/calls.hpp>
#include <rl/host/status.hpp>
#include <rl/host/validate.hpp>
#include <sstream>

namespace rl::host::check {

std::vector<double> sample(const rl_space_t& space, sdk::Rng& rng) {
  if (space.kind == RL_SPACE_DISCRETE) return {static_cast<double>(rng.below(space.n))};
  std::vector<double> v(space.size);
  for (uint64_t i = 0; i < space.size; ++i) {
    const double lo = space.low[i], hi = space.high[i];
    const bool finite_lo = std::isfinite(lo), finite_hi = std::isfinite(hi);
    if (finite_lo && finite_hi)
      v[i] = rng.uniform(lo, hi);
    else if (finite_lo)
      v[i] = lo + std::fabs(rng.normal());
    else if (finite_hi)
      v[i] = hi - std::fabs(rng.normal());
    else
      v[i] = rng.normal();
  }
  return v;
}

std::vector<double> outside(const rl_space_t& space) {
  if (space.kind == RL_SPACE_DISCRETE) return {static_cast<double>(space.n)};
  std::vector<double> v(space.size);
  for (uint64_t i = 0; i < space.size; ++i) {
    const double lo = space.low[i], hi = space.high[i];
    v[i] = std::isfinite(lo) && std::isfinite(hi) ? (lo + hi) / 2 : (std::isfinite(lo) ? lo : 0.0);
  }
  for (uint64_t i = 0; i < space.size; ++i) {
    if (std::isfinite(space.high[i])) {
      v[i] = space.high[i] + 1.0 + std::fabs(space.high[i]);
      return v;
    }
    if (std::isfinite(space.low[i])) {
      v[i] = space.low[i] - 1.0 - std::fabs(space.low[i]);
      return v;
    }
  }
  v[0] = std::numeric_limits<double>::quiet_NaN();  // an unbounded box holds no NaN
  return v;
}

ParamSet check_params(const rl_plugin_descriptor_t& d, const Options& options,
                      const char* section) {
  toml::table table;
  for (const auto& [key, value] : options.set) {
    std::string name = key;
    const std::string prefix = std::string(d.id) + ".";
    if (key.rfind(prefix, 0) == 0)
      name = key.substr(prefix.size());
    else if (key.find('.') != std::string::npos)
      continue;  // another plugin's
    bool declared = false;
    for (size_t i = 0; i < d.param_count; ++i) declared = declared || name == d.params[i].name;
    if (!declared) continue;
    try {
      toml::table t = toml::parse("v = " + value);
      table.insert_or_assign(name, *t.get("v"));
    } catch (const toml::parse_error&) {
      table.insert_or_assign(name, value);  // a bare word is a string
    }
  }
  return build_params(d, &table, section, "--set");
}

std::string message(const rl_error_t& err) {
  std::string m(err.message, strnlen(err.message, sizeof err.message));
  return m.empty() ? "(no message)" : m;
}

std::string status_text(rl_status_t status) {
  if (!validate::known_status(status))
    return "internal (" + validate::unknown_status_note(status) + ")";
  return std::string(status_name(status)) + " (" + std::to_string(static_cast<int>(status)) + ")";
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

std::string values_text(const std::vector<double>& v) {
  std::ostringstream out;
  out.precision(17);
  out << "[";
  for (size_t i = 0; i < v.size() && i < 8; ++i) out << (i ? ", " : "") << v[i];
  if (v.size() > 8) out << ", ... (" << v.size() << " values)";
  out << "]";
  return out.str();
}

// The built-in MDP: a chain of six states, 0 left, 1 stay, 2 right. A move
// goes as intended with probability 0.8 and stays put otherwise; a move into
// either end stays. Entering state 5 pays 1 and ends the episode; state 5
// reports the contract's terminal self-loop; every other step pays -0.1.
std::vector<rl_model_outcome_t> model_outcomes(uint64_t s, uint64_t a) {
  constexpr uint64_t kGoal = CheckHost::kModelStates - 1;
  if (s == kGoal) return {{1.0, s, 0.0, 1, {}}};
  const uint64_t intended = a == 0 ? (s == 0 ? 0 : s - 1) : a == 2 ? s + 1 : s;
  auto outcome = [&](double p, uint64_t next) {
    const bool goal = next == kGoal;
    return rl_model_outcome_t{p, next, goal ? 1.0 : -0.1, static_cast<uint8_t>(goal), {}};
  };
  if (intended == s) return {outcome(1.0, s)};
  return {outcome(0.8, intended), outcome(0.2, s)};
}

namespace {

// The built-in MDP as the host's model source.
class BuiltInMdp final : public ModelSource {
 public:
  rl_status_t size(uint64_t& states, uint64_t& actions, rl_error_t&) override {
    states = CheckHost::kModelStates;
    actions = CheckHost::kModelActions;
    return RL_STATUS_OK;
  }
  rl_status_t outcomes(uint64_t s, uint64_t a, std::vector<rl_model_outcome_t>& out,
                       rl_error_t& err) override {
    if (s >= CheckHost::kModelStates || a >= CheckHost::kModelActions) {
      std::snprintf(err.message, sizeof err.message, "state or action outside the model");
      return RL_STATUS_INVALID_ARGUMENT;
    }
    out = model_outcomes(s, a);
    return RL_STATUS_OK;
  }
};

}  // namespace

CheckHost::CheckHost(bool builtin, const rl_env_t* env) : builtin_(builtin), env_(env) {
  static BuiltInMdp builtin_mdp;
  services_.set_log_sink({});
  if (builtin_)
    services_.offer_model(&builtin_mdp);
  else if (env_)
    services_.offer_env_model(env_);
}

std::string CheckHost::model_text() const {
  if (builtin_) return "the built-in 6-state MDP";
  if (env_) return std::string("the model of env '") + env_->descriptor->id + "'";
  return "no model";
}

}  // namespace rl::host::check
