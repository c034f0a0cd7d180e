// The augmented Lagrangian fit (solver `alm`, DESIGN.md §4), private to fit/.
//
// The problem is fit/problem.h's statement; its Ceres residuals are the thin
// wrappers of fit/alm_costs.h. Unknowns are the tied control points of ProblemLayout. The objective is the
// thesis objective (5.1) over every reference sample plus, on the configured
// intervals, the hand term (5.2) as w |FK(q) - Pos|^2. Every limit is an
// inequality g(x) <= 0 in one outer augmented Lagrangian loop, as residuals
// sqrt(mu) max(0, g + lambda/mu) of an unconstrained Ceres problem: angle
// (bounds on the unknowns, exact for the curve by the convex hull property;
// g in rad), velocity, acceleration and torque (g normalized by the limit).
// The angle bounds are NOT Ceres parameter bounds: with active bounds Ceres
// 2.1 stopped at non-optimal points here (interior gradient 5.8 at
// "convergence", unchanged by re-solving with the active set fixed).
// To reach peak/limit <= 1 exactly, the loop aims at (1 - m) x limit, m =
// FitOptions::limit_margin (bounds: moved inside by 0.1 m x range) and stops
// only when every enforced peak is <= the limit itself and the multipliers are
// complementary. Velocity in exact mode is bounded at the knots and, between
// them, by one constraint per span on the quadratic's interior maximum (see
// ConstraintG in fit/problem.cc). From a cold start the first round leaves
// torque out when kinematic limits exist; torque samples over their target
// after any round join every later one. After each solve the gradient of the inner problem
// is checked (first-order optimality) and reported when large.
//
// The parts: fit/alm_multipliers.h (multipliers, measurement, stop values),
// fit/alm_torque_set.h (the screened torque samples), fit/alm_inner_solve.h
// (one Ceres solve and its check); alm_solver.cc is the outer loop.
#pragma once

#include <string>
#include <vector>

#include "fit/fit_options.h"
#include "fit/problem.h"
#include "fit/problem_layout.h"
#include "fit/solver_io.h"
#include "motion/joint_trajectory.h"
#include "robot/inverse_dynamics.h"
#include "robot/robot_model.h"

namespace odori::fit_internal {

inline constexpr double kKktTolerance = 1e-6;     // inner gradient (inf-norm) accepted as optimal

// @pre layout.start spans the reference; joints of the layout are the
// reference's joints (by name) and exist in the robot.
SolverOutput SolveAlm(const SolverInput& input, const ProblemLayout& layout, std::vector<double> x0);

// FitJointLeastSquares (the unconstrained start) is in fit/problem.h.

}  // namespace odori::fit_internal
