#include "experiment/plots.h"

#include <filesystem>
#include <stdexcept>

#include "experiment/config.h"
#include "experiment/subprocess.h"

namespace odori {

void RunPlots(const std::string& results_dir, const std::string& script) {
  const std::string program = script.empty() ? SourceRoot() + "/render/plots.py" : script;
  RunPythonScript({program, results_dir}, results_dir + "/.plots.log", "plots");
}

void RunPythonScript(const std::vector<std::string>& args, const std::string& log, const std::string& what) {
  // stdout and stderr of python go to a log read back on failure
  std::vector<std::string> argv = {kPythonProgram};
  argv.insert(argv.end(), args.begin(), args.end());
  int code = 0;
  try {
    code = WaitFor(SpawnLogged(argv, log));
  } catch (const std::runtime_error& e) {
    throw PlotError(what + ": " + e.what());
  }
  const std::string output = ReadLogTail(log);
  std::error_code ignored;
  std::filesystem::remove(log, ignored);
  if (code != 0) {
    const std::string how = code > 0 ? "exit status " + std::to_string(code) : "killed by a signal";
    throw PlotError(what + ": " + std::string(kPythonProgram) + " " + args[0] + " failed (" + how + "):\n" + output);
  }
}

}  // namespace odori
