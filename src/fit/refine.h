// Refine: hierarchical refinement (thesis ch. 5.3-5.6). Where the fit misses
// the motion (error detector, eq. 5.23) or the motion swings faster than the
// knot period can follow (density detector, ch. 5.4), subdivide the spline
// exactly (mask 1/8{1,4,6,4,1}, eq. 5.27) and re-optimize only there.
#pragma once

#include <string>
#include <vector>

#include "fit/fit.h"

namespace odori {

struct RefineOptions {
  int levels = 2;                      // refine.levels; 0 = off
  double error_threshold_rad = 0.035;  // refine.error_threshold_rad, thErr of (5.23)
  bool density = true;                 // refine.density: run the density detector
  int min_window_control_points = 6;   // refine.min_window_control_points (thesis 5.6)
};

struct RefineWindow {
  std::string joint;
  double start_s = 0.0;
  double end_s = 0.0;
  int free_control_points = 0;
  std::string cause;  // "error", "density" or "error+density"
};

struct RefineLevel {
  int level = 0;                 // 1, 2, ...
  double knot_period_s = 0.0;    // after subdivision
  std::vector<RefineWindow> windows;
  int free_control_points = 0;   // summed over windows
  double rms_error_before_rad = 0.0, max_error_before_rad = 0.0;
  double rms_error_after_rad = 0.0, max_error_after_rad = 0.0;
  double time_s = 0.0;           // wall time of this level
};

struct RefineResult {
  FitResult fit;                    // at the finest period, certificate recomputed
  std::vector<RefineLevel> levels;  // one per level run (may stop early: nothing flagged)
};

// Refines `base` (the level-0 fit of `reference`). Every limit of `options`
// is enforced on every span the freed control points touch.
RefineResult Refine(const JointTrajectory& reference, const HandTargets* hands, const RobotModel& robot,
                    InverseDynamics& dynamics, const FitOptions& options, const RefineOptions& refine,
                    const FitResult& base);

}  // namespace odori
