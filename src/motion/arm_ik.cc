#include "motion/arm_ik.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace odori {
namespace {

constexpr double kMinElbowAxis = 0.5;  // |elbow axis across the upper arm| below which the twist is unknown

Eigen::Matrix3d Rx(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d Ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }
Eigen::Matrix3d Rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

// Angle between two unit vectors, accurate near 0 and pi.
double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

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
  d.elbow_axis = ArmRotation(q, 3) * Eigen::Vector3d::UnitY();
  return d;
}

namespace {

// Shoulder roll for a (held) shoulder pitch: the roll that brings the upper
// arm closest to u, exact when the pitch is u's own.
double RollForPitch(const Eigen::Vector3d& u, double pitch) {
  const Eigen::Vector3d v = Ry(pitch).transpose() * u;
  return std::atan2(v.y(), -v.z());
}

// Shoulder yaw and elbow bend for the forearm f after the shoulder's pitch
// and roll: f' = (Ry Rx)^T f, yaw = atan2(f'_y, f'_x), bend = angle(f', -z).
void YawAndBend(const Eigen::Vector3d& f, double pitch, double roll, double* yaw, double* bend) {
  const Eigen::Vector3d fs = (Ry(pitch) * Rx(roll)).transpose() * f;
  *bend = AngleBetween(fs, -Eigen::Vector3d::UnitZ());
  *yaw = std::atan2(fs.y(), fs.x());
}

// Wrist yaw and pitch: ZYX angles of the hand relative to the forearm.
void WristAngles(const ArmDirections& frame, double pitch, double roll, double yaw, double elbow,
                 double* wrist_yaw, double* wrist_pitch) {
  ArmAngles partial;
  partial << pitch, roll, yaw, elbow, 0.0, 0.0;
  const Eigen::Matrix3d w = ArmRotation(partial, 4).transpose() * frame.hand_frame;
  *wrist_yaw = std::atan2(w(1, 0), w(0, 0));
  *wrist_pitch = std::atan2(-w(2, 0), std::hypot(w(0, 0), w(1, 0)));
}

}  // namespace

Eigen::MatrixXd SolveArmIk(const std::vector<ArmDirections>& frames, const ArmIkOptions& options,
                           const ArmRanges& ranges) {
  const int n = static_cast<int>(frames.size());
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(n, 6);
  std::vector<double> pitch(n), roll(n), yaw(n), elbow(n), weight(n);
  std::vector<Eigen::Vector3d> upper(n), fore(n);
  for (int k = 0; k < n; ++k) {
    upper[k] = frames[k].upper_arm.normalized();
    fore[k] = frames[k].forearm.normalized();
  }

  // geometric inverse kinematics, thesis eq. (2.2) Q = f^-1(S), one angle at
  // a time down the chain
  // shoulder pitch from the upper arm direction, held near the y axis where
  // its branch also decides the roll and the (coaxial) shoulder yaw
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d& u = upper[k];
    pitch[k] = std::atan2(-u.x(), -u.z());
    const double from_y_axis =
        std::min(AngleBetween(u, Eigen::Vector3d::UnitY()), AngleBetween(u, -Eigen::Vector3d::UnitY()));
    weight[k] = SmoothStep(from_y_axis / options.sideways_arm_rad);
  }
  const CoaxialJoint shoulder_yaw{[&](int k, double p) {
                                    double y = 0.0, bend = 0.0;
                                    YawAndBend(fore[k], p, RollForPitch(upper[k], p), &y, &bend);
                                    return y;
                                  },
                                  ranges[2]};
  HoldWhereIllDefined(weight, ranges[0], &shoulder_yaw, &pitch);

  // shoulder roll for the held pitch; yaw and elbow from the forearm in the
  // frame after pitch and roll, the yaw held near a straight elbow where its
  // branch also decides the (coaxial) wrist yaw
  std::vector<double> twist(n);  // shoulder yaw from the elbow axis, NaN if unknown
  for (int k = 0; k < n; ++k) {
    roll[k] = RollForPitch(upper[k], pitch[k]);
    double bend = 0.0;
    YawAndBend(fore[k], pitch[k], roll[k], &yaw[k], &bend);
    elbow[k] = -bend;
    weight[k] = SmoothStep(bend / options.straight_elbow_rad);
    const Eigen::Vector3d a = (Ry(pitch[k]) * Rx(roll[k])).transpose() * frames[k].elbow_axis;
    twist[k] = a.head<2>().norm() > kMinElbowAxis ? std::atan2(-a.x(), a.y()) : std::nan("");
  }
  const CoaxialJoint wrist{[&](int k, double y) {
                             double wrist_yaw = 0.0, wrist_pitch = 0.0;
                             WristAngles(frames[k], pitch[k], roll[k], y, elbow[k], &wrist_yaw, &wrist_pitch);
                             return wrist_yaw;
                           },
                           ranges[4]};
  HoldWhereIllDefined(weight, ranges[2], &wrist, &twist, &yaw);

  // wrist yaw and pitch, the yaw held near the wrist pitch's gimbal
  std::vector<double> wrist_yaw(n), wrist_pitch(n);
  for (int k = 0; k < n; ++k) {
    WristAngles(frames[k], pitch[k], roll[k], yaw[k], elbow[k], &wrist_yaw[k], &wrist_pitch[k]);
    weight[k] = SmoothStep((M_PI / 2.0 - std::abs(wrist_pitch[k])) / options.wrist_gimbal_rad);
  }
  HoldWhereIllDefined(weight, ranges[4], nullptr, &wrist_yaw);

  // every angle continuous: no joint jumps by 2 pi
  std::vector<double>* columns[6] = {&pitch, &roll, &yaw, &elbow, &wrist_yaw, &wrist_pitch};
  for (int j = 0; j < 6; ++j) {
    Unwrap(columns[j]);
    for (int k = 0; k < n; ++k) q(k, j) = (*columns[j])[k];
  }
  return q;
}

}  // namespace odori
