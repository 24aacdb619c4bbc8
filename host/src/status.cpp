#include <cstring>
#include <rl/host/errors.hpp>
#include <rl/host/status.hpp>
#include <rl/host/validate.hpp>

namespace rl::host {

const char* status_name(rl_status_t status) {
  switch (status) {
    case RL_STATUS_OK:
      return "ok";
    case RL_STATUS_INVALID_ARGUMENT:
      return "invalid argument";
    case RL_STATUS_CALL_ORDER:
      return "call order";
    case RL_STATUS_UNSUPPORTED:
      return "unsupported";
    case RL_STATUS_BUFFER_TOO_SMALL:
      return "buffer too small";
    case RL_STATUS_IO:
      return "i/o";
    case RL_STATUS_INTERNAL:
      return "internal";
  }
  return "unknown status";
}

void throw_status(rl_status_t status, const rl_error_t& err, const std::string& who,
                  const char* what) {
  std::string msg(err.message, strnlen(err.message, sizeof err.message));
  if (msg.empty()) msg = "(no message)";
  if (!validate::known_status(status))  // the ABI: an unknown status means internal
    throw PluginError(who + ": " + what + " failed (internal; " +
                      validate::unknown_status_note(status) + "): " + msg);
  throw PluginError(who + ": " + what + " failed (" + status_name(status) + "): " + msg);
}

}  // namespace rl::host
