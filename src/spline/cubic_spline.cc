#include "spline/cubic_spline.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "spline/basis.h"

namespace odori {

CubicSpline::CubicSpline(double t0_s, double knot_period_s, std::vector<std::string> joint_names,
                         Eigen::MatrixXd control_points)
    : t0_s_(t0_s),
      knot_period_s_(knot_period_s),
      joint_names_(std::move(joint_names)),
      control_points_(std::move(control_points)) {
  // the knot grid must be a real, increasing grid
  if (!std::isfinite(t0_s_)) {
    std::ostringstream msg;
    msg << "CubicSpline: t0_s = " << t0_s_ << " must be finite";
    throw std::invalid_argument(msg.str());
  }
  if (!(knot_period_s_ > 0.0) || !std::isfinite(knot_period_s_)) {
    std::ostringstream msg;
    msg << "CubicSpline: knot_period_s = " << knot_period_s_ << " must be finite and > 0";
    throw std::invalid_argument(msg.str());
  }
  // a cubic span needs four control points
  if (control_points_.rows() < 4) {
    std::ostringstream msg;
    msg << "CubicSpline: " << control_points_.rows() << " control points; a cubic spline needs at least 4";
    throw std::invalid_argument(msg.str());
  }
  // one column per joint name
  if (static_cast<std::size_t>(control_points_.cols()) != joint_names_.size()) {
    std::ostringstream msg;
    msg << "CubicSpline: " << control_points_.cols() << " control point columns but " << joint_names_.size()
        << " joint names; need one column per name";
    throw std::invalid_argument(msg.str());
  }
  // control points must be numbers
  if (!control_points_.allFinite()) {
    for (Eigen::Index j = 0; j < control_points_.cols(); ++j) {
      for (Eigen::Index i = 0; i < control_points_.rows(); ++i) {
        if (!std::isfinite(control_points_(i, j))) {
          std::ostringstream msg;
          msg << "CubicSpline: control point " << i << " of joint " << joint_names_[j] << " = "
              << control_points_(i, j) << " must be finite";
          throw std::invalid_argument(msg.str());
        }
      }
    }
  }
}

int CubicSpline::JointIndex(const std::string& name) const {
  for (std::size_t j = 0; j < joint_names_.size(); ++j) {
    if (joint_names_[j] == name) return static_cast<int>(j);
  }
  return -1;
}

namespace {

// sum_i w[i] p_{k+i} for joint j
double Combine(const Eigen::MatrixXd& p, int k, int joint, const std::array<double, 4>& w) {
  return w[0] * p(k, joint) + w[1] * p(k + 1, joint) + w[2] * p(k + 2, joint) + w[3] * p(k + 3, joint);
}

}  // namespace

double CubicSpline::Value(int joint, double t) const {
  // thesis eq. (3.9)
  const SpanLocation loc = LocateSpan(t0_s_, knot_period_s_, num_spans(), t);
  return Combine(control_points_, loc.span, joint, CubicBasis(loc.u).b);
}

double CubicSpline::Velocity(int joint, double t) const {
  // thesis eq. (3.10), dq/dt = dq/du / T
  const SpanLocation loc = LocateSpan(t0_s_, knot_period_s_, num_spans(), t);
  return Combine(control_points_, loc.span, joint, CubicBasis(loc.u).db) / knot_period_s_;
}

double CubicSpline::Acceleration(int joint, double t) const {
  // thesis eq. (3.11), d2q/dt2 = d2q/du2 / T^2
  const SpanLocation loc = LocateSpan(t0_s_, knot_period_s_, num_spans(), t);
  return Combine(control_points_, loc.span, joint, CubicBasis(loc.u).ddb) / (knot_period_s_ * knot_period_s_);
}

}  // namespace odori
