#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <rl/host/errors.hpp>
#include <rl/host/processes.hpp>

namespace rl::host {

std::vector<int> run_in_child_processes(size_t count, unsigned jobs,
                                        const std::function<int(size_t)>& task,
                                        const std::function<void(size_t, int)>& done) {
  std::vector<int> status(count, -1);
  std::map<pid_t, size_t> running;
  size_t next = 0;
  bool failed = false;
  while (next < count || !running.empty()) {
    while (!failed && next < count && running.size() < std::max(1u, jobs)) {
      std::fflush(nullptr);  // nothing buffered here is written twice
      const pid_t pid = ::fork();
      if (pid < 0) {
        failed = true;
        if (running.empty())
          throw PluginError(std::string("cannot start a process: ") + std::strerror(errno));
        break;
      }
      if (pid == 0) {
        int code = 3;
        try {
          code = task(next);
        } catch (...) {
          code = 3;  // the task reports its own errors; this is a last resort
        }
        std::fflush(nullptr);
        ::_exit(code);
      }
      running[pid] = next++;
    }
    if (running.empty()) break;
    int raw = 0;
    const pid_t pid = ::waitpid(-1, &raw, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw PluginError(std::string("waiting for a child process: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    const size_t i = it->second;
    running.erase(it);
    status[i] = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + (WIFSIGNALED(raw) ? WTERMSIG(raw) : 0);
    if (status[i] != 0) failed = true;
    if (done) done(i, status[i]);
  }
  return status;
}

}  // namespace rl::host
