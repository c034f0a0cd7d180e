// FinestPerformed: the finest refinement level whose spline HRP-2 performs.
// odori's answer to "can HRP-2 dance this?" must be yes wherever the robot
// can: a refined spline meets every certified limit, yet its replay may
// still stop (a servo at its torque cap falls behind), while a coarser
// level's spline, as certified, completes.
#pragma once

#include <string>
#include <vector>

#include "fit/fit.h"
#include "motion/joint_trajectory.h"
#include "robot/robot_model.h"
#include "sim/replay.h"

namespace odori {

struct PerformedLevel {
  int index = 0;               // into the candidates, finest first; -1: none passes
  ReplayResult replay;         // the chosen candidate's (the finest's when none passes)
  std::vector<std::string> reasons;  // the chosen candidate's verdict reasons (empty: pass)
  // per candidate tried before the chosen one: why it failed (Verdict's reasons)
  std::vector<std::vector<std::string>> failed;
};

// Replays the candidates, finest first (each sampled like `motion`), and
// stops at the first whose verdict (Verdict in summary.h) is pass. When
// none passes, index is -1 and replay and reasons are the finest's.
PerformedLevel FinestPerformed(const std::vector<const FitResult*>& candidates, const JointTrajectory& motion,
                               const RobotModel& robot, const ReplayOptions& options);

}  // namespace odori
