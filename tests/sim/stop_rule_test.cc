#include "sim/stop_rule.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace odori {
namespace {

using ::testing::HasSubstr;

constexpr double kThreshold = 0.05;       // [rad]
constexpr double kRelativeMargin = 1e-9;  // "just" under / over the threshold

JointInfo JointWithRange(double lower, double upper) {
  JointInfo joint;
  joint.name = "J";
  joint.range_lower = lower;
  joint.range_upper = upper;
  return joint;
}

TEST(StopThresholdTest, FractionOfTheJointRange) {
  ReplayOptions options;  // default 2 %
  EXPECT_DOUBLE_EQ(StopThreshold(JointWithRange(-1.0, 1.5), options), 0.02 * 2.5);
  options.stop_fraction_of_range = 0.01;
  EXPECT_DOUBLE_EQ(StopThreshold(JointWithRange(-1.0, 1.5), options), 0.01 * 2.5);
}

TEST(StopThresholdTest, AbsoluteRadiansOverrideTheFraction) {
  ReplayOptions options;
  options.stop_rad = 0.2;  // hrpsys SoftErrorLimiter
  EXPECT_DOUBLE_EQ(StopThreshold(JointWithRange(-1.0, 1.5), options), 0.2);
}

TEST(StopThresholdTest, RejectsNonPositiveSettingsByName) {
  ReplayOptions options;
  options.stop_fraction_of_range = 0.0;
  try {
    StopThreshold(JointWithRange(-1.0, 1.0), options);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("replay.stop_threshold.fraction_of_range = 0 must be"));
  }
  options.stop_rad = -0.2;
  try {
    StopThreshold(JointWithRange(-1.0, 1.0), options);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("replay.stop_threshold.rad = -0.2 must be"));
  }
}

class CheckStopTest : public ::testing::Test {
 protected:
  std::vector<std::string> names_{"A", "B", "C"};
  Eigen::VectorXd threshold_ = Eigen::Vector3d(kThreshold, 2 * kThreshold, kThreshold);
  std::vector<bool> monitored_{true, true, true};
  Eigen::VectorXd commanded_ = Eigen::Vector3d(0.1, -0.2, 0.3);
};

TEST_F(CheckStopTest, JustUnderTheThresholdPasses) {
  Eigen::VectorXd actual = commanded_;
  actual[1] += 2 * kThreshold * (1.0 - kRelativeMargin);
  EXPECT_FALSE(CheckStop(1.0, names_, commanded_, actual, threshold_, monitored_).has_value());
}

TEST_F(CheckStopTest, JustOverTheThresholdStopsWithTheJointAndFigures) {
  Eigen::VectorXd actual = commanded_;
  actual[1] -= 2 * kThreshold * (1.0 + kRelativeMargin);
  const auto stop = CheckStop(1.25, names_, commanded_, actual, threshold_, monitored_);
  ASSERT_TRUE(stop.has_value());
  EXPECT_EQ(stop->joint, "B");
  EXPECT_DOUBLE_EQ(stop->time_s, 1.25);
  EXPECT_NEAR(stop->error_rad, 2 * kThreshold * (1.0 + kRelativeMargin), 1e-15);
  EXPECT_DOUBLE_EQ(stop->threshold_rad, 2 * kThreshold);
  EXPECT_EQ(stop->reason, "tracking error");
}

TEST_F(CheckStopTest, ExactlyAtTheThresholdPasses) {
  // commanded 0 makes the error exactly the threshold (no rounding)
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(3);
  Eigen::VectorXd at = Eigen::Vector3d(kThreshold, 0.0, 0.0);
  EXPECT_FALSE(CheckStop(0.0, names_, zero, at, threshold_, monitored_).has_value());
}

TEST_F(CheckStopTest, TheJointFurthestOverItsThresholdIsReported) {
  // A is 1.5x over, B is 1.2x over (in its own larger threshold)
  Eigen::VectorXd actual = commanded_;
  actual[0] += 1.5 * kThreshold;
  actual[1] += 2.4 * kThreshold;
  const auto stop = CheckStop(0.0, names_, commanded_, actual, threshold_, monitored_);
  ASSERT_TRUE(stop.has_value());
  EXPECT_EQ(stop->joint, "A");
}

TEST_F(CheckStopTest, UnmonitoredJointsAreIgnored) {
  Eigen::VectorXd actual = commanded_;
  actual[2] += 10 * kThreshold;
  monitored_[2] = false;
  EXPECT_FALSE(CheckStop(0.0, names_, commanded_, actual, threshold_, monitored_).has_value());
}

TEST_F(CheckStopTest, ANonFiniteAngleStops) {
  Eigen::VectorXd actual = commanded_;
  actual[2] = std::numeric_limits<double>::quiet_NaN();
  const auto stop = CheckStop(0.0, names_, commanded_, actual, threshold_, monitored_);
  ASSERT_TRUE(stop.has_value());
  EXPECT_EQ(stop->joint, "C");
}

TEST(SelfContactStopTest, CarriesTheContactsTimeBodiesAndGeomsAndNoJoint) {
  ContactEvent contact;
  contact.time_s = 6.41;
  contact.body1 = "RARM_LINK5";
  contact.body2 = "LARM_LINK5";
  contact.geom1 = "RARM_palm";
  contact.geom2 = "LARM_palm";
  const StopEvent stop = SelfContactStop(contact);
  EXPECT_EQ(stop.reason, "self-contact");
  EXPECT_EQ(stop.reason, kStopReasonSelfContact);
  EXPECT_DOUBLE_EQ(stop.time_s, 6.41);
  EXPECT_EQ(stop.body1, "RARM_LINK5");
  EXPECT_EQ(stop.body2, "LARM_LINK5");
  EXPECT_EQ(stop.geom1, "RARM_palm");
  EXPECT_EQ(stop.geom2, "LARM_palm");
  EXPECT_TRUE(stop.joint.empty());
  EXPECT_EQ(stop.error_rad, 0.0);
  EXPECT_EQ(stop.threshold_rad, 0.0);
}

TEST_F(CheckStopTest, ATrackingStopNamesNoBodies) {
  Eigen::VectorXd actual = commanded_;
  actual[0] += 2 * kThreshold;
  const auto stop = CheckStop(1.0, names_, commanded_, actual, threshold_, monitored_);
  ASSERT_TRUE(stop.has_value());
  EXPECT_EQ(stop->reason, kStopReasonTrackingError);
  EXPECT_TRUE(stop->body1.empty());
  EXPECT_TRUE(stop->body2.empty());
}

}  // namespace
}  // namespace odori
