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
  double peak_velocity = 0.0;           // [rad/s]
  double velocity_limit = 0.0;          // [rad/s], the model's
  double range_excess_rad = 0.0;        // max distance outside the range, 0 inside
  double fraction_outside_range = 0.0;  // share of samples outside the range
  int turn_steps = 0;                   // sample-to-sample steps > pi; 0 for every retargeted clip
};

struct RetargetResult {
  JointTrajectory trajectory;  // all joints of the model, 200 Hz [rad]
  HandTargets hands;           // wrists in the chest frame, robot-scaled [m]
  HandTargets elbows;          // the elbows alike (the skeleton the renderer draws); empty for the demo
  std::string dialect;         // "cmu", "bandai", "builtin:demo" or the YAML file
  double source_rate_hz = 0.0;
  int source_frames = 0;
  std::vector<JointExcess> excess;  // one per joint of the model
};

// HRP-2's 18 actuated joints in model order: CHEST_JOINT0, CHEST_JOINT1,
// HEAD_JOINT0, HEAD_JOINT1, RARM_JOINT0..6, LARM_JOINT0..6.
const std::vector<std::string>& Hrp2JointNames();

// The model the retarget drives must have exactly Hrp2JointNames() and the
// chest and wrist bodies of the hand term. @throws ModelError naming the
// model and the joints it lacks or has in excess.
void RequireRetargetModel(const RobotModel& robot);

// The robot's arms for the hand targets (5.2), in the chest frame
// (CHEST_LINK1), and the arm joints' ranges the IK's held angles aim for
// (defaults: HRP-2, hrp2/PARAMETERS.md).
struct ArmGeometry {
  Eigen::Vector3d right_shoulder{0.008, -0.28, 0.181};  // shoulder joint origin [m]
  Eigen::Vector3d left_shoulder{0.008, 0.28, 0.181};    // [m]
  double right_length = 0.5;                            // shoulder to wrist pitch origin, arm straight [m]
  double left_length = 0.5;                             // [m]
  ArmRanges right_ranges = {AngleRange{-3.14159, 1.0472}, AngleRange{-1.65806, 0.174533},
                            AngleRange{-1.6057, 1.6057},  AngleRange{-2.3911, 0.0349066},
                            AngleRange{-1.6057, 1.6057},  AngleRange{-1.6057, 1.6057}};  // JOINT0..5 [rad]
  ArmRanges left_ranges = {AngleRange{-3.14159, 1.0472}, AngleRange{-0.174533, 1.65806},
                           AngleRange{-1.6057, 1.6057},  AngleRange{-2.3911, 0.0349066},
                           AngleRange{-1.6057, 1.6057},  AngleRange{-1.6057, 1.6057}};  // JOINT0..5 [rad]
};

// Reads the shoulders and arm lengths from the model's forward kinematics
// (RobotModel::HandPosition at the zero pose and at shoulder pitch -pi/2)
// and the arm ranges from its joint table.
// @throws ModelError if the model is not one RequireRetargetModel accepts, or
// its arm does not follow the HRP-2 conventions (hanging along -z at zero,
// pitch about y).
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
//     elbow's principal flexion axis over the clip; that axis in each frame
//     also gives the shoulder yaw at a straight elbow), the angles it holds
//     at the arm's singularities ending on the branch nearest arms.*_ranges;
//     the hands (JOINT6) at options.hand_opening_rad;
//  4. hand targets: robot shoulder + (robot arm length / human arm length) x
//     (human wrist - human shoulder), in the chest frame; the elbows alike;
//  5. every angle unwrapped at the source rate, then the lead-in
//     options.trim_start_s dropped and the rest resampled to options.rate_hz
//     by Catmull-Rom (motion/resample.h); the result starts at t0_s = 0;
// Every column is continuous (motion/angle_continuity.h): the IK's angles and
// the trunk's are unwrapped at the source rate, so no sample-to-sample step
// exceeds pi and no joint jumps by 2 pi (issue #3).
// @throws MotionInputError on a bad option, a clip lacking a segment, or a
// trim not shorter than the clip.
RetargetResult RetargetClip(const BvhClip& clip, const ArmGeometry& arms, const RetargetOptions& options);

// Per joint of `joints`: peak |velocity| (central differences of the samples,
// one-sided at the ends), how far and how often the samples leave the
// joint's range, and the number of steps larger than pi (a check: Retarget's
// series are continuous). A joint absent from the trajectory gets zeros.
std::vector<JointExcess> MeasureExcess(const JointTrajectory& trajectory,
                                       const std::vector<JointInfo>& joints);

// The trajectory with its columns in the order of `names`.
// @throws std::invalid_argument naming a joint the trajectory lacks.
JointTrajectory ReorderJoints(const JointTrajectory& trajectory, const std::vector<std::string>& names);

// Shifts each joint's whole series by the one multiple of 2 pi that brings it
// into the joint's range for the most samples (TurnOffsetIntoRange); joints
// of `joints` absent from the trajectory, or unlimited, are left alone.
// Retarget calls it; call it again after cutting a trajectory to a window,
// so the turn suits the samples kept.
void ShiftTurnsIntoRange(const std::vector<JointInfo>& joints, JointTrajectory* trajectory);

// RetargetClip with the model's arm geometry, the joints in the model's order
// (robot.JointNames()) and the excess against the model's limits; before the
// excess is measured, each joint's whole series is shifted by one multiple
// of 2 pi (ShiftTurnsIntoRange).
// A joint that winds (the human circles an arm) stays continuous and shows
// its winding as range excess; the fit clamps it to the range.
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
