#include "motion/arm_ik.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace odori {
namespace {

constexpr double kRoundTripTolerance = 1e-9;     // [rad]
constexpr double kMaxStepNearSingularity = 0.1;  // [rad] per frame (the raw yaw jumps by pi)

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
  // straight elbow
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

TEST(ArmIkTest, HoldBlendsTowardNeighbours) {
  // frames 2..4 ill-defined (weight 0): replaced by the line from frame 1 to 5
  std::vector<double> angle = {0.0, 0.1, 3.0, -3.0, 1.0, 0.5, 0.6};
  const std::vector<double> weight = {1, 1, 0, 0, 0, 1, 1};
  HoldWhereIllDefined(weight, &angle);
  EXPECT_NEAR(angle[2], 0.2, kRoundTripTolerance);
  EXPECT_NEAR(angle[3], 0.3, kRoundTripTolerance);
  EXPECT_NEAR(angle[4], 0.4, kRoundTripTolerance);
  EXPECT_NEAR(angle[5], 0.5, kRoundTripTolerance);
}

TEST(ArmIkTest, UnwrapRemovesTwoPiJumps) {
  std::vector<double> angle = {3.0, -3.1, 3.05, -3.0};
  Unwrap(&angle);
  for (size_t k = 1; k < angle.size(); ++k) EXPECT_LT(std::abs(angle[k] - angle[k - 1]), M_PI);
  EXPECT_NEAR(angle[1], -3.1 + 2 * M_PI, kRoundTripTolerance);
  EXPECT_NEAR(WrapToPi(3 * M_PI), M_PI, kRoundTripTolerance);
  EXPECT_NEAR(WrapToPi(-M_PI), M_PI, kRoundTripTolerance);
}

TEST(ArmIkTest, KeepWithinTurnStepsOnlyHalfATurnAway) {
  // a joint turning steadily by 3 turns: steps of 2 pi, each where the series
  // passes center +- (pi + margin); elsewhere it is unchanged
  constexpr double kMargin = 0.3;
  std::vector<double> angle;
  for (int k = 0; k <= 600; ++k) angle.push_back(0.5 + 6 * M_PI * k / 600.0);
  const std::vector<double> original = angle;
  const int steps = KeepWithinTurn(0.0, kMargin, &angle);
  EXPECT_EQ(steps, 3);
  for (size_t k = 0; k < angle.size(); ++k) {
    EXPECT_LE(std::abs(angle[k]), M_PI + kMargin + kRoundTripTolerance) << k;
    EXPECT_NEAR(std::remainder(angle[k] - original[k], 2 * M_PI), 0.0, kRoundTripTolerance);
    if (k > 0 && std::abs(angle[k] - angle[k - 1]) > M_PI) {
      EXPECT_GT(std::abs(angle[k - 1]), M_PI) << k;
    }
  }
  // the first sample is brought into [center - pi, center + pi)
  std::vector<double> far = {4 * M_PI + 0.1, 4 * M_PI + 0.2};
  EXPECT_EQ(KeepWithinTurn(-1.0, kMargin, &far), 0);
  EXPECT_NEAR(far[0], 0.1, kRoundTripTolerance);
}

}  // namespace
}  // namespace odori
