// rl/isolation/limits.hpp — what an isolated agent may use, and how its run ended.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rl::isolation {

// Resource limits of one agent worker. Zero means "no limit" for the wall
// deadlines; the rlimits are always applied.
struct Limits {
  double call_seconds = 10.0;          // wall-clock deadline of each ABI call (and of loading)
  double run_seconds = 600.0;          // wall-clock deadline of the whole run
  double cpu_seconds = 600.0;          // CPU budget (RLIMIT_CPU; SIGKILL one second later)
  uint64_t memory_bytes = 2ull << 30;  // address space (RLIMIT_AS)
  uint64_t file_bytes = 64ull << 20;   // largest file it may write (RLIMIT_FSIZE)
  uint64_t open_files = 64;            // RLIMIT_NOFILE
  uint64_t processes = 32;             // RLIMIT_NPROC (its own uid, so only its processes count)
  uint64_t output_bytes = 1ull << 20;  // stdout + stderr together
};

// How an isolated run ended, most severe first: the host's own failure,
// then the limits the agent ran into, then what it did wrong while running,
// then a library that would not load. A run that meets several keeps the
// most severe (worse()).
enum class Verdict {
  internal_error,      // the host's own machinery failed
  time_limit,          // wall deadline while busy, or the CPU budget
  idle_limit,          // wall deadline while using little CPU
  memory_limit,        // allocation beyond the memory cap
  output_limit,        // too much on stdout/stderr, or a file beyond the size cap
  security_violation,  // a forbidden system call (seccomp)
  runtime_error,       // a crash, a signal or an exit
  protocol_error,      // a malformed reply, a NaN/Inf or out-of-space action
  load_error,          // not a loadable plugin (entry symbol, ABI, dependency)
  ok
};

std::string_view verdict_name(Verdict v);

// Keeps the more severe of two verdicts (the earlier in the enum).
inline Verdict worse(Verdict a, Verdict b) {
  return static_cast<int>(a) < static_cast<int>(b) ? a : b;
}

// The record of one worker's life.
struct Outcome {
  Verdict verdict = Verdict::ok;
  std::string message;                   // what happened, for a person
  double cpu_seconds = 0;                // user + system CPU of the worker (and children it reaped)
  double wall_seconds = 0;               // from spawn to the end
  uint64_t peak_memory_bytes = 0;        // peak resident set
  int signal = 0;                        // the signal that ended the worker, or 0
  int exit_code = -1;                    // its exit code when it exited, or -1
  std::string output_tail;               // the last bytes it wrote to stdout/stderr
  std::vector<std::string> protections;  // the sandbox measures that were in force
};

}  // namespace rl::isolation
