// Detectors of hierarchical refinement (thesis ch. 5.3-5.4): where the fitted
// spline misses the motion, and where the motion swings faster than the knot
// period can follow. Both return time intervals per joint.
#pragma once

#include <string>
#include <vector>

#include "motion/joint_trajectory.h"
#include "signal/fir_design.h"
#include "spline/cubic_spline.h"

namespace odori {

// A flagged interval of one joint. `level` is 0 for the error detector, and
// for the density detector the number of halvings of the knot period needed
// (1: T/2 <= gap < T, 2: gap < T/2, capped at max_level).
struct JointInterval {
  std::string joint;
  double start_s = 0.0;  // [s]
  double end_s = 0.0;    // [s], >= start_s
  int level = 0;
};

// Error detector, thesis eq. (5.23): frames n with |theta(n) - q(n)| > thErr,
// grouped into runs of consecutive frames, one interval per run from its
// first to its last frame time. Joints are searched by name in both.
// @throws std::invalid_argument naming a joint missing from the reference or
// the spline, or a threshold <= 0.
std::vector<JointInterval> DetectErrors(const JointTrajectory& reference, const CubicSpline& spline,
                                        const std::vector<std::string>& joints, double threshold_rad);

struct DensityOptions {
  LowPassSpec filter;          // 6 Hz pass, 10 Hz stop, 40 dB (sample rate from the reference)
  double knot_period_s = 0.2;  // T of the level-0 spline [s]
  int max_level = 2;           // thesis: below T/2 is the 2nd hierarchy
};

// Density detector, thesis ch. 5.4: low-pass each joint's raw angle with the
// zero-phase Kaiser FIR (signal/), find the velocity zero crossings, and flag
// [c_i, c_{i+1}] when two consecutive crossings are closer than T, with level
// L = min(max_level, ceil(log2(T / gap))): level 1 for T/2 <= gap < T, level 2
// for T/4 <= gap < T/2, ... Consecutive flagged swings of the same joint and
// level merge into one interval (intervals of different levels may touch).
// Result: by joint (in `joints` order), then by time.
// @throws std::invalid_argument naming a joint missing from the reference,
// or knot_period_s <= 0, or max_level < 1.
std::vector<JointInterval> DetectDensity(const JointTrajectory& reference, const std::vector<std::string>& joints,
                                         const DensityOptions& options);

}  // namespace odori
