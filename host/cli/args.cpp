#include "args.hpp"

#include <charconv>
#include <rl/host/errors.hpp>

namespace rl::cli {

Args::Args(int argc, char** argv, int first) {
  for (int i = first; i < argc; ++i) args_.emplace_back(argv[i]);
}

std::optional<std::string> Args::option(const std::string& name) {
  if (done()) return std::nullopt;
  const std::string& a = args_[i_];
  if (a == name) {
    if (i_ + 1 >= args_.size()) throw host::UsageError(name + " needs a value");
    i_ += 2;
    return args_[i_ - 1];
  }
  if (a.rfind(name + "=", 0) == 0) {
    ++i_;
    return a.substr(name.size() + 1);
  }
  return std::nullopt;
}

bool Args::flag(const std::string& name) {
  if (!done() && args_[i_] == name) {
    ++i_;
    return true;
  }
  return false;
}

uint64_t parse_count(const std::string& option, const std::string& value) {
  uint64_t x = 0;
  const auto r = std::from_chars(value.data(), value.data() + value.size(), x);
  if (r.ec != std::errc() || r.ptr != value.data() + value.size())
    throw host::UsageError(option + " needs a non-negative integer, got '" + value + "'");
  return x;
}

unsigned parse_jobs(const std::string& value) {
  const uint64_t n = parse_count("--jobs", value);
  if (n == 0 || n > 256) throw host::UsageError("--jobs needs a number in [1, 256], got " + value);
  return static_cast<unsigned>(n);
}

host::Override seeds_override(const std::string& value) {
  const uint64_t n = parse_count("--seeds", value);
  if (n == 0) throw host::UsageError("--seeds needs at least 1");
  std::string list = "[";
  for (uint64_t i = 1; i <= n; ++i) list += (i > 1 ? ", " : "") + std::to_string(i);
  return {"train.seeds", list + "]"};
}

}  // namespace rl::cli
