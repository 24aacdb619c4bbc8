// rl/host/processes.hpp — tasks run in child processes, a few at a time.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace rl::host {

// Runs task(i) for every i in [0, count), at most `jobs` at a time, each in
// a child process made by fork() (so the task sees this process's memory as
// it was, and what it does there stays there; it reports through files and
// its return value, the child's exit status, 0 to 255). done(i, status) is
// called here as each child ends, in the order they end; a child killed by
// a signal has status 128 + the signal. After the first nonzero status no
// new task starts; those running are waited for. Returns every status (-1:
// never started).
std::vector<int> run_in_child_processes(size_t count, unsigned jobs,
                                        const std::function<int(size_t)>& task,
                                        const std::function<void(size_t, int)>& done);

}  // namespace rl::host
