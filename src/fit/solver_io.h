// What every solver of the fit takes and returns (alm, ipopt; the thesis
// baseline runs alm's angle-only fit first), private to fit/.
#pragma once

#include <string>
#include <vector>

#include "fit/fit_options.h"
#include "motion/joint_trajectory.h"
#include "robot/inverse_dynamics.h"
#include "robot/robot_model.h"

namespace odori::fit_internal {

struct SolverInput {
  const JointTrajectory* reference = nullptr;
  const HandTargets* hands = nullptr;  // may be null
  const RobotModel* robot = nullptr;
  InverseDynamics* dynamics = nullptr;
  const FitOptions* options = nullptr;
  // false: only the angle bounds (an unconstrained fit within the range).
  bool enforce_limits = true;
  // true: x0 is a certified spline (refinement), so every limit is in the
  // problem from the first round; false: x0 is the unconstrained fit.
  bool warm_start = false;
};

struct SolverOutput {
  std::vector<double> x;  // unknowns of the layout
  int outer_iterations = 0;
  int inner_iterations = 0;
  bool converged = false;
  std::string message;
  std::vector<std::string> infeasible;  // "infeasible: <joint> at t=<t> s: ..."
};

}  // namespace odori::fit_internal
