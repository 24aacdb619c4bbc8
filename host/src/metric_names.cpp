#include <cstdio>
#include <rl/host/calls.hpp>
#include <rl/host/errors.hpp>
#include <rl/host/metric_names.hpp>
#include <rl/host/status.hpp>
#include <rl/host/validate.hpp>
#include <set>

#include "suggest.hpp"

namespace rl::host {

namespace {

// A name as a message may show it: printable ASCII as is, other bytes as \xNN.
std::string shown(const std::string& name) {
  std::string out;
  for (unsigned char c : name) {
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
    } else {
      char buf[5];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
    }
  }
  return out;
}

// Calls `call(out, capacity, &count, &err)` by the buffer protocol and
// returns the names, checked.
template <class Call>
std::vector<std::string> read_names(const std::string& who, const char* what, Call&& call) {
  std::vector<const char*> buffer(16);
  size_t count = 0;
  rl_error_t err{};
  require_ok(read_counted(buffer, count, err, call), err, who, what);
  if (count > buffer.size())
    throw PluginError(who + ": " + what + " reported " + std::to_string(count) +
                      " names into a buffer of " + std::to_string(buffer.size()));
  buffer.resize(count);
  return checked_metric_names(buffer, who, what);
}

}  // namespace

std::vector<std::string> checked_metric_names(const std::vector<const char*>& names,
                                              const std::string& who, const char* call) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string at = who + ": " + call + ": name " + std::to_string(i);
    if (names[i] == nullptr) throw PluginError(at + " is NULL");
    std::string name(names[i]);
    if (name.empty()) throw PluginError(at + " is empty");
    if (!validate::valid_utf8(name.data(), name.size()))
      throw PluginError(at + " ('" + shown(name) + "') is not valid UTF-8");
    if (!seen.insert(name).second)
      throw PluginError(at + " ('" + shown(name) + "') is given twice");
    out.push_back(std::move(name));
  }
  return out;
}

std::optional<std::vector<std::string>> declared_metric_names(const rl_env_t& env,
                                                              const std::string& who) {
  const auto* ext = find_extension<rl_env_metric_names_t>(env);
  if (ext == nullptr) return std::nullopt;
  return read_names(who, "metric names (" RL_EXT_ENV_METRIC_NAMES ")",
                    [&](const char** out, size_t capacity, size_t* n, rl_error_t* e) {
                      return ext->names(&env, out, capacity, n, e);
                    });
}

std::optional<std::vector<std::string>> declared_metric_names(const rl_agent_t& agent,
                                                              const std::string& who) {
  const auto* ext = find_extension<rl_agent_metric_names_t>(agent);
  if (ext == nullptr) return std::nullopt;
  return read_names(who, "metric names (" RL_EXT_AGENT_METRIC_NAMES ")",
                    [&](const char** out, size_t capacity, size_t* n, rl_error_t* e) {
                      return ext->names(&agent, out, capacity, n, e);
                    });
}

std::vector<std::string> metric_names_of(const std::vector<rl_metric_t>& metrics,
                                         const std::string& who, const char* call) {
  std::vector<const char*> names;
  for (const auto& m : metrics) names.push_back(m.name);
  return checked_metric_names(names, who, call);
}

void require_same_names(const std::vector<rl_metric_t>& metrics,
                        const std::vector<std::string>& names, const std::string& who,
                        const char* call) {
  bool same = metrics.size() == names.size();
  for (size_t i = 0; same && i < names.size(); ++i)
    same = metrics[i].name != nullptr && names[i] == metrics[i].name;
  if (!same) require_declared_names(metric_names_of(metrics, who, call), names, who, call);
}

void require_declared_names(const std::vector<std::string>& reported,
                            const std::vector<std::string>& declared, const std::string& who,
                            const char* call) {
  if (reported == declared) return;
  std::vector<std::string> r, d;
  for (const auto& n : reported) r.push_back(shown(n));
  for (const auto& n : declared) d.push_back(shown(n));
  throw PluginError(who + ": " + call + " reported the metrics [" + join(r, ", ") +
                    "], not the names it declared [" + join(d, ", ") +
                    "] (the names and their order are fixed for an instance)");
}

std::vector<std::pair<std::string, double>> training_metrics(
    const rl_agent_t& agent, const std::string& who,
    const std::optional<std::vector<std::string>>& declared) {
  std::vector<std::pair<std::string, double>> out;
  const auto* ext = find_extension<rl_agent_metrics_t>(agent);
  if (ext == nullptr) {
    if (declared && !declared->empty())
      throw PluginError(who + ": declares training metrics but offers no " RL_EXT_AGENT_METRICS
                              " extension to read them");
    return out;
  }
  std::vector<rl_metric_t> m(16);
  size_t count = 0;
  rl_error_t err{};
  require_ok(read_counted(m, count, err,
                          [&](rl_metric_t* o, size_t capacity, size_t* n, rl_error_t* e) {
                            return ext->metrics(&agent, o, capacity, n, e);
                          }),
             err, who, "training metrics");
  if (count > m.size())
    throw PluginError(who + ": training metrics reported " + std::to_string(count) +
                      " metrics into a buffer of " + std::to_string(m.size()));
  std::vector<const char*> names;
  for (size_t i = 0; i < count; ++i) names.push_back(m[i].name);
  const auto checked = checked_metric_names(names, who, "training metrics");
  if (declared) require_declared_names(checked, *declared, who, "training metrics");
  for (size_t i = 0; i < count; ++i) out.emplace_back(checked[i], m[i].value);
  return out;
}

}  // namespace rl::host
