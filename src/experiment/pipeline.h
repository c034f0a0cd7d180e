// RunExperiment: the whole pipeline of `odori run` (issue #8):
//   parse -> retarget -> fit -> refine -> replay -> render -> report
// into a results directory written as `<out>.tmp-<pid>` and renamed to <out>
// when complete (DESIGN.md §3), then <out>/../index.md regenerated.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "experiment/config.h"

namespace odori {

struct RunOptions {
  std::string out_dir;       // empty = results/<name> under the current directory
  bool quick = false;        // --quick: first quick.duration_s of the clip, quick.width x height
  bool no_render = false;    // --no-render
  std::ostream* log = nullptr;  // progress display; nullptr = none
  bool tty = false;          // redraw one progress line (isatty(2))
  bool write_index = true;   // regenerate <out parent>/index.md
  bool plots = true;         // run render/plots.py
};

struct RunOutcome {
  bool pass = false;
  std::vector<std::string> reasons;  // every cause of a fail
  std::string results_dir;           // the finished directory
  std::string index_path;            // "" when not written
  int exit_status() const { return pass ? 0 : 1; }
};

// What --quick and --no-render change, applied to the config so that
// config.resolved.yaml records what ran.
void ApplyRunModes(ExperimentConfig& config, bool quick, bool no_render);

// Checks the config's joint names against the model and, when rendering,
// the camera against the scene. @throws ConfigError / RenderError(kBadInput).
void ValidateAgainstModel(const ExperimentConfig& config, const std::vector<std::string>& model_joints);

// Runs `config` (after ApplyRunModes). Expected outcomes are results: a
// failed verdict returns pass = false with its reasons. @throws ConfigError,
// ModelError, MotionInputError, RenderError (bad input), PlotError and
// others (internal); the temporary directory is removed on a throw.
RunOutcome RunExperiment(const ExperimentConfig& config, const RunOptions& options);

}  // namespace odori
