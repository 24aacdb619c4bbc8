// rl/host/status.hpp — a plugin's status turned into the host's error.
#pragma once

#include <rl/plugin.h>

#include <string>

namespace rl::host {

// Throws PluginError("<who>: <what> failed (<status>): <message>"). A status
// outside the ABI's values is treated as RL_STATUS_INTERNAL, and the message
// says so.
[[noreturn]] void throw_status(rl_status_t status, const rl_error_t& err, const std::string& who,
                               const char* what);
// Throws as throw_status unless the status is ok. Inline: it runs after
// every call, several times per step.
inline void require_ok(rl_status_t status, const rl_error_t& err, const std::string& who,
                       const char* what) {
  if (status != RL_STATUS_OK) [[unlikely]]
    throw_status(status, err, who, what);
}
const char* status_name(rl_status_t status);

}  // namespace rl::host
