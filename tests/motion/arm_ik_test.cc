#include "motion/arm_ik.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace odori {
namespace {

constexpr double kRoundTripTolerance = 1e-9;     // [rad]
constexpr double kMaxStepNearSingularity = 0.1;  // [rad] per frame (the raw yaw jumps by pi)
constexpr double kDirectionTolerance = 1e-9;     // [rad]

// Random arm angles inside HRP-2's right-arm ranges, away from the IK's
// singular sets (elbow bent, arm not along the y axis, wrist pitch not near
// +-pi/2).
ArmAngles RandomRegularAngles(std::mt19937* rng) {
  std::uniform_real_distribution<double> pitch(-2.5, 0.6), roll(-1.3, 0.1), yaw(-1.5, 1.5), elbow(-2.3, -0.3),
      wrist_yaw(-1.5, 1.5), wrist_pitch(0.0, 1.3), sign(-1.0, 1.0);
  ArmAngles q;
  q << pitch(*rng), roll(*rng), yaw(*rng), elbow(*rng), wrist_yaw(*rng),
      wrist_pitch(*rng) * (sign(*rng) < 0 ? -1 : 1);
  return q;
}

TEST(ArmIkTest, ZeroPoseHangsDown) {
  const ArmDirections d = ArmDirectionsFromAngles(ArmAngles::Zero());
  EXPECT_NEAR((d.upper_arm - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, kRoundTripTolerance);
  EXPECT_NEAR((d.hand() - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, kRoundTripTolerance);
  EXPECT_NEAR((d.elbow_axis - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, kRoundTripTolerance);
  EXPECT_EQ(ArmDirections().elbow_axis, Eigen::Vector3d::Zero());  // unknown unless given
}

TEST(ArmIkTest, SignConventions) {
  // pitch < 0 raises the arm forward (+x); right roll < 0 abducts (-y);
  // elbow < 0 brings the forearm forward when the arm hangs
  ArmAngles q = ArmAngles::Zero();
  q[0] = -M_PI / 2;
  EXPECT_GT(ArmDirectionsFromAngles(q).upper_arm.x(), 0.99);
  q = ArmAngles::Zero();
  q[1] = -M_PI / 2;
  EXPECT_LT(ArmDirectionsFromAngles(q).upper_arm.y(), -0.99);
  q = ArmAngles::Zero();
  q[3] = -M_PI / 2;
  EXPECT_GT(ArmDirectionsFromAngles(q).forearm.x(), 0.99);
}

TEST(ArmIkTest, RandomRegularPosesRoundTrip) {
  std::mt19937 rng(7);
  std::vector<ArmAngles> truth;
  std::vector<ArmDirections> frames;
  for (int k = 0; k < 500; ++k) {
    truth.push_back(RandomRegularAngles(&rng));
    frames.push_back(ArmDirectionsFromAngles(truth.back()));
  }
  const Eigen::MatrixXd q = SolveArmIk(frames, ArmIkOptions());
  for (int k = 0; k < 500; ++k) {
    const ArmDirections back = ArmDirectionsFromAngles(q.row(k).transpose());
    EXPECT_NEAR((back.hand() - frames[k].hand()).norm(), 0.0, kRoundTripTolerance) << k;
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(q(k, j), truth[k][j], kRoundTripTolerance) << k << " " << j;
    EXPECT_NEAR(q(k, 4), truth[k][4], kRoundTripTolerance) << k;
    EXPECT_NEAR(q(k, 5), truth[k][5], kRoundTripTolerance) << k;
  }
}

TEST(ArmIkTest, ShoulderYawStaysContinuousThroughStraightElbow) {
  // the elbow straightens and bends again on the other side of the upper arm
  // (the hand keeps its orientation): the raw yaw would jump by pi at the
  // straight elbow. No elbow axis is given (a flip like this would make it
  // jump too), so the yaw is held along the chord
  std::vector<ArmDirections> frames;
  const int n = 400;
  for (int k = 0; k < n; ++k) {
    const double s = static_cast<double>(k) / (n - 1);
    ArmAngles q = ArmAngles::Zero();
    q[0] = -0.8;
    q[1] = -0.4;
    q[2] = 0.3;
    q[3] = -0.6 * std::abs(2 * s - 1);  // 0.6 -> 0 -> 0.6 rad of bend
    if (s > 0.5) {
      q[2] = 0.3 + M_PI;  // the bend continues through the other side
      q[4] = -M_PI;       // with the hand's orientation unchanged
    }
    frames.push_back(ArmDirectionsFromAngles(q));
    frames.back().elbow_axis.setZero();
  }
  const Eigen::MatrixXd q = SolveArmIk(frames, ArmIkOptions());
  for (int k = 1; k < n; ++k) {
    for (int j = 0; j < 6; ++j)
      EXPECT_LT(std::abs(q(k, j) - q(k - 1, j)), kMaxStepNearSingularity) << k << " " << j;
  }
  // the raw yaw turns by pi across the straight elbow; the held one spreads it
  EXPECT_NEAR(std::abs(q(n - 1, 2) - q(0, 2)), M_PI, kRoundTripTolerance);
  // away from the singular zone the directions are reproduced exactly
  for (int k : {0, n - 1}) {
    const ArmDirections back = ArmDirectionsFromAngles(q.row(k).transpose());
    EXPECT_NEAR((back.forearm - frames[k].forearm).norm(), 0.0, kRoundTripTolerance);
    EXPECT_NEAR((back.hand_frame - frames[k].hand_frame).norm(), 0.0, kRoundTripTolerance);
  }
}

TEST(ArmIkTest, ShoulderYawFollowsTheElbowAxisThroughStraightElbow) {
  // the elbow straightens and bends again while the upper arm twists (yaw
  // 0.3 -> 2.3 rad, unevenly): the forearm leaves the yaw open at the straight elbow,
  // the elbow axis gives it, so every angle is the truth
  std::vector<ArmDirections> frames;
  std::vector<ArmAngles> truth;
  const int n = 401;
  for (int k = 0; k < n; ++k) {
    const double s = static_cast<double>(k) / (n - 1);
    ArmAngles q;
    q << -0.8, -0.4, 0.3 + 2 * s * s, -0.6 * std::abs(2 * s - 1), 0.2, 0.3;
    truth.push_back(q);
    frames.push_back(ArmDirectionsFromAngles(q));
  }
  const Eigen::MatrixXd q = SolveArmIk(frames, ArmIkOptions());
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(q(k, j), truth[k][j], kRoundTripTolerance) << k << " " << j;
  }
  // without the axis the held yaw is the chord, not the twist (0.09 rad off
  // at the straight elbow)
  constexpr double kChordDeparture = 0.05;  // [rad]
  for (ArmDirections& frame : frames) frame.elbow_axis.setZero();
  const Eigen::MatrixXd chord = SolveArmIk(frames, ArmIkOptions());
  EXPECT_GT((chord.col(2) - q.col(2)).cwiseAbs().maxCoeff(), kChordDeparture);
}

TEST(ArmIkTest, ArmPassingNearTheSidewaysAxisStaysCloseAndContinuous) {
  // the upper arm sweeps from below to above along a great circle that passes
  // 0.05 rad from -y (the pitch-roll singularity): the raw pitch turns by
  // nearly pi within a few frames there. The held pitch spreads the turn
  // over the singular zone, the roll is solved for it, so the upper arm
  // stays within its distance from the y axis of the human's
  constexpr double kMiss = 0.05;  // [rad] closest approach to -y
  const Eigen::Vector3d closest(std::sin(kMiss), -std::cos(kMiss), 0.0);
  const int n = 400;
  std::vector<ArmDirections> frames;
  std::vector<double> from_axis;
  for (int k = 0; k < n; ++k) {
    const double t = -1.2 + 2.4 * k / (n - 1);
    const Eigen::Vector3d u = std::cos(t) * closest + std::sin(t) * Eigen::Vector3d::UnitZ();
    ArmAngles q;
    const double pitch = std::atan2(-u.x(), -u.z());
    q << pitch, std::asin(u.y()), 0.5 - pitch, -1.0, 0.2, 0.3;  // yaw keeps the twist p + q2 about y
    frames.push_back(ArmDirectionsFromAngles(q));
    from_axis.push_back(std::acos(std::min(1.0, std::abs(u.y()))));
  }
  ArmRanges ranges;
  ranges[0] = AngleRange{-3.14159, 1.0472};
  const ArmIkOptions options;
  const Eigen::MatrixXd q = SolveArmIk(frames, options, ranges);
  for (int k = 0; k < n; ++k) {
    const ArmDirections back = ArmDirectionsFromAngles(q.row(k).transpose());
    const double error = std::acos(std::clamp(back.upper_arm.dot(frames[k].upper_arm), -1.0, 1.0));
    EXPECT_LE(error, from_axis[k] + kDirectionTolerance) << k;
    if (from_axis[k] >= options.sideways_arm_rad) {
      EXPECT_NEAR((back.hand_frame - frames[k].hand_frame).norm(), 0.0, kRoundTripTolerance) << k;
    }
    EXPECT_GE(q(k, 0), ranges[0].lower) << k;
    EXPECT_LE(q(k, 0), ranges[0].upper) << k;
    if (k > 0) {
      for (int j = 0; j < 6; ++j)
        EXPECT_LT(std::abs(q(k, j) - q(k - 1, j)), kMaxStepNearSingularity) << k << " " << j;
    }
  }
}

TEST(ArmIkTest, RollSolvedForTheHeldPitchKeepsTheUpperArmClose) {
  // the upper arm comes up sideways, circles the -y axis once at 0.1 rad
  // (the raw pitch turns a full turn) and goes back down: the held pitch
  // stays near its chord, far from the raw one, so only a roll solved for
  // the held pitch keeps the arm within 0.1 rad (asin(u_y) would be up to
  // 0.2 rad off)
  constexpr double kCircle = 0.1;  // [rad] from -y while circling
  std::vector<ArmDirections> frames;
  std::vector<double> from_axis;
  auto add = [&](double delta, double phi) {
    const Eigen::Vector3d u(std::sin(delta) * std::cos(phi), -std::cos(delta),
                            std::sin(delta) * std::sin(phi));
    ArmAngles q;
    q << std::atan2(-u.x(), -u.z()), std::asin(u.y()), 0.5, -1.0, 0.2, 0.3;
    frames.push_back(ArmDirectionsFromAngles(q));
    from_axis.push_back(delta);
  };
  const int n = 300;
  for (int k = 0; k < n; ++k) add(1.2 - (1.2 - kCircle) * k / n, -M_PI / 2);
  for (int k = 0; k < 4 * n; ++k) add(kCircle, -M_PI / 2 + 2 * M_PI * k / (4 * n));
  for (int k = 0; k <= n; ++k) add(kCircle + (1.2 - kCircle) * k / n, -M_PI / 2);
  const Eigen::MatrixXd q = SolveArmIk(frames, ArmIkOptions());
  double worst = 0.0;
  for (size_t k = 0; k < frames.size(); ++k) {
    const ArmDirections back = ArmDirectionsFromAngles(q.row(k).transpose());
    const double error = std::acos(std::clamp(back.upper_arm.dot(frames[k].upper_arm), -1.0, 1.0));
    EXPECT_LE(error, from_axis[k] + kDirectionTolerance) << k;
    worst = std::max(worst, error);
    if (k > 0) {
      EXPECT_LT(std::abs(q(k, 0) - q(k - 1, 0)), kMaxStepNearSingularity) << k;
    }
  }
  // the held pitch really is far from the raw one somewhere
  EXPECT_GT(worst, kCircle / 2);
  // back down where it came up, on the same turn
  EXPECT_NEAR(q(frames.size() - 1, 0), q(0, 0), kRoundTripTolerance);
}

}  // namespace
}  // namespace odori
