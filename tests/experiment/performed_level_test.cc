// FinestPerformed (experiment/performed_level.h) on the real replay of the
// sim tests' two-link arm: the finest candidate the servos track is kept.
#include "experiment/performed_level.h"

#include <gtest/gtest.h>

#include "../sim/test_models.h"

namespace odori {
namespace {

const std::vector<std::string> kArmJoints{"SHOULDER", "ELBOW"};

// a certified fit whose elbow goes from -0.1 to -2.1 rad over about three
// knot periods of `period_s` (control points -0.1 x 4, then -2.1)
FitResult ElbowStep(double period_s) {
  constexpr int kPoints = 12;
  Eigen::MatrixXd points = Eigen::MatrixXd::Zero(kPoints, 2);
  for (int i = 0; i < kPoints; ++i) points(i, 1) = i < 4 ? -0.1 : -2.1;
  FitResult fit;
  fit.spline = CubicSpline(0.0, period_s, kArmJoints, points);
  fit.certificate.all_met = true;
  return fit;
}

class FinestPerformedTest : public testing::MujocoWarningTest {
 protected:
  static RobotModel Arm() {
    testing::ArmSpec spec;
    spec.chest = false;  // the folding forearm would reach it
    return RobotModel::FromXmlString(testing::TwoLinkArmXml(spec), "two_link_arm");
  }
  // 14 s at 200 Hz: the samples the candidates are replayed at (the
  // slowest spline, 12 points at 1.6 s, spans 14.4 s)
  static JointTrajectory Motion() {
    return testing::MakeTrajectory(kArmJoints, 2801, [](double, int) { return 0.0; });
  }
};

TEST_F(FinestPerformedTest, StepsBackToTheFinestCandidateTheServosTrack) {
  // the elbow (3 rad/s) cannot follow 2 rad at knot period 0.05 s (nor at
  // 0.3 s); at 0.8 s or 1.6 s it can
  const FitResult fast = ElbowStep(0.05), slow = ElbowStep(0.8), slower = ElbowStep(1.6);
  const PerformedLevel performed = FinestPerformed({&fast, &slow, &slower}, Motion(), Arm(), ReplayOptions());
  EXPECT_EQ(performed.index, 1);
  ASSERT_EQ(performed.failed.size(), 1u);
  ASSERT_FALSE(performed.failed[0].empty());
  EXPECT_NE(performed.failed[0][0].find("servo stop: ELBOW"), std::string::npos) << performed.failed[0][0];
  EXPECT_TRUE(performed.replay.completed);
  EXPECT_TRUE(performed.reasons.empty());
}

TEST_F(FinestPerformedTest, TheFinestIsKeptWhenItIsPerformed) {
  const FitResult slow = ElbowStep(0.8), slower = ElbowStep(1.6);
  const PerformedLevel performed = FinestPerformed({&slow, &slower}, Motion(), Arm(), ReplayOptions());
  EXPECT_EQ(performed.index, 0);
  EXPECT_TRUE(performed.failed.empty());
  EXPECT_TRUE(performed.replay.completed);
}

TEST_F(FinestPerformedTest, NonePerformedKeepsTheFinestsReplayAndReasons) {
  // an uncertified candidate fails its verdict even where the replay completes
  FitResult uncertified = ElbowStep(1.6);
  uncertified.certificate.all_met = false;
  const FitResult fast = ElbowStep(0.05);
  const PerformedLevel performed = FinestPerformed({&fast, &uncertified}, Motion(), Arm(), ReplayOptions());
  EXPECT_EQ(performed.index, -1);
  EXPECT_EQ(performed.failed.size(), 2u);
  EXPECT_FALSE(performed.replay.completed);  // the finest's
  ASSERT_FALSE(performed.reasons.empty());
  EXPECT_NE(performed.reasons[0].find("servo stop: ELBOW"), std::string::npos) << performed.reasons[0];
}

}  // namespace
}  // namespace odori
