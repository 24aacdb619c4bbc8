#include <cmath>
#include <rl/host/errors.hpp>
#include <rl/host/spaces.hpp>
#include <sstream>

namespace rl::host {

void validate_space(const rl_space_t& s, const std::string& who, const char* which) {
  const std::string w = who + ": " + which + " space ";
  if (s.kind == RL_SPACE_DISCRETE) {
    if (s.n == 0) throw PluginError(w + "is discrete with n = 0");
    if (s.size != 1) throw PluginError(w + "is discrete but its size is not 1");
    return;
  }
  if (s.kind != RL_SPACE_BOX)
    throw PluginError(w + "has kind " + std::to_string(s.kind) + ", which this host does not know");
  if (s.rank == 0 || s.rank > RL_SPACE_MAX_RANK) throw PluginError(w + "has an invalid rank");
  uint64_t size = 1;
  for (uint32_t i = 0; i < s.rank; ++i) size *= s.shape[i];
  if (size == 0 || size != s.size)
    throw PluginError(w + "has a size that does not match its shape");
  if (s.low == nullptr || s.high == nullptr) throw PluginError(w + "has no bounds");
  for (uint64_t i = 0; i < s.size; ++i)
    if (std::isnan(s.low[i]) || std::isnan(s.high[i]) || s.low[i] > s.high[i])
      throw PluginError(w + "has bounds with low > high or NaN at index " + std::to_string(i));
}

std::string describe_space(const rl_space_t& s) {
  std::ostringstream out;
  if (s.kind == RL_SPACE_DISCRETE) {
    out << "discrete(" << s.n << ")";
    return out.str();
  }
  out << "box[";
  for (uint32_t i = 0; i < s.rank; ++i) out << (i ? "x" : "") << s.shape[i];
  out << "]";
  bool uniform = true;
  for (uint64_t i = 1; i < s.size; ++i)
    uniform = uniform && s.low[i] == s.low[0] && s.high[i] == s.high[0];
  if (uniform) {
    out << " in [" << s.low[0] << ", " << s.high[0] << "]";
  } else {
    out << " low (";
    for (uint64_t i = 0; i < s.size; ++i) out << (i ? ", " : "") << s.low[i];
    out << ") high (";
    for (uint64_t i = 0; i < s.size; ++i) out << (i ? ", " : "") << s.high[i];
    out << ")";
  }
  return out.str();
}

}  // namespace rl::host
