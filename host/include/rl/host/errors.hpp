// rl/host/errors.hpp — the host's error kinds, each with its exit status.
#pragma once

#include <stdexcept>
#include <string>

namespace rl::host {

// Exit statuses of `rlhost`.
enum ExitStatus : int {
  kExitPassed = 0,  // all expectations met
  kExitExpectationFailed = 1,
  kExitUsage = 2,         // bad command line or bad scenario
  kExitPluginFailed = 3,  // load error, error status, invalid action
  kExitHalted = 4         // --halt-after: stopped at a checkpoint; continue with --resume
};

// Bad command line, or a scenario that cannot run as written.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A scenario that is well-formed but cannot run as written: a plugin refused
// its parameters, an expectation cannot hold or names a figure the run will
// not have, nothing to run. Exit 2 like any UsageError; rlhost grade's
// verdict for it is scenario_error.
class ScenarioError : public UsageError {
 public:
  using UsageError::UsageError;
};

// A plugin could not be loaded or returned an error.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// create_env or create_agent returned RL_STATUS_INVALID_ARGUMENT: the plugin
// refused its parameters (or the spaces it was given). The runner turns it
// into a UsageError naming the scenario's table; elsewhere it stays a
// PluginError.
class ParamsRefused : public PluginError {
 public:
  using PluginError::PluginError;
};

}  // namespace rl::host
