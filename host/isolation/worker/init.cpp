// The init of the worker's PID namespace: supervises the server (pid 2).
#include "../src/futex.hpp"
#include "worker.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/signalfd.h>
#include <sys/wait.h>
#include <unistd.h>

namespace rl::isolation::worker {

namespace {

void on_signal(int) {}  // only so that pid 1 accepts the signal; read via signalfd

constexpr size_t kTail = 2048;

struct Output {
  uint64_t bytes = 0;
  std::string tail;
  void add(const char* p, size_t n) {
    bytes += n;
    tail.append(p, n);
    if (tail.size() > 2 * kTail) tail.erase(0, tail.size() - kTail);
  }
};

}  // namespace

void run_init(wire::Config& config, sandbox::Report& report, bool pid_namespace) {
  if (!pid_namespace) ::prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0);
  // Map the call block so the host can be woken the moment the server dies.
  void* shm = ::mmap(nullptr, sizeof(wire::CallBlock), PROT_READ | PROT_WRITE, MAP_SHARED, kShmFd, 0);
  auto* block = shm == MAP_FAILED ? nullptr : static_cast<wire::CallBlock*>(shm);

  int out[2];
  if (::pipe2(out, O_CLOEXEC) != 0) ::_exit(94);
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = &on_signal;
  ::sigaction(SIGUSR1, &sa, nullptr);
  sigset_t mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGUSR1);
  sigaddset(&mask, SIGCHLD);
  ::sigprocmask(SIG_BLOCK, &mask, nullptr);
  const int sfd = ::signalfd(-1, &mask, SFD_CLOEXEC | SFD_NONBLOCK);

  const pid_t server = ::fork();
  if (server < 0) ::_exit(95);
  if (server == 0) {
    ::sigprocmask(SIG_UNBLOCK, &mask, nullptr);
    std::signal(SIGUSR1, SIG_DFL);
    const int devnull = ::open("/dev/null", O_RDONLY);
    ::dup2(devnull, 0);
    ::dup2(out[1], 1);
    ::dup2(out[1], 2);
    ::close(kStatusFd);
    sandbox::close_fds_from(kPluginFd + 1);
    run_server(config, report, pid_namespace ? 1 : static_cast<int>(::getppid()));
  }
  ::close(out[1]);
  ::close(kControlFd);
  ::close(kPluginFd);
  ::fcntl(out[0], F_SETFL, O_NONBLOCK);

  Output output;
  wire::ExitReport rep;
  bool output_open = true;
  bool done = false;
  char buffer[65536];
  while (!done) {
    pollfd fds[3] = {{out[0], static_cast<short>(output_open ? POLLIN : 0), 0},
                     {sfd, POLLIN, 0},
                     {kStatusFd, POLLIN, 0}};
    if (::poll(fds, 3, 200) < 0 && errno != EINTR) break;
    if (fds[0].revents & (POLLIN | POLLHUP)) {
      const ssize_t n = ::read(out[0], buffer, sizeof buffer);
      if (n > 0) {
        output.add(buffer, static_cast<size_t>(n));
        if (output.bytes > config.limits.output_bytes && !rep.output_exceeded) {
          rep.output_exceeded = true;
          ::kill(server, SIGKILL);
        }
      } else if (n == 0) {
        output_open = false;
      }
    }
    if (fds[1].revents & POLLIN) {
      signalfd_siginfo si;
      while (::read(sfd, &si, sizeof si) == static_cast<ssize_t>(sizeof si)) {
        if (si.ssi_signo == SIGUSR1 && si.ssi_code == SI_QUEUE && rep.violation_syscall < 0) {
          rep.violation_syscall = si.ssi_int;
          ::kill(server, SIGKILL);
        }
      }
    }
    if (fds[2].revents & (POLLIN | POLLHUP | POLLERR)) {
      // The host asks us to stop (or is gone).
      ::kill(server, SIGKILL);
      char c;
      if (::read(kStatusFd, &c, 1) <= 0) fds[2].fd = -1;
    }
    // Reap: the server, and any orphan of the namespace.
    for (;;) {
      int status = 0;
      rusage ru{};
      const pid_t pid = ::wait4(-1, &status, WNOHANG, &ru);
      if (pid <= 0) break;
      if (pid != server) continue;
      rep.exited = WIFEXITED(status);
      rep.code = rep.exited ? WEXITSTATUS(status) : -1;
      rep.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
      rep.cpu_seconds = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                        static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-6;
      rep.peak_rss_bytes = static_cast<uint64_t>(ru.ru_maxrss) * 1024;
      done = true;
    }
  }
  // What is already in the pipe still counts.
  for (ssize_t n; output_open && (n = ::read(out[0], buffer, sizeof buffer)) > 0;)
    output.add(buffer, static_cast<size_t>(n));
  if (output.bytes > config.limits.output_bytes) rep.output_exceeded = true;
  rep.output_bytes = output.bytes;
  rep.output_tail = output.tail.size() > kTail ? output.tail.substr(output.tail.size() - kTail) : output.tail;
  wire::send_frame(kStatusFd, wire::Msg::exit_report, wire::encode_exit_report(rep));
  if (block != nullptr) futex_wake(&block->response);
  // Without a PID namespace, take every process of our (unique) uid with us.
  if (!pid_namespace && ::getuid() != 0) ::kill(-1, SIGKILL);
  ::_exit(0);
}

}  // namespace rl::isolation::worker
