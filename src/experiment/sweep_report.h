// The collected results of a sweep: one row per cell from its files
// (sweep_cells.h) and its summary.json, written as sweep.csv, heatmap.png
// (render/sweep_heatmap.py) and index.html (results_index.h).
#pragma once

#include <string>
#include <vector>

#include "experiment/run_digest.h"
#include "experiment/sweep_cells.h"

namespace odori {

struct SweepRow {
  SweepCell cell;
  CellState state;
  RunDigest digest;  // empty unless the cell ran to a verdict
  std::string fail_reasons;  // summary.json reasons, "; "-joined (verdict fail)
};

// Each cell's state and digest; `commands[k]` is cell k's command now.
std::vector<SweepRow> CollectSweep(const SweepFolder& folder, const std::vector<SweepCell>& cells,
                                   const std::vector<std::vector<std::string>>& commands);

// sweep.csv: cell, experiment, one column per grid key, status, exit_status,
// verdict, rms/max error, peak ratios, self-distance, tracking ratio, stop,
// timings per stage, message. RFC 4180 quoting; empty = not available.
std::string SweepCsv(const SweepSpec& spec, const std::vector<SweepRow>& rows);

// Writes sweep.csv, heatmap.png and index.html into the folder.
// @throws PlotError when the heatmap script fails.
void WriteSweepReport(const SweepFolder& folder, const SweepSpec& spec, const std::vector<SweepRow>& rows);

}  // namespace odori
