// rl/host/metric_names.hpp — the metric names an instance declares before it
// runs (RL_EXT_ENV_METRIC_NAMES, RL_EXT_AGENT_METRIC_NAMES) and the metrics it
// reports, both checked: the host trusts no name a plugin hands it.
#pragma once

#include <rl/plugin.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rl::host {

// Checks names handed over by `who`'s `call`: none NULL or empty, each valid
// UTF-8, no two alike. Returns them as strings; throws PluginError naming
// the first problem.
std::vector<std::string> checked_metric_names(const std::vector<const char*>& names,
                                              const std::string& who, const char* call);

// The names the instance declares, checked, or nullopt when it does not
// offer the extension. Throws PluginError when the call fails or a name is
// bad.
std::optional<std::vector<std::string>> declared_metric_names(const rl_env_t& env,
                                                              const std::string& who);
std::optional<std::vector<std::string>> declared_metric_names(const rl_agent_t& agent,
                                                              const std::string& who);

// The agent's training metrics (RL_EXT_AGENT_METRICS; none when it has no
// such extension), names checked. When the agent declared its names
// (`declared`), the metrics must carry exactly those, in that order.
std::vector<std::pair<std::string, double>> training_metrics(
    const rl_agent_t& agent, const std::string& who,
    const std::optional<std::vector<std::string>>& declared);

// The names of metrics that `call` reported, checked as above.
std::vector<std::string> metric_names_of(const std::vector<rl_metric_t>& metrics,
                                         const std::string& who, const char* call);

// Throws PluginError unless `metrics` carry exactly `names`, in that order
// (an instance's metric names are fixed). Cheap enough for every episode.
void require_same_names(const std::vector<rl_metric_t>& metrics,
                        const std::vector<std::string>& names, const std::string& who,
                        const char* call);

// Throws PluginError unless the metrics `call` reported carry exactly the
// names `declared`, in that order.
void require_declared_names(const std::vector<std::string>& reported,
                            const std::vector<std::string>& declared, const std::string& who,
                            const char* call);

}  // namespace rl::host
