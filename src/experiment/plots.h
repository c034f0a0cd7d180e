// RunPlots: plots/*.png of a results directory, drawn by render/plots.py
// (matplotlib, Agg backend) run as `/usr/bin/python3 <source root>/render/plots.py DIR`.
#pragma once

#include <sys/types.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "base/error.h"

namespace odori {

// The plot program failed: the message carries its exit status and stderr.
// An internal error (exit 3).
class PlotError : public Error {
 public:
  explicit PlotError(const std::string& message) : Error(kExitInternal, "internal error (plots: /usr/bin/python3 with matplotlib failed)", message) {}
};

inline constexpr char kPythonProgram[] = "/usr/bin/python3";

// `/usr/bin/python3 args...` running in the background, its output in `log`
// (removed after): the pipeline draws the plots while it renders the video.
class PythonScript {
 public:
  // Starts it. @throws PlotError naming `what` when python cannot start.
  PythonScript(const std::vector<std::string>& args, std::string log, std::string what);
  // One never finished (an exception in between) is killed and reaped.
  ~PythonScript();
  PythonScript(PythonScript&& other) noexcept;
  PythonScript& operator=(PythonScript&&) = delete;
  // Waits for it. @throws PlotError naming `what`, with the output, when it
  // exits non-zero.
  void Finish();

 private:
  std::string script_, log_, what_;
  pid_t pid_ = -1;
};

// Starts the plot script on `results_dir` (which holds summary.json,
// reference_raw.csv, reference.csv, dynamics.csv, replay.csv); Finish() it.
PythonScript StartPlots(const std::string& results_dir, const std::string& script = "");

// StartPlots and Finish. @throws PlotError with python's stderr when it
// exits non-zero.
void RunPlots(const std::string& results_dir, const std::string& script = "");

// Runs `/usr/bin/python3 args...` to the end, as PythonScript.
void RunPythonScript(const std::vector<std::string>& args, const std::string& log, const std::string& what);

}  // namespace odori
