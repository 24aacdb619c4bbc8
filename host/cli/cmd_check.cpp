// rlhost check FILE.so — conformance checks of every plugin in a library.
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <new>
#include <rl/host/check.hpp>
#include <rl/host/errors.hpp>

#include "commands.hpp"

namespace rl::cli {

int cmd_check(Args& args, const Globals&) {
  std::string file;
  host::check::Options options;
  bool quiet = false;
  unsigned timeout = 300;
  while (!args.done()) {
    if (auto v = args.option("--seed")) {
      options.seed = parse_count("--seed", *v);
    } else if (auto v = args.option("--steps")) {
      options.trajectory_steps = static_cast<int64_t>(parse_count("--steps", *v));
    } else if (auto v = args.option("--env")) {
      std::error_code e;
      if (!std::filesystem::is_regular_file(*v, e))
        throw host::UsageError("check: --env '" + *v + "' is not a file");
      options.env_libraries.push_back(v->find('/') == std::string::npos ? "./" + *v : *v);
    } else if (auto v = args.option("--set")) {
      const size_t eq = v->find('=');
      if (eq == std::string::npos || eq == 0)
        throw host::UsageError(
            "check: --set needs KEY=VALUE (e.g. --set policy_evaluation.policy=[0,1]), got '" + *v +
            "'");
      options.set.emplace_back(v->substr(0, eq), v->substr(eq + 1));
    } else if (auto v = args.option("--timeout")) {
      timeout = static_cast<unsigned>(parse_count("--timeout", *v));
    } else if (args.flag("--failures") || args.flag("-f")) {
      quiet = true;
    } else if (args.peek().rfind("-", 0) == 0) {
      throw host::UsageError(
          "check: unknown option '" + args.peek() +
          "' (--env ENV.so, --set KEY=VALUE, --seed N, --steps N, --timeout SECONDS, --failures)");
    } else if (file.empty()) {
      file = args.next();
    } else {
      throw host::UsageError("check takes one plugin library; also got '" + args.peek() + "'");
    }
  }
  if (file.empty()) throw host::UsageError("check needs a plugin library: rlhost check FILE.so");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw host::UsageError("check: '" + file + "' is not a file");
  // rlhost check x.so must not find some other x.so on the loader's path.
  if (file.find('/') == std::string::npos) file = "./" + file;

  std::printf("rlhost check %s (seed %llu)\n", file.c_str(),
              static_cast<unsigned long long>(options.seed));
  std::fflush(stdout);
  // The checks run in a child process, so that a plugin that crashes (or
  // hangs past the timeout) becomes a FAIL line instead of taking rlhost down.
  // The child notes its last line here, for the parent to name the plugin.
  struct LastLine {
    char scope[128];
    char check[128];
  };
  void* shared =
      mmap(nullptr, sizeof(LastLine), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shared == MAP_FAILED)
    throw host::UsageError(std::string("check: mmap failed: ") + std::strerror(errno));
  auto* last = new (shared) LastLine{"library", "(none)"};
  const pid_t child = fork();
  if (child < 0) throw host::UsageError(std::string("check: fork failed: ") + std::strerror(errno));
  if (child == 0) {
    if (timeout > 0) alarm(timeout);
    try {
      host::check::Report report;
      report.on_line = [quiet, last](const host::check::Line& line) {
        std::snprintf(last->scope, sizeof last->scope, "%s", line.scope.c_str());
        std::snprintf(last->check, sizeof last->check, "%s", line.check.c_str());
        if (quiet && line.verdict != host::check::Verdict::Fail) return;
        std::printf("%s\n", host::check::Report::format(line).c_str());
        std::fflush(stdout);  // the lines before a crash survive it
      };
      host::check::check_library(file, options, report);
      using host::check::Verdict;
      std::printf("%zu passed, %zu failed, %zu skipped: %s\n", report.count(Verdict::Pass),
                  report.count(Verdict::Fail), report.count(Verdict::Skip),
                  report.passed() ? "CONFORMS" : "DOES NOT CONFORM");
      std::fflush(stdout);
      _exit(report.passed() ? host::kExitPassed : host::kExitPluginFailed);
    } catch (const std::exception& e) {
      std::printf("FAIL [library] finished: the checker stopped: %s\nDOES NOT CONFORM\n", e.what());
      std::fflush(stdout);
      _exit(host::kExitPluginFailed);
    }
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  if (sig == SIGALRM)
    std::printf("FAIL [%s] finished: the check after %s did not finish within %u s (--timeout)\n",
                last->scope, last->check, timeout);
  else
    std::printf(
        "FAIL [%s] finished: the plugin crashed the check process (signal %d, %s) in the "
        "check after %s\n",
        last->scope, sig, strsignal(sig), last->check);
  std::printf("DOES NOT CONFORM\n");
  return host::kExitPluginFailed;
}

}  // namespace rl::cli
