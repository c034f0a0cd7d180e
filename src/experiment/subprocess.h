// Child processes of odori (the plot script, the cells of a sweep): started
// with posix_spawn, stdout and stderr into one log file, reaped by pid.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace odori {

// Starts argv[0] (an absolute path) with `argv`, stdout and stderr written
// to `log_path` (truncated). Returns the child's pid.
// @throws std::runtime_error naming the program when it cannot be started.
pid_t SpawnLogged(const std::vector<std::string>& argv, const std::string& log_path);

// How a child ended: its exit status, or -signal when a signal killed it.
int ExitCode(int wait_status);

// Waits for `pid` (retrying on EINTR) and returns ExitCode of its status.
int WaitFor(pid_t pid);

// The text of `log_path`, at most `max_bytes` from its end ("" when absent).
std::string ReadLogTail(const std::string& log_path, size_t max_bytes = 1 << 16);

}  // namespace odori
