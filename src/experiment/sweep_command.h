// RunSweepCommand: `odori sweep SWEEP.yaml` (issue #16). Reads the sweep
// (sweep_spec.h), checks every cell's config before any work, runs the cells
// not yet finished with this command line (local pool, or one Slurm job
// array), and collects sweep.csv, heatmap.png and index.html.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "experiment/config.h"

namespace odori {

struct SweepCommandOptions {
  std::string sweep_file;
  std::optional<std::string> out_dir;     // default results/<sweep name>
  bool slurm = false;                     // --backend slurm (else local)
  int jobs = 0;                           // local: cells at once; 0 = the number of cores
  bool dry_run = false;                   // slurm: print the script, submit nothing
  bool collect = false;                   // only gather what the cells wrote
  bool quick = false;                     // --quick for every cell
  bool no_render = false;                 // --no-render for every cell
  std::vector<ConfigOverride> overrides;  // --set for every cell
  std::ostream* log = nullptr;            // progress lines (stderr)
  std::ostream* out = nullptr;            // the dry run's script (stdout)
};

struct SweepOutcome {
  std::string folder;      // the sweep folder
  int cells = 0;
  int skipped = 0;         // already finished with this command line
  int verdicts = 0;        // cells with a verdict (pass or fail) after this command
  int passed = 0;          // of which pass
  int not_run = 0;         // error (exit 2/3, a signal), pending or stale
  std::string job_id;      // slurm: the submitted job ("" otherwise)
  bool collected = false;  // sweep.csv, heatmap.png, index.html written
  // 0: every cell has a verdict, or a job was submitted or printed; 1: some
  // cells have none (sweep.csv says why).
  int exit_status() const { return collected && not_run > 0 ? 1 : 0; }
};

// @throws ConfigError (the sweep or a cell's config, named), OutputDirError,
// SlurmError, PlotError.
SweepOutcome RunSweepCommand(const SweepCommandOptions& options);

}  // namespace odori
