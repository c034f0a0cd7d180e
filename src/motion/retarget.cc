#include "motion/retarget.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <algorithm>
#include <limits>
#include <sstream>

#include "motion/bvh.h"
#include "motion/bvh_kinematics.h"
#include "motion/resample.h"
#include "motion/skeleton_dialect.h"

namespace odori {
namespace {

constexpr double kMinDirectionNorm = 1e-12;  // below this a bone has no direction [file units]
constexpr double kMinFlexion = 1e-12;        // [rad^2] summed squared elbow rotation of a bending elbow

// Columns of the retargeted trajectory (Hrp2JointNames() order).
constexpr int kChestYaw = 0, kChestPitch = 1, kNeckYaw = 2, kNeckPitch = 3, kRightArm = 4, kLeftArm = 11;
constexpr int kNumHrp2Joints = 18;
constexpr int kArmJoints = 6;  // JOINT0..JOINT5 solved by IK
constexpr int kHandJoint = 6;  // JOINT6, held open

// Anatomical frame (columns x forward, y left, z up) of a segment whose
// local `up` and `left` axes are given: left exact, up orthogonalized.
Eigen::Matrix3d AnatomicalFrame(const Eigen::Matrix3d& global, const Eigen::Vector3d& up,
                                const Eigen::Vector3d& left) {
  const Eigen::Vector3d y = (global * left).normalized();
  const Eigen::Vector3d z = (global * up - (global * up).dot(y) * y).normalized();
  Eigen::Matrix3d frame;
  frame.col(0) = y.cross(z);
  frame.col(1) = y;
  frame.col(2) = z;
  return frame;
}

// Yaw about z then pitch about y of R = Rz(yaw) Ry(pitch) Rx(roll); roll is
// dropped (HRP-2's chest and neck have no roll joint).
void YawPitch(const Eigen::Matrix3d& r, double* yaw, double* pitch) {
  *yaw = std::atan2(r(1, 0), r(0, 0));
  *pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
}

// HRP-2 forearm axes in the human forearm joint's local frame (columns x, y,
// z): z = minus the bone (the direction of the hand joint's OFFSET); y = the
// elbow's flexion axis, taken from the clip as the principal axis of the
// elbow joint's local rotation vectors over all frames, signed so that
// flexion is a negative rotation about it (HRP-2's elbow flexes with q3 < 0);
// x = y x z. The hand joint's local frame coincides with the forearm's at
// zero hand rotation, so the same axes give the hand's HRP-2 frame.
Eigen::Matrix3d ForearmAxes(const BvhClip& clip, int forearm, int hand) {
  const Eigen::Vector3d bone_offset = clip.joints[hand].offset;
  if (bone_offset.norm() <= kMinDirectionNorm) {
    throw MotionInputError(clip.origin + ":" + std::to_string(clip.joints[hand].line) + ": hand joint '" +
                           clip.joints[hand].name + "' has a zero OFFSET, so the forearm has no direction");
  }
  const Eigen::Vector3d bone = bone_offset.normalized();
  // principal rotation axis of the elbow
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  std::vector<Eigen::Vector3d> rotations(clip.num_frames());
  for (int f = 0; f < clip.num_frames(); ++f) {
    const Eigen::AngleAxisd aa(BvhLocalRotation(clip, forearm, f));
    rotations[f] = aa.angle() * aa.axis();
    scatter += rotations[f] * rotations[f].transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  Eigen::Vector3d axis = eigen.eigenvectors().col(2);
  axis -= axis.dot(bone) * bone;
  if (eigen.eigenvalues()[2] <= kMinFlexion || axis.norm() <= kMinDirectionNorm) {
    // an elbow that never bends: any axis across the bone
    const int least = bone.cwiseAbs().minCoeff() == std::abs(bone.x())
                          ? 0
                          : (std::abs(bone.y()) <= std::abs(bone.z()) ? 1 : 2);
    axis = Eigen::Vector3d::Unit(least) - bone[least] * bone;
  }
  axis.normalize();
  double flexion = 0.0;
  for (const Eigen::Vector3d& r : rotations) flexion += r.dot(axis);
  if (flexion > 0.0) axis = -axis;
  Eigen::Matrix3d axes;
  axes.col(2) = -bone;
  axes.col(1) = axis;
  axes.col(0) = axis.cross(-bone);
  return axes;
}

Eigen::Vector3d Direction(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const BvhClip& clip,
                          const std::string& what) {
  const Eigen::Vector3d d = to - from;
  if (d.norm() <= kMinDirectionNorm)
    throw MotionInputError(clip.origin + ": the " + what + " has zero length");
  return d.normalized();
}

void CheckOptions(const RetargetOptions& options, const std::string& origin) {
  if (!(options.trim_start_s >= 0.0) || !(options.trim_start_s <= kMaxMotionSeconds)) {
    throw MotionInputError(origin + ": motion.trim_start_s = " + std::to_string(options.trim_start_s) +
                           " must be in [0, 86400] s");
  }
  if (!(options.rate_hz > 0.0) || !(options.rate_hz <= 1000.0)) {
    throw MotionInputError(origin + ": motion.rate_hz = " + std::to_string(options.rate_hz) + " must be in (0, 1000]");
  }
}

}  // namespace

const std::vector<std::string>& Hrp2JointNames() {
  static const std::vector<std::string> kNames = {
      "CHEST_JOINT0", "CHEST_JOINT1", "HEAD_JOINT0", "HEAD_JOINT1", "RARM_JOINT0", "RARM_JOINT1",
      "RARM_JOINT2",  "RARM_JOINT3",  "RARM_JOINT4", "RARM_JOINT5", "RARM_JOINT6", "LARM_JOINT0",
      "LARM_JOINT1",  "LARM_JOINT2",  "LARM_JOINT3", "LARM_JOINT4", "LARM_JOINT5", "LARM_JOINT6"};
  return kNames;
}

void RequireRetargetModel(const RobotModel& robot) {
  const std::vector<std::string> model = robot.JointNames();
  const std::vector<std::string>& needed = Hrp2JointNames();
  auto join_missing = [](const std::vector<std::string>& names, const std::vector<std::string>& in) {
    std::string text;
    for (const std::string& name : names)
      if (std::find(in.begin(), in.end(), name) == in.end()) text += (text.empty() ? "" : ", ") + name;
    return text;
  };
  std::string all;
  for (const std::string& name : needed) all += (all.empty() ? "" : " ") + name;
  if (const std::string missing = join_missing(needed, model); !missing.empty())
    throw ModelError(robot.path() + ": lacks the joint(s) " + missing + " that odori's HRP-2 retarget drives (it needs " +
                     all + ")");
  if (const std::string extra = join_missing(model, needed); !extra.empty())
    throw ModelError(robot.path() + ": has joint(s) " + extra + " that odori's HRP-2 retarget does not drive (it needs " +
                     "exactly " + all + ")");
  if (!robot.has_hand_frames())
    throw ModelError(robot.path() + ": lacks the chest body CHEST_LINK1 or a wrist body RARM_LINK5/LARM_LINK5 that the " +
                     "hand term of the fit needs");
}

ArmGeometry ArmGeometryFromModel(const RobotModel& robot) {
  constexpr double kConventionTolerance = 1e-6;  // [m]
  RequireRetargetModel(robot);
  ArmGeometry arms;
  for (Side side : {Side::kRight, Side::kLeft}) {
    const std::string pitch_joint = side == Side::kRight ? "RARM_JOINT0" : "LARM_JOINT0";
    Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.num_joints());
    const Eigen::Vector3d hanging = robot.HandPosition(side, q);
    q[robot.JointIndex(pitch_joint)] = -M_PI / 2.0;
    const Eigen::Vector3d forward = robot.HandPosition(side, q);
    // hanging = s - L z, forward = s + L x
    const double length = forward.x() - hanging.x();
    const Eigen::Vector3d shoulder = hanging + Eigen::Vector3d(0.0, 0.0, length);
    if (length <= 0.0 ||
        (forward - (shoulder + Eigen::Vector3d(length, 0.0, 0.0))).norm() > kConventionTolerance) {
      throw ModelError(
          robot.path() + ": the " + pitch_joint +
          " arm does not hang along -z at zero and swing forward at pitch -pi/2 (HRP-2 conventions)");
    }
    (side == Side::kRight ? arms.right_shoulder : arms.left_shoulder) = shoulder;
    (side == Side::kRight ? arms.right_length : arms.left_length) = length;
    ArmRanges& ranges = side == Side::kRight ? arms.right_ranges : arms.left_ranges;
    for (int j = 0; j < kArmJoints; ++j) {
      const JointInfo& info =
          robot.Joint((side == Side::kRight ? "RARM_JOINT" : "LARM_JOINT") + std::to_string(j));
      ranges[j] = AngleRange{info.range_lower, info.range_upper};
    }
  }
  return arms;
}

RetargetResult RetargetClip(const BvhClip& clip, const ArmGeometry& arms, const RetargetOptions& options) {
  CheckOptions(options, clip.origin);
  // what the trim leaves, before any work: a fit needs kMinMotionSamples
  const int n = clip.num_frames();
  const double dt = clip.frame_time_s;
  const int num_out = ResampledCount(n, dt, options.trim_start_s, options.rate_hz);
  if (num_out < kMinMotionSamples) {
    std::ostringstream msg;
    msg << clip.origin << ": the clip lasts " << (n - 1) * dt << " s (" << n << " frames at Frame Time " << dt
        << " s); after motion.trim_start_s = " << options.trim_start_s << " s it leaves " << num_out
        << " samples at " << options.rate_hz << " Hz, and the fit needs at least " << kMinMotionSamples;
    throw MotionInputError(msg.str());
  }
  // 1. dialect and segment joints
  const SkeletonDialect dialect =
      options.dialect_file.empty() ? DetectDialect(clip) : LoadDialectFile(options.dialect_file);
  const std::array<int, kNumSegments> seg = ResolveSegments(clip, dialect);
  auto at = [&seg](Segment s) { return seg[static_cast<int>(s)]; };
  const int pelvis = static_cast<int>(Segment::kPelvis), chest = static_cast<int>(Segment::kChest),
            head = static_cast<int>(Segment::kHead);
  const Segment upper[2] = {Segment::kRightUpperArm, Segment::kLeftUpperArm};
  const Segment fore[2] = {Segment::kRightForearm, Segment::kLeftForearm};
  const Segment hand[2] = {Segment::kRightHand, Segment::kLeftHand};
  const Eigen::Matrix3d forearm_axes[2] = {ForearmAxes(clip, at(fore[0]), at(hand[0])),
                                           ForearmAxes(clip, at(fore[1]), at(hand[1]))};

  Eigen::MatrixXd raw = Eigen::MatrixXd::Zero(n, kNumHrp2Joints);
  std::vector<ArmDirections> directions[2] = {std::vector<ArmDirections>(n), std::vector<ArmDirections>(n)};
  Eigen::MatrixXd human_wrist[2] = {Eigen::MatrixXd(n, 3),
                                    Eigen::MatrixXd(n, 3)};  // wrist - shoulder, chest frame
  Eigen::MatrixXd human_elbow[2] = {Eigen::MatrixXd(n, 3), Eigen::MatrixXd(n, 3)};  // elbow - shoulder
  double human_length[2] = {0.0, 0.0};
  std::vector<double> trunk[4] = {std::vector<double>(n), std::vector<double>(n), std::vector<double>(n),
                                  std::vector<double>(n)};

  // 2.-3. per source frame: FK, anatomical frames, trunk angles, arm directions
  BvhPose pose;
  for (int f = 0; f < n; ++f) {
    BvhForwardKinematics(clip, f, &pose);
    const Eigen::Matrix3d pelvis_frame =
        AnatomicalFrame(pose.rotation[seg[pelvis]], dialect.up[pelvis], dialect.left[pelvis]);
    const Eigen::Matrix3d chest_frame =
        AnatomicalFrame(pose.rotation[seg[chest]], dialect.up[chest], dialect.left[chest]);
    const Eigen::Matrix3d head_frame =
        AnatomicalFrame(pose.rotation[seg[head]], dialect.up[head], dialect.left[head]);
    YawPitch(pelvis_frame.transpose() * chest_frame, &trunk[0][f], &trunk[1][f]);
    YawPitch(chest_frame.transpose() * head_frame, &trunk[2][f], &trunk[3][f]);
    const Eigen::Matrix3d to_chest = chest_frame.transpose();
    for (int s = 0; s < 2; ++s) {
      const Eigen::Vector3d& shoulder = pose.position[at(upper[s])];
      const Eigen::Vector3d& elbow = pose.position[at(fore[s])];
      const Eigen::Vector3d& wrist = pose.position[at(hand[s])];
      directions[s][f].upper_arm = to_chest * Direction(shoulder, elbow, clip, "upper arm");
      directions[s][f].forearm = to_chest * Direction(elbow, wrist, clip, "forearm");
      directions[s][f].hand_frame = to_chest * pose.rotation[at(hand[s])] * forearm_axes[s];
      directions[s][f].elbow_axis = to_chest * pose.rotation[at(fore[s])] * forearm_axes[s].col(1);
      human_wrist[s].row(f) = (to_chest * (wrist - shoulder)).transpose();
      human_elbow[s].row(f) = (to_chest * (elbow - shoulder)).transpose();
      human_length[s] += ((elbow - shoulder).norm() + (wrist - elbow).norm()) / n;
    }
  }
  for (int c = 0; c < 4; ++c) {
    Unwrap(&trunk[c]);
    for (int f = 0; f < n; ++f) raw(f, kChestYaw + c) = trunk[c][f];
  }
  static_assert(kChestPitch == 1 && kNeckYaw == 2 && kNeckPitch == 3, "trunk columns are 0..3");
  for (int s = 0; s < 2; ++s) {
    const int first = s == 0 ? kRightArm : kLeftArm;
    raw.block(0, first, n, kArmJoints) =
        SolveArmIk(directions[s], options.ik, s == 0 ? arms.right_ranges : arms.left_ranges);
    raw.col(first + kHandJoint).setConstant(options.hand_opening_rad);
  }

  // 5. trim the lead-in and resample to the control rate (num_out above)
  RetargetResult result;
  result.dialect = dialect.name;
  result.source_rate_hz = clip.rate_hz();
  result.source_frames = n;
  result.trajectory.t0_s = 0.0;
  result.trajectory.rate_hz = options.rate_hz;
  result.trajectory.joint_names = Hrp2JointNames();
  result.trajectory.angles = ResampleCatmullRom(raw, dt, options.trim_start_s, options.rate_hz, num_out);

  // 4. hand targets Pos of thesis eq. (5.2), scaled to the robot's arm length
  // and resampled alike
  const Eigen::Vector3d robot_shoulder[2] = {arms.right_shoulder, arms.left_shoulder};
  const double robot_length[2] = {arms.right_length, arms.left_length};
  for (int s = 0; s < 2; ++s) {
    const double scale = robot_length[s] / human_length[s];
    Eigen::MatrixXd target = human_wrist[s] * scale, elbow = human_elbow[s] * scale;
    target.rowwise() += robot_shoulder[s].transpose();
    elbow.rowwise() += robot_shoulder[s].transpose();
    (s == 0 ? result.hands.right : result.hands.left) =
        ResampleCatmullRom(target, dt, options.trim_start_s, options.rate_hz, num_out);
    (s == 0 ? result.elbows.right : result.elbows.left) =
        ResampleCatmullRom(elbow, dt, options.trim_start_s, options.rate_hz, num_out);
  }
  return result;
}

std::vector<JointExcess> MeasureExcess(const JointTrajectory& trajectory,
                                       const std::vector<JointInfo>& joints) {
  std::vector<JointExcess> excess;
  const int n = trajectory.num_samples();
  for (const JointInfo& info : joints) {
    JointExcess e;
    e.joint = info.name;
    e.velocity_limit = info.velocity_limit;
    const int c = trajectory.JointIndex(info.name);
    if (c >= 0 && n > 0) {
      const Eigen::VectorXd q = trajectory.angles.col(c);
      int outside = 0;
      e.turn_steps = CountTurnSteps(q);
      for (int k = 0; k < n; ++k) {
        // velocity: central differences, one-sided at the ends
        if (n > 1) {
          const int a = std::max(0, k - 1), b = std::min(n - 1, k + 1);
          const double v = (q[b] - q[a]) / ((b - a) * trajectory.dt());
          e.peak_velocity = std::max(e.peak_velocity, std::abs(v));
        }
        const double beyond = std::max(info.range_lower - q[k], q[k] - info.range_upper);
        if (beyond > 0.0) {
          ++outside;
          e.range_excess_rad = std::max(e.range_excess_rad, beyond);
        }
      }
      e.fraction_outside_range = static_cast<double>(outside) / n;
    }
    excess.push_back(e);
  }
  return excess;
}

JointTrajectory ReorderJoints(const JointTrajectory& trajectory, const std::vector<std::string>& names) {
  JointTrajectory out;
  out.t0_s = trajectory.t0_s;
  out.rate_hz = trajectory.rate_hz;
  out.joint_names = names;
  out.angles.resize(trajectory.num_samples(), static_cast<int>(names.size()));
  for (size_t j = 0; j < names.size(); ++j) {
    const int c = trajectory.JointIndex(names[j]);
    if (c < 0) throw std::invalid_argument("the retargeted trajectory has no joint '" + names[j] + "'");
    out.angles.col(static_cast<int>(j)) = trajectory.angles.col(c);
  }
  return out;
}

void ShiftTurnsIntoRange(const std::vector<JointInfo>& joints, JointTrajectory* trajectory) {
  for (const JointInfo& info : joints) {
    const int c = trajectory->JointIndex(info.name);
    if (c < 0) continue;
    const int turns =
        TurnOffsetIntoRange(trajectory->angles.col(c), AngleRange{info.range_lower, info.range_upper});
    trajectory->angles.col(c).array() += 2.0 * M_PI * turns;
  }
}

RetargetResult Retarget(const BvhClip& clip, const RobotModel& robot, const RetargetOptions& options) {
  RetargetResult result = RetargetClip(clip, ArmGeometryFromModel(robot), options);
  result.trajectory = ReorderJoints(result.trajectory, robot.JointNames());
  ShiftTurnsIntoRange(robot.joints(), &result.trajectory);
  result.excess = MeasureExcess(result.trajectory, robot.joints());
  return result;
}

RetargetResult RetargetFile(const std::string& bvh_path, const RobotModel& robot,
                            const RetargetOptions& options) {
  return Retarget(ParseBvhFile(bvh_path), robot, options);
}

}  // namespace odori
