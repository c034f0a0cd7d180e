// Geometric inverse kinematics of one HRP-2 arm from segment directions, in
// the robot's chest frame (CHEST_LINK1: x forward, y left, z up), with
// HRP-2's conventions (models/hrp2_upper.xml, hrp2/PARAMETERS.md): zero pose
// = arm hanging along -z with the elbow straight; shoulder pitch about y,
// roll about x, yaw about z, elbow pitch about y, wrist yaw about z, wrist
// pitch about y; all joint origins with zero rotation. The same formulas
// serve both sides (the left arm mirrors y; its roll range is mirrored).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "motion/angle_continuity.h"

namespace odori {

// q = (shoulder pitch, roll, yaw, elbow pitch, wrist yaw, wrist pitch) [rad],
// JOINT0..JOINT5 of RARM/LARM.
using ArmAngles = Eigen::Matrix<double, 6, 1>;

// In the chest frame: unit directions shoulder->elbow and elbow->wrist, the
// hand's orientation as HRP-2 hand-link axes (columns x, y, z; the hand
// points along -z; at the zero pose the identity), and the elbow's flexion
// axis (flexion is a negative rotation about it, as HRP-2's elbow pitch
// about its y axis; +y at the zero pose), zero where unknown. The axis tells
// the upper arm's twist, which the forearm direction leaves open when the
// elbow is straight.
struct ArmDirections {
  Eigen::Vector3d upper_arm = -Eigen::Vector3d::UnitZ();
  Eigen::Vector3d forearm = -Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d hand_frame = Eigen::Matrix3d::Identity();
  Eigen::Vector3d elbow_axis = Eigen::Vector3d::Zero();
  Eigen::Vector3d hand() const { return -hand_frame.col(2); }  // pointing direction
};

// Rotation of the frame after the first `num_joints` arm joints, relative to
// the chest: Ry(q0) Rx(q1) Rz(q2) Ry(q3) Rz(q4) Ry(q5), truncated.
Eigen::Matrix3d ArmRotation(const ArmAngles& q, int num_joints);

// Forward kinematics of the directions (the -z axes of the upper arm and the
// forearm), of the hand link's frame and of the elbow axis (the y axis after
// the shoulder's three joints).
ArmDirections ArmDirectionsFromAngles(const ArmAngles& q);

// Singular configurations: where an angle is ill-defined, it is held
// continuous from its neighbours instead of following noise (see SolveArmIk).
// Each threshold is the full width of a zone blended by smoothstep; poses
// farther than it from the singularity are solved exactly. 0.25 rad is the
// widest that keeps the tests' regular poses (arm >= 0.27 rad from the y
// axis, elbow bent >= 0.3 rad, |wrist pitch| <= 1.3 rad) exact; on the real
// clips it holds more of the whirling near-singular angles than 0.15 did
// (less range excess, smaller steps) but cannot remove a genuine winding.
struct ArmIkOptions {
  double straight_elbow_rad = 0.25;  // shoulder yaw ill-defined below this elbow bend [rad]
  double sideways_arm_rad = 0.25;    // shoulder pitch ill-defined within this angle of the +-y axis [rad]
  double wrist_gimbal_rad = 0.25;    // wrist yaw ill-defined within this of a 90 degree wrist pitch [rad]
};

// The arm joints' ranges (JOINT0..JOINT5) the IK's held angles aim for;
// unlimited by default.
using ArmRanges = std::array<AngleRange, 6>;

// Solves a time series of frames (rows of the result = frames, columns = q).
//  - upper arm u = (-sin q0 cos q1, sin q1, -cos q0 cos q1):
//    q0 = atan2(-u_x, -u_z), then q1 solved for that q0: with
//    v = Ry(q0)^T u, q1 = atan2(v_y, -v_z) (= asin(u_y) for the raw q0);
//  - forearm in the frame after q0, q1: f' = (-sin q3 cos q2, -sin q3 sin q2, -cos q3)
//    with the elbow flexed (q3 = -angle(u, f) <= 0), q2 = atan2(f'_y, f'_x);
//    near a straight elbow, where f' leaves q2 open, q2 is held along the
//    twist that the elbow axis a gives, a' = (Ry Rx)^T a: atan2(-a'_x, a'_y)
//    (the guide of HoldWhereIllDefined), so the shoulder yaw follows the
//    human's upper-arm rotation instead of passing the twist to the wrist;
//  - hand relative to the forearm frame, W = R_forearm^T R_hand = Rz(q4)
//    Ry(q5) Rx(r): q4 = atan2(W10, W00), q5 = atan2(-W20, hypot(W00, W10));
//    the roll r (no HRP-2 joint) is dropped. The wrist yaw thus takes the
//    human forearm's twist (pronation) relative to the elbow plane.
// Near a singularity (arm within sideways_arm_rad of the y axis for q0,
// elbow bend < straight_elbow_rad for q2, |q5| within wrist_gimbal_rad of
// pi/2 for q4) the angle is held by HoldWhereIllDefined (motion/
// angle_continuity.h) with weight w = smoothstep(distance / threshold); the
// later angles of the chain are solved for the held value (q1 for the held
// q0, so the upper arm stays within the zone's angle of the human's: any q0
// reaches u to within its angle from the y axis; the wrist still matches the
// hand). At these singularities the held joint is coaxial with a later one
// (q0 with q2 when the arm is along y, q2 with q4 when the elbow is
// straight), which takes up whatever the held angle does not turn. Where the
// held angle may end on either of two branches (a turn apart), the one
// chosen keeps the held joint and the coaxial joint closest to `ranges`
// (HoldWhereIllDefined's rule), so an arm swinging through the sideways
// singularity goes the way round that stays in range instead of the shortest.
// An arm circling the y axis farther out than the zone winds q0 by a turn
// per circle, continuously: that winding is the human's and stays (it shows
// as range excess). Every column is continuous (unwrapped; the first frame
// in (-pi, pi] where well-defined). Exact (to rounding) for frames away from
// the singularities.
Eigen::MatrixXd SolveArmIk(const std::vector<ArmDirections>& frames, const ArmIkOptions& options,
                           const ArmRanges& ranges = ArmRanges());

}  // namespace odori
