// What every solver of the fit takes and returns (alm, ipopt; the thesis
// baseline runs alm's angle-only fit first), private to fit/.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fit/fit_options.h"
#include "fit/problem_layout.h"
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
  // ipopt: IPOPT iterations over all passes, as SolverOutput::inner_iterations
  // counts them (FitStart::ipopt_iterations); 0 = none
  int iteration_budget = 0;
};

struct SolverOutput {
  std::vector<double> x;  // unknowns of the layout
  int outer_iterations = 0;
  int inner_iterations = 0;  // alm: Ceres iterations; ipopt: IPOPT iterations, a pass in parts counting its longest
  bool converged = false;
  bool iteration_budget_spent = false;  // ipopt: SolverInput::iteration_budget reached
  std::string message;
  std::vector<std::string> infeasible;  // "infeasible: <joint> at t=<t> s: ..."
};

// The entry every solver shares: the start must match the layout; with no
// unknowns there is nothing to solve, and what building the problem found
// infeasible is the result. Solver(input, layout) has infeasible() and Run(x0).
template <typename Solver>
SolverOutput SolveFromStart(const SolverInput& input, const ProblemLayout& layout, std::vector<double> x0) {
  if (static_cast<int>(x0.size()) != layout.num_vars)
    throw std::invalid_argument("fit: start has " + std::to_string(x0.size()) + " unknowns, layout " +
                                std::to_string(layout.num_vars));
  Solver solver(input, layout);
  if (layout.num_vars == 0) {
    SolverOutput out;
    out.converged = solver.infeasible().empty();
    out.infeasible = solver.infeasible();
    out.message = "no unknowns";
    return out;
  }
  return solver.Run(std::move(x0));
}

}  // namespace odori::fit_internal
