// CubicSpline: one uniform cubic B-spline per joint (thesis eqs. 3.9-3.19).
//
// Span k covers [t0 + kT, t0 + (k+1)T] and uses control points p_k..p_{k+3}
// (DESIGN.md §3). With u = (t - t0)/T - k in [0, 1]:
//   q(t)   = 1/6 [(1-u)^3 p_k + (3u^3-6u^2+4) p_{k+1} + (-3u^3+3u^2+3u+1) p_{k+2} + u^3 p_{k+3}]
// q̇ = dq/du / T, q̈ = d2q/du2 / T^2. A spline of m control points has m-3 spans
// and covers [t0, t0 + (m-3)T]; evaluating outside clamps to the end spans.
// (Value, Velocity and Acceleration at t outside [t0, end] return the value
// at the nearest end: t is clamped, see LocateSpan in spline/basis.h.)
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace odori {

class CubicSpline {
 public:
  CubicSpline() = default;
  // @pre knot_period_s > 0, control_points.rows() >= 4, one column per name.
  // Throws std::invalid_argument naming the value when a precondition fails
  // (also for a non-finite t0 or control point).
  CubicSpline(double t0_s, double knot_period_s, std::vector<std::string> joint_names,
              Eigen::MatrixXd control_points);

  double t0_s() const { return t0_s_; }
  double knot_period_s() const { return knot_period_s_; }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  // num_control_points x num_joints.
  const Eigen::MatrixXd& control_points() const { return control_points_; }
  Eigen::MatrixXd& mutable_control_points() { return control_points_; }
  int num_control_points() const { return static_cast<int>(control_points_.rows()); }
  int num_spans() const { return num_control_points() - 3; }
  int num_joints() const { return static_cast<int>(control_points_.cols()); }
  double end_time_s() const { return t0_s_ + num_spans() * knot_period_s_; }
  // Column of joint `name`, or -1 when the spline has no such joint.
  int JointIndex(const std::string& name) const;

  // Value [rad], velocity [rad/s] and acceleration [rad/s^2] of joint j at t.
  double Value(int joint, double t) const;
  double Velocity(int joint, double t) const;
  double Acceleration(int joint, double t) const;

 private:
  double t0_s_ = 0.0;
  double knot_period_s_ = 0.2;
  std::vector<std::string> joint_names_;
  Eigen::MatrixXd control_points_;
};

}  // namespace odori
