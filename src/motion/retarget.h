// Retarget: a parsed BVH clip to HRP-2 joint angles at 200 Hz by geometric
// inverse kinematics (thesis ch. 2.1-2.2), plus the hand targets of (5.2).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "motion/arm_ik.h"
#include "motion/joint_trajectory.h"
#include "motion/motion_error.h"  // MotionInputError (file, line, rule); exit 2
#include "robot/robot_model.h"

namespace odori {

struct BvhClip;  // motion/bvh.h

struct RetargetOptions {
  double trim_start_s = 0.0;  // drop this much lead-in from the clip [s]
  double rate_hz = kControlRateHz;
  std::string dialect_file;       // optional YAML joint->segment mapping; empty = detect
  double hand_opening_rad = 0.0;  // the hands (JOINT6) are held at this angle
  ArmIkOptions ik;                // singularity thresholds of the arm IK
};

// How far the raw retargeted motion exceeds the robot's limits, per joint.
struct JointExcess {
  std::string joint;
  double peak_velocity = 0.0;           // [rad/s], whole-turn steps excluded
  double velocity_limit = 0.0;          // [rad/s], the model's
  double range_excess_rad = 0.0;        // max distance outside the range, 0 inside
  double fraction_outside_range = 0.0;  // share of samples outside the range
  int turn_steps = 0;                   // sample-to-sample steps > pi: whole-turn steps of KeepWithinTurn
};

struct RetargetResult {
  JointTrajectory trajectory;  // all joints of the model, 200 Hz [rad]
  HandTargets hands;           // wrists in the chest frame, robot-scaled [m]
  std::string dialect;         // "cmu", "bandai", "builtin:demo" or the YAML file
  double source_rate_hz = 0.0;
  int source_frames = 0;
  std::vector<JointExcess> excess;  // one per joint of the model
};

// HRP-2's 18 actuated joints in model order: CHEST_JOINT0, CHEST_JOINT1,
// HEAD_JOINT0, HEAD_JOINT1, RARM_JOINT0..6, LARM_JOINT0..6.
const std::vector<std::string>& Hrp2JointNames();

// The robot's arms for the hand targets (5.2), in the chest frame (CHEST_LINK1).
struct ArmGeometry {
  Eigen::Vector3d right_shoulder{0.008, -0.28, 0.181};  // shoulder joint origin [m]
  Eigen::Vector3d left_shoulder{0.008, 0.28, 0.181};    // [m]
  double right_length = 0.5;                            // shoulder to wrist pitch origin, arm straight [m]
  double left_length = 0.5;                             // [m]
};

// Reads the shoulders and arm lengths from the model's forward kinematics
// (RobotModel::HandPosition at the zero pose and at shoulder pitch -pi/2).
// @throws std::logic_error if the model's arm does not follow the HRP-2
// conventions (hanging along -z at zero, pitch about y).
ArmGeometry ArmGeometryFromModel(const RobotModel& robot);

// The model-free core of Retarget: the trajectory has Hrp2JointNames() in that
// order and `excess` is empty. Steps, each documented where it is coded:
//  1. dialect: options.dialect_file, else detected from the joint names;
//  2. BVH forward kinematics per source frame; anatomical frames of pelvis,
//     chest and head (x forward, y left, z up) from the dialect's axes;
//  3. chest yaw/pitch = ZYX angles of the chest relative to the pelvis, neck
//     yaw/pitch = of the head relative to the chest; arm angles by SolveArmIk
//     from the upper arm and forearm directions and the hand's orientation in
//     the chest frame (the hand's HRP-2 axes from the forearm's bone and the
//     elbow's principal flexion axis over the clip);
//     the hands (JOINT6) at options.hand_opening_rad;
//  4. hand targets: robot shoulder + (robot arm length / human arm length) x
//     (human wrist - human shoulder), in the chest frame;
//  5. every angle unwrapped at the source rate, then the lead-in
//     options.trim_start_s dropped and the rest resampled to options.rate_hz
//     by Catmull-Rom (motion/resample.h); the result starts at t0_s = 0;
//  6. each angle kept within a turn of its range (KeepWithinTurn in
//     motion/arm_ik.h): a whole-turn step only where the motion is half a
//     turn from the range, counted in JointExcess::turn_steps.
// @throws MotionInputError on a bad option, a clip lacking a segment, or a
// trim not shorter than the clip.
RetargetResult RetargetClip(const BvhClip& clip, const ArmGeometry& arms, const RetargetOptions& options);

// Per joint of `joints`: peak |velocity| (central differences of the samples,
// one-sided at the ends, taken modulo 2 pi so a whole-turn step does not
// count as motion), how far and how often the samples leave the joint's
// range, and the number of steps larger than pi. A joint absent from the
// trajectory gets zeros.
std::vector<JointExcess> MeasureExcess(const JointTrajectory& trajectory,
                                       const std::vector<JointInfo>& joints);

// The trajectory with its columns in the order of `names`.
// @throws std::invalid_argument naming a joint the trajectory lacks.
JointTrajectory ReorderJoints(const JointTrajectory& trajectory, const std::vector<std::string>& names);

// RetargetClip with the model's arm geometry, the joints in the model's order
// (robot.JointNames()) and the excess against the model's limits.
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
