// CliArgs: the `odori` command line parsed into a value (no work is done
// here; main.cc hands it to experiment/). DESIGN.md §3 lists the contract:
//   odori run EXPERIMENT.yaml [--out DIR] [--set key=value]... [--no-render] [--quick]
//   odori retarget CLIP.bvh --out DIR [--trim S] [--model MJCF]
//   odori render RESULTS_DIR [--camera NAME] [--width W --height H]
//   odori model-info MJCF
//   odori export RESULTS_DIR --format hrpsys|csv --out DIR [--force]
//   odori sweep SWEEP.yaml [--backend local|slurm] [-j N] [--dry-run] [--collect]
//               [--out DIR] [--set key=value]... [--no-render] [--quick]
//   odori --help | odori help [COMMAND]
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/error.h"
#include "experiment/config.h"

namespace odori {

// A malformed command line (exit status 2); the message names the argument.
class UsageError : public InputError {
 public:
  explicit UsageError(const std::string& message) : InputError("usage", message) {}
};

enum class Command { kHelp, kRun, kRetarget, kRender, kModelInfo, kExport, kSweep };

enum class SweepBackend { kLocal, kSlurm };

struct CliArgs {
  Command command = Command::kHelp;
  std::string help_topic;                 // help: the command asked about, "" = all
  std::string target;                     // EXPERIMENT.yaml | CLIP.bvh | RESULTS_DIR | MJCF
  std::optional<std::string> out;         // --out DIR
  std::vector<ConfigOverride> overrides;  // --set key=value, in order
  bool no_render = false;                 // --no-render
  bool quick = false;                     // --quick
  std::optional<double> trim_s;           // retarget --trim S [s]
  std::optional<std::string> model;       // retarget --model MJCF
  std::optional<std::string> camera;      // render --camera NAME
  std::optional<int> width, height;       // render --width W --height H [px]
  std::string format;                     // export --format hrpsys|csv
  bool force = false;                     // export --force
  SweepBackend backend = SweepBackend::kLocal;  // sweep --backend
  std::optional<int> jobs;                // sweep -j N / --jobs N (local backend)
  bool dry_run = false;                   // sweep --dry-run (slurm: print the script)
  bool collect = false;                   // sweep --collect (gather finished cells)
};

// Parses the arguments after the program name. @throws UsageError naming
// the offending argument (unknown command or option, missing value, a
// non-number, a missing positional argument).
CliArgs ParseCliArgs(const std::vector<std::string>& args);

// Usage text for `topic` ("" = every command).
std::string HelpText(const std::string& topic = "");

}  // namespace odori
