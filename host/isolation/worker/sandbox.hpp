// sandbox.hpp — the measures rlworker takes before it loads untrusted code.
// Each returns a line for the list of protections in force, or records why
// it could not be applied.
#pragma once

#include <rl/isolation/limits.hpp>
#include <string>
#include <vector>

namespace rl::isolation::sandbox {

struct Report {
  std::vector<std::string> in_force;  // "seccomp filter: ...", "user namespace", ...
  std::vector<std::string> missing;   // what the kernel refused, and why
  void ok(std::string s) { in_force.push_back(std::move(s)); }
  void fail(const std::string& what, int err);
};

// Closes every descriptor from `first` on.
void close_fds_from(int first);
// Drops to `uid` (and gid = uid) when running as root; no-op otherwise.
void drop_user(unsigned uid, Report& r);
// Unshares user, PID, network, mount, IPC and UTS namespaces where allowed.
// Returns true when a new PID namespace was made (the next fork is its init).
bool unshare_namespaces(Report& r);
// In a new mount namespace: everything read-only, and private size-capped
// tmpfs scratch on /tmp, /var/tmp and /dev/shm.
void private_filesystem(uint64_t file_bytes, Report& r);
// no_new_privs and an empty capability set.
void drop_privileges(Report& r);
// setrlimit: CPU, AS, NOFILE, NPROC, FSIZE, CORE = 0.
void set_limits(const Limits& limits, Report& r);
// Installs the SIGSYS trap handler (which reports to `init_pid`) and loads
// the seccomp filter.
void install_seccomp(Report& r, int init_pid);

}  // namespace rl::isolation::sandbox
