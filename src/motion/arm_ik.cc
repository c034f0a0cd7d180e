#include "motion/arm_ik.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace odori {
namespace {

Eigen::Matrix3d Rx(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d Ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }
Eigen::Matrix3d Rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

// Angle between two unit vectors, accurate near 0 and pi.
double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

int KeepWithinTurn(double center, double margin, std::vector<double>* angle) {
  if (angle->empty()) return 0;
  std::vector<double>& a = *angle;
  const double turn = 2.0 * M_PI;
  double offset = -turn * std::floor((a[0] - center + M_PI) / turn);
  int steps = 0;
  for (double& value : a) {
    value += offset;
    // a whole-turn step where the series leaves the window around the centre
    while (value - center > M_PI + margin) {
      value -= turn;
      offset -= turn;
      ++steps;
    }
    while (value - center < -M_PI - margin) {
      value += turn;
      offset += turn;
      ++steps;
    }
  }
  return steps;
}

double WrapToPi(double angle) {
  double wrapped = std::remainder(angle, 2.0 * M_PI);  // in [-pi, pi]
  if (wrapped <= -M_PI) wrapped += 2.0 * M_PI;
  return wrapped;
}

double SmoothStep(double x) {
  const double s = std::clamp(x, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

Eigen::Matrix3d ArmRotation(const ArmAngles& q, int num_joints) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  // axes y, x, z, y, z, y for JOINT0..JOINT5
  for (int k = 0; k < num_joints; ++k) {
    switch (k) {
      case 0:
      case 3:
      case 5:
        r = r * Ry(q[k]);
        break;
      case 1:
        r = r * Rx(q[k]);
        break;
      default:
        r = r * Rz(q[k]);
        break;
    }
  }
  return r;
}

ArmDirections ArmDirectionsFromAngles(const ArmAngles& q) {
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  ArmDirections d;
  d.upper_arm = ArmRotation(q, 3) * down;
  d.forearm = ArmRotation(q, 4) * down;
  d.hand_frame = ArmRotation(q, 6);
  return d;
}

void Unwrap(std::vector<double>* angle) {
  for (size_t k = 1; k < angle->size(); ++k) {
    (*angle)[k] = (*angle)[k - 1] + WrapToPi((*angle)[k] - (*angle)[k - 1]);
  }
}

void HoldWhereIllDefined(const std::vector<double>& weight, std::vector<double>* angle) {
  const int n = static_cast<int>(angle->size());
  std::vector<double>& a = *angle;
  int k = 0;
  while (k < n) {
    if (weight[k] >= 1.0) {
      ++k;
      continue;
    }
    // a run [begin, end) of frames where the angle is not fully defined
    const int begin = k;
    while (k < n && weight[k] < 1.0) ++k;
    const int end = k;
    const bool has_left = begin > 0;
    const bool has_right = end < n;
    const double left = has_left ? a[begin - 1] : (has_right ? a[end] : 0.0);
    const double right = has_right ? left + WrapToPi(a[end] - left) : left;
    const double span = static_cast<double>(end - begin + 1);
    for (int i = begin; i < end; ++i) {
      const double s = has_left && has_right ? static_cast<double>(i - begin + 1) / span : 0.0;
      const double interp = left + s * (right - left);
      a[i] = interp + weight[i] * WrapToPi(a[i] - interp);
    }
  }
}

Eigen::MatrixXd SolveArmIk(const std::vector<ArmDirections>& frames, const ArmIkOptions& options) {
  const int n = static_cast<int>(frames.size());
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(n, 6);
  std::vector<double> pitch(n), roll(n), yaw(n), elbow(n), weight(n);

  // geometric inverse kinematics, thesis eq. (2.2) Q = f^-1(S), one angle at
  // a time down the chain
  // shoulder pitch and roll from the upper arm direction
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d u = frames[k].upper_arm.normalized();
    roll[k] = std::asin(std::clamp(u.y(), -1.0, 1.0));
    pitch[k] = std::atan2(-u.x(), -u.z());
    const double from_y_axis =
        std::min(AngleBetween(u, Eigen::Vector3d::UnitY()), AngleBetween(u, -Eigen::Vector3d::UnitY()));
    weight[k] = SmoothStep(from_y_axis / options.sideways_arm_rad);
  }
  HoldWhereIllDefined(weight, &pitch);

  // shoulder yaw and elbow from the forearm in the frame after pitch and roll
  for (int k = 0; k < n; ++k) {
    const Eigen::Matrix3d shoulder = Ry(pitch[k]) * Rx(roll[k]);
    const Eigen::Vector3d f = shoulder.transpose() * frames[k].forearm.normalized();
    const double bend = AngleBetween(f, -Eigen::Vector3d::UnitZ());
    elbow[k] = -bend;
    yaw[k] = std::atan2(f.y(), f.x());
    weight[k] = SmoothStep(bend / options.straight_elbow_rad);
  }
  HoldWhereIllDefined(weight, &yaw);

  // wrist yaw and pitch: ZYX angles of the hand relative to the forearm
  std::vector<double> wrist_yaw(n), wrist_pitch(n);
  for (int k = 0; k < n; ++k) {
    ArmAngles partial;
    partial << pitch[k], roll[k], yaw[k], elbow[k], 0.0, 0.0;
    const Eigen::Matrix3d w = ArmRotation(partial, 4).transpose() * frames[k].hand_frame;
    wrist_yaw[k] = std::atan2(w(1, 0), w(0, 0));
    wrist_pitch[k] = std::atan2(-w(2, 0), std::hypot(w(0, 0), w(1, 0)));
    weight[k] = SmoothStep((M_PI / 2.0 - std::abs(wrist_pitch[k])) / options.wrist_gimbal_rad);
  }
  HoldWhereIllDefined(weight, &wrist_yaw);

  // unwrap every angle so no joint jumps by 2 pi
  std::vector<double>* columns[6] = {&pitch, &roll, &yaw, &elbow, &wrist_yaw, &wrist_pitch};
  for (int j = 0; j < 6; ++j) {
    Unwrap(columns[j]);
    for (int k = 0; k < n; ++k) q(k, j) = (*columns[j])[k];
  }
  return q;
}

}  // namespace odori
