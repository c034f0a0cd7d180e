#include "experiment/plots.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "experiment/config.h"

extern char** environ;

namespace odori {

void RunPlots(const std::string& results_dir, const std::string& script) {
  const std::string program = script.empty() ? SourceRoot() + "/render/plots.py" : script;
  const std::string log = results_dir + "/.plots.log";

  // stdout and stderr of python go to a log read back on failure
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<std::string> args = {kPythonProgram, program, results_dir};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawn = posix_spawn(&pid, kPythonProgram, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn != 0) throw PlotError(std::string("plots: cannot start ") + kPythonProgram + ": " + std::strerror(spawn));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }

  std::ifstream in(log);
  std::stringstream output;
  output << in.rdbuf();
  std::error_code ignored;
  std::filesystem::remove(log, ignored);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string code = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status)) : "killed by a signal";
    throw PlotError("plots: " + std::string(kPythonProgram) + " " + program + " failed (" + code + "):\n" + output.str());
  }
}

}  // namespace odori
