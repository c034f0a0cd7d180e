#include "experiment/plots.h"

#include <signal.h>

#include <filesystem>
#include <stdexcept>
#include <utility>

#include "experiment/config.h"
#include "experiment/subprocess.h"

namespace odori {

PythonScript::PythonScript(const std::vector<std::string>& args, std::string log, std::string what)
    : script_(args.empty() ? "" : args[0]), log_(std::move(log)), what_(std::move(what)) {
  // stdout and stderr of python go to a log read back on failure
  std::vector<std::string> argv = {kPythonProgram};
  argv.insert(argv.end(), args.begin(), args.end());
  try {
    pid_ = SpawnLogged(argv, log_);
  } catch (const std::runtime_error& e) {
    throw PlotError(what_ + ": " + e.what());
  }
}

PythonScript::PythonScript(PythonScript&& other) noexcept
    : script_(std::move(other.script_)), log_(std::move(other.log_)), what_(std::move(other.what_)), pid_(other.pid_) {
  other.pid_ = -1;
}

PythonScript::~PythonScript() {
  if (pid_ <= 0) return;
  kill(pid_, SIGKILL);
  WaitFor(pid_);
  std::error_code ignored;
  std::filesystem::remove(log_, ignored);
}

void PythonScript::Finish() {
  const int code = WaitFor(pid_);
  pid_ = -1;
  const std::string output = ReadLogTail(log_);
  std::error_code ignored;
  std::filesystem::remove(log_, ignored);
  if (code != 0) {
    const std::string how = code > 0 ? "exit status " + std::to_string(code) : "killed by a signal";
    throw PlotError(what_ + ": " + std::string(kPythonProgram) + " " + script_ + " failed (" + how + "):\n" + output);
  }
}

PythonScript StartPlots(const std::string& results_dir, const std::string& script) {
  const std::string program = script.empty() ? SourceRoot() + "/render/plots.py" : script;
  return PythonScript({program, results_dir}, results_dir + "/.plots.log", "plots");
}

void RunPlots(const std::string& results_dir, const std::string& script) { StartPlots(results_dir, script).Finish(); }

void RunPythonScript(const std::vector<std::string>& args, const std::string& log, const std::string& what) {
  PythonScript(args, log, what).Finish();
}

}  // namespace odori
