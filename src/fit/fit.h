// FitTrajectory: the reference joint trajectory as one uniform cubic
// B-spline per joint, as close to it as the limits allow (thesis ch. 5.1-5.2).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fit/certificate.h"
#include "fit/fit_options.h"
#include "motion/joint_trajectory.h"
#include "robot/inverse_dynamics.h"
#include "robot/robot_model.h"
#include "spline/cubic_spline.h"

namespace odori {

struct FitStats {
  std::string solver;          // "alm" | "ipopt" | "thesis" | "none"
  int outer_iterations = 0;    // augmented Lagrangian rounds (alm)
  int inner_iterations = 0;    // Ceres iterations summed (ipopt: IPOPT iterations, a pass in parts counting its longest)
  double solve_time_s = 0.0;
  double rms_error_rad = 0.0;  // over optimized joints and all 200 Hz samples
  double max_error_rad = 0.0;
  bool converged = false;
  bool iteration_budget_spent = false;  // ipopt: stopped at FitStart::ipopt_iterations
  std::string message;         // the solver's last word, for the log
};

struct FitResult {
  CubicSpline spline;          // every joint of the reference
  Certificate certificate;     // recomputed from `spline`
  FitStats stats;
  // Empty when the problem was solvable; else one line per cause:
  // "infeasible: RARM_JOINT1 at t=0.000 s: start pose 0.31 rad outside [..]"
  std::vector<std::string> infeasible;
  // The certificate's violations that the solver claimed to meet (each also
  // an `infeasible` line): the verdict lists these once, as infeasible.
  std::vector<Violation> solver_missed;
};

// Optional warm start for local re-optimization (refinement, thesis ch. 5.6):
// the solver starts from `spline` and moves only control points with
// free(i, j) true (i control point, j joint); the others stay bit-identical.
struct FitStart {
  CubicSpline spline;
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> free;
  // ipopt: IPOPT iterations allowed over all passes (refine.refit_iterations);
  // 0 = no budget (each pass up to its own cap). alm does not read it.
  int ipopt_iterations = 0;
};

// @pre reference sampled at 200 Hz; hands may be null (no hand term).
// Hand term: sum over the samples in options.hand.intervals_s of
// w |wrist(q) - target|^2 [m^2] (RobotModel::HandPosition, chain = that
// arm's joints), next to sum |q - θ|^2 [rad^2] of thesis eq. (5.1).
// Joints not optimized get the plain least-squares fit (no limits) and are
// still certified. `infeasible` lists what alm could not meet on optimized
// joints; the certificate is the verdict for every joint.
// @throws std::invalid_argument naming the fit.* key for bad options.
FitResult FitTrajectory(const JointTrajectory& reference, const HandTargets* hands,
                        const RobotModel& robot, InverseDynamics& dynamics,
                        const FitOptions& options, const FitStart* start = nullptr);

// The joints the fit optimizes: options.joints, or every joint but the hands.
std::vector<std::string> OptimizedJoints(const JointTrajectory& reference, const FitOptions& options);

// RMS and max of q - θ [rad] over `joints` (by name, in both) and every
// reference sample.
struct TrackingErrors {
  double rms_rad = 0.0;
  double max_rad = 0.0;
};
TrackingErrors MeasureTrackingErrors(const JointTrajectory& reference, const CubicSpline& spline,
                                     const std::vector<std::string>& joints);

}  // namespace odori
