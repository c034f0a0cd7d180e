// Replay: the reference played on the simulated HRP-2 with its position
// servos and its own safety rule, stop when a joint's tracking error passes a
// threshold (thesis ch. 1.2; hrpsys SoftErrorLimiter).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "motion/joint_trajectory.h"
#include "robot/robot_model.h"

namespace odori {

enum class CommandInterpolation { kHold, kLinear };

struct ReplayOptions {
  double physics_dt_s = 0.001;                 // replay.physics_dt_s [s]
  CommandInterpolation interpolation = CommandInterpolation::kLinear;
  double stop_fraction_of_range = 0.02;        // threshold = fraction * range
  std::optional<double> stop_rad;              // absolute threshold, overrides the fraction
  bool self_collision = true;
};

struct StopEvent {
  double time_s = 0.0;
  std::string joint;        // empty when the stop is a simulator failure
  double error_rad = 0.0;
  double threshold_rad = 0.0;
  std::string reason;       // "tracking error" or MuJoCo's warning
};

struct ContactEvent {
  double time_s = 0.0;      // first time the pair touched
  std::string body1, body2;
};

struct JointReplayStats {
  std::string joint;
  double max_tracking_error_rad = 0.0;
  double threshold_rad = 0.0;
  double error_ratio = 0.0;   // max error / threshold
  double peak_torque = 0.0;   // |actuator torque| max [N m]
  double effort_limit = 0.0;
  double torque_ratio = 0.0;  // peak / effort
};

struct ReplayResult {
  bool completed = false;
  std::optional<StopEvent> stop;
  std::vector<JointReplayStats> joints;  // reference's joints, in order
  std::vector<ContactEvent> contacts;    // one per body pair, first touch
  // per control sample up to the stop (rows), one column per joint
  std::vector<std::string> joint_names;
  Eigen::VectorXd time_s;
  Eigen::MatrixXd commanded;  // [rad]
  Eigen::MatrixXd actual;     // [rad]
  Eigen::MatrixXd torque;     // actuator torque [N m]
  double simulated_s = 0.0;
};

// `commanded` has one column per joint name of the model it drives (others
// held at 0). Deterministic: the same input gives bit-identical output.
ReplayResult Replay(const RobotModel& robot, const JointTrajectory& commanded, const ReplayOptions& options);

}  // namespace odori
