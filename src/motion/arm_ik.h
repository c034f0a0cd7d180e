// Geometric inverse kinematics of one HRP-2 arm from segment directions, in
// the robot's chest frame (CHEST_LINK1: x forward, y left, z up), with
// HRP-2's conventions (models/hrp2_upper.xml, hrp2/PARAMETERS.md): zero pose
// = arm hanging along -z with the elbow straight; shoulder pitch about y,
// roll about x, yaw about z, elbow pitch about y, wrist yaw about z, wrist
// pitch about y; all joint origins with zero rotation. The same formulas
// serve both sides (the left arm mirrors y; its roll range is mirrored).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace odori {

// q = (shoulder pitch, roll, yaw, elbow pitch, wrist yaw, wrist pitch) [rad],
// JOINT0..JOINT5 of RARM/LARM.
using ArmAngles = Eigen::Matrix<double, 6, 1>;

// In the chest frame: unit directions shoulder->elbow and elbow->wrist, and
// the hand's orientation as HRP-2 hand-link axes (columns x, y, z; the hand
// points along -z; at the zero pose the identity).
struct ArmDirections {
  Eigen::Vector3d upper_arm = -Eigen::Vector3d::UnitZ();
  Eigen::Vector3d forearm = -Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d hand_frame = Eigen::Matrix3d::Identity();
  Eigen::Vector3d hand() const { return -hand_frame.col(2); }  // pointing direction
};

// Rotation of the frame after the first `num_joints` arm joints, relative to
// the chest: Ry(q0) Rx(q1) Rz(q2) Ry(q3) Rz(q4) Ry(q5), truncated.
Eigen::Matrix3d ArmRotation(const ArmAngles& q, int num_joints);

// Forward kinematics of the directions (the -z axes of the upper arm and the
// forearm) and of the hand link's frame.
ArmDirections ArmDirectionsFromAngles(const ArmAngles& q);

// Singular configurations: where an angle is ill-defined, it is held
// continuous from its neighbours instead of following noise (see SolveArmIk).
struct ArmIkOptions {
  double straight_elbow_rad = 0.15;  // shoulder yaw ill-defined below this elbow bend [rad]
  double sideways_arm_rad = 0.15;    // shoulder pitch ill-defined within this angle of the +-y axis [rad]
  double wrist_gimbal_rad = 0.15;    // wrist yaw ill-defined within this of a 90 degree wrist pitch [rad]
  // after resampling, Retarget keeps every angle within a turn of a centre
  // (KeepWithinTurn): the middle of HRP-2's range for shoulder pitch, 0 for
  // the others [rad]
  double shoulder_pitch_center_rad = -1.0472;
  double turn_margin_rad = 0.3;  // hysteresis of the whole-turn steps [rad]
};

// Solves a time series of frames (rows of the result = frames, columns = q).
//  - upper arm u = (-sin q0 cos q1, sin q1, -cos q0 cos q1):
//    q1 = asin(u_y), q0 = atan2(-u_x, -u_z);
//  - forearm in the frame after q0, q1: f' = (-sin q3 cos q2, -sin q3 sin q2, -cos q3)
//    with the elbow flexed (q3 = -angle(u, f) <= 0), q2 = atan2(f'_y, f'_x);
//  - hand relative to the forearm frame, W = R_forearm^T R_hand = Rz(q4)
//    Ry(q5) Rx(r): q4 = atan2(W10, W00), q5 = atan2(-W20, hypot(W00, W10));
//    the roll r (no HRP-2 joint) is dropped. The wrist yaw thus takes the
//    human forearm's twist (pronation) relative to the elbow plane.
// Near a singularity (elbow bend < straight_elbow_rad for q2, arm within
// sideways_arm_rad of the y axis for q0, |q5| within wrist_gimbal_rad of
// pi/2 for q4) the angle is blended, with weight
// w = smoothstep(distance / threshold), between its raw value and a linear
// interpolation in time between the nearest well-defined frames before and
// after (held constant at the clip ends; 0 if no frame is well-defined); the
// later angles of the chain are solved with the blended value, so the wrist
// still matches the hand. The result is continuous and is then unwrapped (no
// 2 pi jumps; the first frame in (-pi, pi]). Retarget keeps it within a turn
// of the range after resampling (KeepWithinTurn). Exact (to rounding) for
// frames away from the singularities.
Eigen::MatrixXd SolveArmIk(const std::vector<ArmDirections>& frames, const ArmIkOptions& options);

// The hold-continuous step of SolveArmIk on one angle series (period 2 pi):
// angle[k] = interp[k] + w[k] * wrap(raw[k] - interp[k]), weight in [0, 1],
// 1 = well-defined.
void HoldWhereIllDefined(const std::vector<double>& weight, std::vector<double>* angle);

// Removes 2 pi jumps: each sample is moved by a multiple of 2 pi to within pi
// of the previous one.
void Unwrap(std::vector<double>* angle);

// Keeps an unwrapped series within a turn of `center`: the first sample is
// moved by a multiple of 2 pi into [center - pi, center + pi); afterwards,
// where the series leaves [center - pi - margin, center + pi + margin] the
// rest of it steps by 2 pi back toward the centre. Unwrapping alone would let
// a joint drift by whole turns (an arm circling near the shoulder's pitch-roll
// singularity adds 2 pi to the pitch per circle); the steps happen only half
// a turn from the centre, outside HRP-2's ranges, where the robot could not
// follow the motion either. Returns the number of steps.
int KeepWithinTurn(double center, double margin, std::vector<double>* angle);

// Wraps an angle into (-pi, pi].
double WrapToPi(double angle);

// smoothstep(clamp(x, 0, 1)) = s^2 (3 - 2 s).
double SmoothStep(double x);

}  // namespace odori
