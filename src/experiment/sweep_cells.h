// A sweep's folder on disk (results/<sweep>/ by default):
//   .odori-sweep           marker: odori wrote this folder (never replaced
//                          whole: cells are added and re-run inside it)
//   <cell>/                each cell's results directory (odori run --out)
//   logs/<cell>.cmd        the cell's command line (without the program), as run
//   logs/<cell>.log        its stdout and stderr
//   logs/<cell>.exit       its exit status, written when it ended
//   sweep.csv heatmap.png index.html    the collected results
//   slurm/sweep.sbatch slurm/job_id     the Slurm backend's job
// Both backends write the same files, so --collect reads them alike.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "experiment/sweep_spec.h"

namespace odori {

inline constexpr const char* kSweepMarker = ".odori-sweep";

// What a cell is, as its files say.
enum class CellStatus {
  kPass,     // ran to the verdict pass (exit 0)
  kFail,     // ran to the verdict fail (exit 1)
  kError,    // did not run: exit 2 (bad input), 3 (internal) or a signal
  kPending,  // not started, still running, or its files are incomplete
  kStale,    // finished, but with another command line than this sweep's
};
const char* CellStatusName(CellStatus status);

struct CellState {
  CellStatus status = CellStatus::kPending;
  std::optional<int> exit_status;  // logs/<cell>.exit; negative = killed by that signal
  std::string message;             // the error line of the log (kError)
};

class SweepFolder {
 public:
  enum class Mode {
    kCreate,     // create `dir` (and logs/) with the marker when missing
    kMustExist,  // --collect: the folder must be there
    kCheckOnly,  // --dry-run: check the path, create nothing
  };
  // Opens the sweep folder `dir`. @throws OutputDirError for an existing
  // folder odori did not write (not empty and no marker), a file, a symbolic
  // link or the current directory, and (kMustExist) a missing folder.
  static SweepFolder Open(const std::string& dir, Mode mode);

  const std::string& path() const { return path_; }
  std::string CellDir(const std::string& cell) const;  // absolute
  std::string LogFile(const std::string& cell, const char* extension) const;  // logs/<cell>.<extension>

  // The command of `cell`: `odori run` with its overrides and run modes.
  // `program` is argv[0], the rest is what logs/<cell>.cmd records.
  std::vector<std::string> CellCommand(const std::string& program, const SweepCell& cell, bool quick,
                                       bool no_render) const;

  // Records the command and clears the previous exit status: the cell starts.
  void MarkStarted(const std::string& cell, const std::vector<std::string>& command) const;
  // Writes logs/<cell>.exit (via a temporary file and a rename).
  void MarkEnded(const std::string& cell, int exit_status) const;
  // The cell's state; `command` is the one this sweep would run now.
  CellState State(const std::string& cell, const std::vector<std::string>& command) const;

 private:
  explicit SweepFolder(std::string path) : path_(std::move(path)) {}
  std::string path_;
};

// `words` as one POSIX shell command line (each word single-quoted when it
// needs to be). logs/<cell>.cmd and the sbatch script use it.
std::string ShellQuoted(const std::vector<std::string>& words);

}  // namespace odori
