// JointTrajectory: joint angles sampled uniformly in time (200 Hz by default),
// the value passed from motion/ to fit/ and sim/.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace odori {

inline constexpr double kControlRateHz = 200.0;  // HRP-2's input rate [Hz]
// Input limits (README "Reliability"): the longest motion odori takes, 24 h
// (17.3 M samples at 200 Hz, within an int), and the fewest samples a fit
// of cubic B-splines can use (one span has 4 control points).
inline constexpr double kMaxMotionSeconds = 86400.0;
inline constexpr int kMinMotionSamples = 4;

struct JointTrajectory {
  double t0_s = 0.0;                     // time of the first sample [s]
  double rate_hz = kControlRateHz;       // samples per second [Hz]
  std::vector<std::string> joint_names;  // column names
  Eigen::MatrixXd angles;                // num_samples x num_joints [rad]

  int num_samples() const { return static_cast<int>(angles.rows()); }
  int num_joints() const { return static_cast<int>(angles.cols()); }
  double dt() const { return 1.0 / rate_hz; }
  double time(int sample) const { return t0_s + sample / rate_hz; }
  double duration_s() const { return num_samples() > 0 ? (num_samples() - 1) / rate_hz : 0.0; }
  // Column index of `name`, or -1.
  int JointIndex(const std::string& name) const {
    for (size_t i = 0; i < joint_names.size(); ++i)
      if (joint_names[i] == name) return static_cast<int>(i);
    return -1;
  }
};

// The human wrists in the robot's chest frame, scaled to the robot's arm
// length, for the thesis's hand term (5.2). Same sampling as the trajectory.
struct HandTargets {
  Eigen::MatrixXd right;  // num_samples x 3 [m]
  Eigen::MatrixXd left;   // num_samples x 3 [m]
};

}  // namespace odori
