// The local backend of `odori sweep`: its own process pool, `jobs` cells at
// once, each an `odori run` child with its output in logs/<cell>.log and its
// exit status in logs/<cell>.exit. Its own pool rather than GNU Parallel:
// the exit status of every cell is recorded by the process that reaped it,
// the sweep needs nothing beyond odori itself, and the Slurm backend writes
// the same files, so --collect reads both alike.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "experiment/sweep_cells.h"

namespace odori {

struct LocalJob {
  std::string cell;                  // the cell's name
  std::vector<std::string> command;  // argv, argv[0] absolute
};

// Runs every job, at most `jobs` at a time, in order of the list. Each line
// of `log` says a cell ended: "[k/n] <cell>: pass|fail|exit S (t s)".
// Returns how many ended with an exit status other than 0 or 1.
int RunLocalPool(const SweepFolder& folder, const std::vector<LocalJob>& list, int jobs, std::ostream& log);

}  // namespace odori
