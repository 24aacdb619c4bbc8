// rl/sdk/format.hpp — numbers as text, one way for plugins and host alike.
#pragma once

#include <charconv>
#include <cmath>
#include <string>

namespace rl::sdk {

// The shortest text that reads back as the same double (0.1, 1e-12, 100,
// 1048576), and "nan", "inf", "-inf".
inline std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

}  // namespace rl::sdk
