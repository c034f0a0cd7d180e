// RunExportCommand: `odori export RESULTS_DIR --format hrpsys|csv --out DIR`
// (issue #16): a finished, certified run as files a real robot's software
// plays (hrpsys-base SequencePlayer patterns) or as a whole-body CSV.
#pragma once

#include <string>
#include <vector>

namespace odori {

struct ExportCommandOptions {
  std::string results_dir;  // a finished `odori run` results directory
  std::string format;       // "hrpsys" or "csv" (the CLI checks the name)
  std::string out_dir;      // created on demand
  bool force = false;       // --force: export a failing run, marked as such
};

struct ExportOutcome {
  bool exported = false;             // false: refused (exit 1), see reasons
  bool forced = false;               // exported although the run fails
  std::vector<std::string> reasons;  // why the run fails (verdict reasons, uncertified limits)
  std::vector<std::string> files;    // paths written
};

// Reads RESULTS_DIR/summary.json and spline.json and writes the pattern.
// A run that does not pass with every limit certified is refused unless
// options.force. @throws ConfigError naming the file for a missing or
// malformed results directory.
ExportOutcome RunExportCommand(const ExportCommandOptions& options);

}  // namespace odori
