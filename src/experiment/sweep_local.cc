#include "experiment/sweep_local.h"

#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>
#include <ostream>
#include <stdexcept>

#include "experiment/number_format.h"
#include "experiment/subprocess.h"

namespace odori {

int RunLocalPool(const SweepFolder& folder, const std::vector<LocalJob>& list, int jobs, std::ostream& log) {
  using Clock = std::chrono::steady_clock;
  struct Running {
    size_t index;
    Clock::time_point start;
  };
  std::map<pid_t, Running> running;
  size_t next = 0, ended = 0;
  int errors = 0;
  while (ended < list.size()) {
    while (next < list.size() && static_cast<int>(running.size()) < jobs) {
      const LocalJob& job = list[next];
      folder.MarkStarted(job.cell, job.command);
      const pid_t pid = SpawnLogged(job.command, folder.LogFile(job.cell, "log"));
      running[pid] = Running{next++, Clock::now()};
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("sweep: waitpid: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not a cell of ours
    const LocalJob& job = list[it->second.index];
    const double seconds = std::chrono::duration<double>(Clock::now() - it->second.start).count();
    running.erase(it);
    const int code = ExitCode(status);
    folder.MarkEnded(job.cell, code);
    ++ended;
    if (code != 0 && code != 1) ++errors;
    const std::string what = code == 0 ? "pass" : code == 1 ? "fail" : code < 0 ? "killed by signal " + std::to_string(-code)
                                                                              : "exit " + std::to_string(code);
    log << "odori: sweep: [" << ended << "/" << list.size() << "] " << job.cell << ": " << what << " ("
        << FormatFixed(seconds, 1) << " s)\n"
        << std::flush;
  }
  return errors;
}

}  // namespace odori
