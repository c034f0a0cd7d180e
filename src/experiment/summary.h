// summary.json: the verdict and every figure of one run (DESIGN.md §3 names
// hold: verdict, reasons, fit.rms_error_rad, fit.max_error_rad, fit.solver,
// limits.<joint>.{angle,velocity,acceleration,torque} (peak/limit of the
// final reference, null for a disabled limit), replay.completed,
// replay.stop (null or {time_s, joint, error_rad, threshold_rad, reason}),
// replay.max_tracking_error_rad.<joint>, timings_s.<stage>).
// Deterministic bytes: everything time-dependent lives in timings_s only.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "experiment/config.h"
#include "fit/refine.h"
#include "motion/retarget.h"
#include "render/render_replay.h"
#include "robot/robot_model.h"
#include "sim/replay.h"

namespace odori {

struct RunRecord {
  const ExperimentConfig* config = nullptr;
  const RobotModel* robot = nullptr;
  const RetargetResult* retarget = nullptr;  // the clip as used (after trim and duration)
  const FitResult* base_fit = nullptr;       // level 0
  const FitResult* final_fit = nullptr;      // after refinement (== base_fit without it)
  const std::vector<RefineLevel>* refine_levels = nullptr;
  const ReplayResult* replay = nullptr;
  std::optional<RenderStats> render;
  bool pass = false;
  std::vector<std::string> reasons;
  std::vector<std::pair<std::string, double>> timings_s;  // stage -> wall time [s]
  std::vector<double> refine_level_times_s;               // per refinement level [s]
};

// The verdict rule: pass only if the fit is feasible, every certified limit
// is met and the replay completed; `reasons` lists every cause otherwise.
bool Verdict(const FitResult& fit, const ReplayResult& replay, std::vector<std::string>* reasons);

// The JSON text (2-space indent, trailing newline).
std::string SummaryJson(const RunRecord& record);

// The clip's display name: "builtin:demo" or the BVH file name.
std::string ClipName(const ExperimentConfig& config);

}  // namespace odori
