// worker_contract.hpp — what the host (process.cpp) and rlworker agree on
// besides the messages of wire.hpp: the descriptors the worker is started
// with, and the exit codes with which the worker's own code ends a process.
#pragma once

namespace rl::isolation::worker {

// Descriptors: 3 control socket, 4 shared memory, 5 status socket (init
// only), 6 the plugin file.
constexpr int kControlFd = 3, kShmFd = 4, kStatusFd = 5, kPluginFd = 6;

// Exit codes of the worker's processes. Any other code is the plugin's own
// (it called exit), and the host reports it as given.
enum WorkerExit : int {
  kExitClean = 0,        // done: inspected, destroyed, or create failed (and was reported)
  kExitNoConfig = 90,    // outer: the host's first message was not a configuration
  kExitBadConfig = 91,   // outer: the configuration did not decode
  kExitForkInit = 92,    // outer: the init could not be forked
  kExitInitKilled = 93,  // outer: the init was killed by a signal
  kExitPipe = 94,        // init: no pipe for the server's output
  kExitForkServer = 95,  // init: the server could not be forked
  kExitSendFailed = 96,  // server: a message to the host could not be sent
  kExitMapFailed = 97,   // server: the shared memory could not be mapped
  kExitProtocol = 98,    // server: the host sent something other than the message due
};

}  // namespace rl::isolation::worker
