// RunPlots: plots/*.png of a results directory, drawn by render/plots.py
// (matplotlib, Agg backend) run as `/usr/bin/python3 <source root>/render/plots.py DIR`.
#pragma once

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

// Runs the plot script on `results_dir` (which holds summary.json,
// reference_raw.csv, reference.csv, dynamics.csv, replay.csv).
// @throws PlotError with python's stderr when it exits non-zero.
void RunPlots(const std::string& results_dir, const std::string& script = "");

// Runs `/usr/bin/python3 args...` with its output in `log` (removed after).
// @throws PlotError naming `what`, with the output, when it exits non-zero.
void RunPythonScript(const std::vector<std::string>& args, const std::string& log, const std::string& what);

}  // namespace odori
