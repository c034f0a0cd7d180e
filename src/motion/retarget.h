// Retarget: a parsed BVH clip to HRP-2 joint angles at 200 Hz by geometric
// inverse kinematics (thesis ch. 2.1-2.2), plus the hand targets of (5.2).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "motion/joint_trajectory.h"
#include "robot/robot_model.h"

namespace odori {

struct BvhClip;  // motion/bvh.h

// Bad motion input (file, line, what was expected). Callers map it to exit 2.
class MotionInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RetargetOptions {
  double trim_start_s = 0.0;     // drop this much lead-in from the clip [s]
  double rate_hz = kControlRateHz;
  std::string dialect_file;      // optional YAML joint->segment mapping; empty = detect
  double hand_opening_rad = 0.0; // the hands (JOINT6) are held at this angle
};

// How far the raw retargeted motion exceeds the robot's limits, per joint.
struct JointExcess {
  std::string joint;
  double peak_velocity = 0.0;        // [rad/s]
  double velocity_limit = 0.0;       // [rad/s], the model's
  double range_excess_rad = 0.0;     // max distance outside the range, 0 inside
  double fraction_outside_range = 0.0;  // share of samples outside the range
};

struct RetargetResult {
  JointTrajectory trajectory;  // all joints of the model, 200 Hz [rad]
  HandTargets hands;           // wrists in the chest frame, robot-scaled [m]
  std::string dialect;         // "cmu", "bandai", "builtin:demo" or the YAML file
  double source_rate_hz = 0.0;
  int source_frames = 0;
  std::vector<JointExcess> excess;  // one per joint of the model
};

// @throws MotionInputError on a clip lacking a needed segment (names it).
RetargetResult Retarget(const BvhClip& clip, const RobotModel& robot, const RetargetOptions& options);

// Parses and retargets a BVH file. @throws MotionInputError (file, line, rule).
RetargetResult RetargetFile(const std::string& bvh_path, const RobotModel& robot,
                            const RetargetOptions& options);

// The built-in synthetic dance `builtin:demo` (about 10 s: waves, a clap,
// arms crossing in front of the chest, fast gestures beyond the velocity
// limits), generated in code.
RetargetResult MakeDemoDance(const RobotModel& robot, const RetargetOptions& options);

}  // namespace odori
