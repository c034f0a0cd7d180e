#include "fit/fit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "fit/alm_solver.h"
#include "fit/interpolate.h"
#include "fit/ipopt_solver.h"
#include "fit/problem_layout.h"
#include "fit/thesis_solver.h"
#include "spline/sample_weights.h"

namespace odori {
namespace {

using fit_internal::ProblemLayout;

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

bool IsHand(const std::string& name) { return name == "RARM_JOINT6" || name == "LARM_JOINT6"; }

void ValidateOptions(const JointTrajectory& reference, const FitOptions& options) {
  if (reference.num_samples() < 2)
    throw std::invalid_argument("fit: the reference has " + std::to_string(reference.num_samples()) +
                                " samples, at least 2 are needed");
  if (!(reference.rate_hz > 0.0))
    throw std::invalid_argument("fit: reference rate_hz = " + Num(reference.rate_hz) + " must be > 0");
  options.Validate();
}

}  // namespace

TrackingErrors MeasureTrackingErrors(const JointTrajectory& reference, const CubicSpline& spline,
                                     const std::vector<std::string>& joints) {
  const std::vector<SampleWeight> w =
      ComputeSampleWeights(spline, reference.t0_s, reference.rate_hz, reference.num_samples());
  const Eigen::MatrixXd q = EvaluateSamples(spline, w, Derivative::kValue);
  double sum = 0.0;
  long count = 0;
  TrackingErrors errors;
  for (const std::string& name : joints) {
    const int col = reference.JointIndex(name), j = spline.JointIndex(name);
    if (col < 0 || j < 0) continue;
    for (int n = 0; n < reference.num_samples(); ++n) {
      const double e = q(n, j) - reference.angles(n, col);
      sum += e * e;
      errors.max_rad = std::max(errors.max_rad, std::abs(e));
      ++count;
    }
  }
  errors.rms_rad = count > 0 ? std::sqrt(sum / count) : 0.0;
  return errors;
}

std::vector<std::string> OptimizedJoints(const JointTrajectory& reference, const FitOptions& options) {
  std::vector<std::string> out;
  if (!options.joints.empty()) {
    for (const std::string& name : options.joints) {
      if (reference.JointIndex(name) < 0)
        throw std::invalid_argument("fit.joints: " + name + " is not a joint of the reference");
      if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
    }
    return out;
  }
  for (const std::string& name : reference.joint_names)
    if (!IsHand(name)) out.push_back(name);
  return out;
}

FitResult FitTrajectory(const JointTrajectory& reference, const HandTargets* hands, const RobotModel& robot,
                        InverseDynamics& dynamics, const FitOptions& options, const FitStart* start) {
  const auto clock_start = std::chrono::steady_clock::now();
  ValidateOptions(reference, options);
  const std::vector<std::string> optimized_names = OptimizedJoints(reference, options);
  FitResult result;
  result.stats.solver = SolverName(options.solver);
  // the solvers that enforce the limits (thesis projects afterwards, none is raw)
  const bool enforced = options.solver == SolverKind::kAlm || options.solver == SolverKind::kIpopt;

  if (options.solver == SolverKind::kNone) {
    // the raw reference, sampled exactly (negative control)
    result.spline = InterpolateSamples(reference);
    result.stats.converged = true;
    result.stats.message = "interpolating spline, knot period 1/rate";
  } else {
    const int nj = reference.num_joints();
    CubicSpline base;
    Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> free;
    if (start) {
      if (start->spline.joint_names() != reference.joint_names)
        throw std::invalid_argument("fit: FitStart spline joints differ from the reference joints");
      base = start->spline;
      free = start->free;
    } else {
      const int m = fit_internal::NumControlPoints(reference.duration_s(), options.knot_period_s);
      base = CubicSpline(reference.t0_s, options.knot_period_s, reference.joint_names, Eigen::MatrixXd::Zero(m, nj));
      free = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(m, nj, true);
      // plain least squares of thesis eq. (5.1) per joint: the start, and the
      // final answer for joints that are not optimized
      const ProblemLayout all = fit_internal::MakeLayout(base, std::vector<bool>(nj, true), free);
      std::vector<double> x = all.StartValues();
      for (int j = 0; j < nj; ++j) fit_internal::FitJointLeastSquares(reference, all, j, &x);
      base = all.ToSpline(x);
    }
    std::vector<bool> optimized(nj, false);
    for (const std::string& name : optimized_names) optimized[reference.JointIndex(name)] = true;
    const ProblemLayout layout = fit_internal::MakeLayout(base, optimized, free);

    fit_internal::SolverInput input;
    input.reference = &reference;
    input.hands = hands;
    input.robot = &robot;
    input.dynamics = &dynamics;
    input.options = &options;
    input.enforce_limits = enforced;
    input.warm_start = start != nullptr;
    input.iteration_budget = start ? start->ipopt_iterations : 0;
    fit_internal::SolverOutput out = options.solver == SolverKind::kIpopt
                                         ? fit_internal::SolveIpopt(input, layout, layout.StartValues())
                                         : fit_internal::SolveAlm(input, layout, layout.StartValues());
    result.spline = layout.ToSpline(out.x);
    result.stats.outer_iterations = out.outer_iterations;
    result.stats.inner_iterations = out.inner_iterations;
    result.stats.converged = out.converged;
    result.stats.iteration_budget_spent = out.iteration_budget_spent;
    result.stats.message = out.message;
    result.infeasible = out.infeasible;
    if (options.solver == SolverKind::kThesis) {
      // the thesis's per-period projection after the unconstrained fit (ch. 5.2)
      std::vector<int> columns;
      for (const std::string& name : optimized_names) columns.push_back(result.spline.JointIndex(name));
      ThesisReport report;
      ApplyThesisLimits(&result.spline, columns, robot, dynamics, options.limits, options.thesis, &report);
      result.stats.message += "; thesis projection: " + std::to_string(report.periods) + " periods, " +
                              std::to_string(report.force_iterations) + " force steps (" +
                              std::to_string(report.force_gave_up) + " gave up), " +
                              std::to_string(report.velocity_adjustments) + " velocity and " +
                              std::to_string(report.acceleration_adjustments) + " acceleration adjustments";
    }
  }

  // the certificate, recomputed from the final spline
  result.certificate = CertifySpline(result.spline, robot, dynamics, options.limits, reference.rate_hz);
  if (enforced && !result.certificate.all_met && result.infeasible.empty()) {
    // the optimizer believed it was done: the certificate has the last word on
    // every limit the configured modes claim exactly (thesis velocity mode and
    // knot torque samples knowingly check less, so their overshoot is no surprise)
    for (const Violation& v : result.certificate.violations) {
      // only joints the fit optimized: the others are plain least squares. A
      // collision pair stays a "limit not certified" reason, as before typed
      // findings: the solver holds distances at the samples, the certificate
      // also bounds them between samples.
      if (v.IsCollision()) continue;
      if (std::find(optimized_names.begin(), optimized_names.end(), v.subject) == optimized_names.end()) continue;
      if (options.limits.velocity_mode == VelocityMode::kThesis && v.kind == LimitKind::kVelocity) continue;
      if (options.limits.torque_samples == TorqueSamples::kKnots && v.kind == LimitKind::kTorque) continue;
      result.solver_missed.push_back(v);
      result.infeasible.push_back("infeasible: " + ViolationText(v));
      result.stats.converged = false;
    }
  }
  const TrackingErrors errors = MeasureTrackingErrors(reference, result.spline, optimized_names);
  result.stats.rms_error_rad = errors.rms_rad;
  result.stats.max_error_rad = errors.max_rad;
  result.stats.solve_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  return result;
}

}  // namespace odori
