// worker.hpp — the three processes of rlworker.
//   outer (started by the host, own session): drops the user, unshares the
//     namespaces, forks the init and waits for it;
//   init (pid 1 of the new PID namespace, trusted): captures the server's
//     output, counts it, receives SIGSYS-trap reports, reaps, and tells the
//     host how the server ended; when it exits the kernel kills everything
//     left in the namespace;
//   server (pid 2): sets the rlimits and the seccomp filter, loads the plugin
//     and serves the calls.
// Descriptors and exit codes: ../src/worker_contract.hpp.
#pragma once

#include "../src/wire.hpp"
#include "../src/worker_contract.hpp"
#include "sandbox.hpp"

namespace rl::isolation::worker {

[[noreturn]] void run_init(wire::Config& config, sandbox::Report& report, bool pid_namespace);
[[noreturn]] void run_server(wire::Config& config, sandbox::Report& report, int init_pid);

}  // namespace rl::isolation::worker
