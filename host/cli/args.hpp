// A small command-line reader: options with values, flags, positionals.
#pragma once

#include <optional>
#include <rl/host/scenario.hpp>
#include <string>
#include <vector>

namespace rl::cli {

class Args {
 public:
  Args(int argc, char** argv, int first);
  bool done() const { return i_ >= args_.size(); }
  const std::string& peek() const { return args_[i_]; }
  std::string next() { return args_[i_++]; }
  // If the next argument is `name` (or `name=value`), consumes it and returns
  // its value; throws UsageError when the value is missing.
  std::optional<std::string> option(const std::string& name);
  bool flag(const std::string& name);

 private:
  std::vector<std::string> args_;
  size_t i_ = 0;
};

// Parses a non-negative integer option value, naming the option on error.
uint64_t parse_count(const std::string& option, const std::string& value);

// --jobs N: an integer in [1, 256].
unsigned parse_jobs(const std::string& value);
// --seeds N: the override train.seeds = [1, 2, ..., N].
host::Override seeds_override(const std::string& value);

}  // namespace rl::cli
