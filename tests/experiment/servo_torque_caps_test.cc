#include "experiment/servo_torque_caps.h"

#include <cmath>

#include <gtest/gtest.h>

#include "fit/fit_options.h"

namespace odori {
namespace {

constexpr double kTolerance = 1e-12;

class ServoTorqueCapsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { robot_ = new RobotModel(RobotModel::Load(kDefaultModelPath)); }
  static void TearDownTestSuite() { delete robot_; }
  static RobotModel* robot_;
};
RobotModel* ServoTorqueCapsTest::robot_ = nullptr;

TEST_F(ServoTorqueCapsTest, OffLeavesTheLimitsAlone) {
  FitOptions fit;
  const FitOptions same = WithServoTorqueCaps(fit, *robot_, ReplayOptions{});
  EXPECT_TRUE(same.limits.torque_cap_nm.empty());
  // a fraction without a torque limit caps nothing either
  fit.limits.servo_error_fraction = 0.8;
  fit.limits.torque_scale.reset();
  EXPECT_TRUE(WithServoTorqueCaps(fit, *robot_, ReplayOptions{}).limits.torque_cap_nm.empty());
}

TEST_F(ServoTorqueCapsTest, CapIsFractionTimesKpTimesThreshold) {
  FitOptions fit;
  fit.limits.servo_error_fraction = 0.8;
  ReplayOptions replay;  // 2% of each joint's range
  const FitOptions capped = WithServoTorqueCaps(fit, *robot_, replay);
  ASSERT_EQ(static_cast<int>(capped.limits.torque_cap_nm.size()), robot_->num_joints());
  // the shoulder yaw: 0.8 x 430 N m/rad x 0.02 x 3.2114 rad = 22.09 N m, below its 48.7 N m effort
  const int yaw = robot_->JointIndex("RARM_JOINT2");
  const JointInfo& info = robot_->joints()[yaw];
  EXPECT_NEAR(capped.limits.torque_cap_nm[yaw], 0.8 * 430.0 * 0.02 * (1.6057 + 1.6057), 1e-9);
  EXPECT_NEAR(TorqueLimit(capped.limits, yaw, info.effort_limit), capped.limits.torque_cap_nm[yaw], kTolerance);
  EXPECT_LT(TorqueLimit(capped.limits, yaw, info.effort_limit), info.effort_limit);
  // the elbow's stiff servo (8700 N m/rad) is not the binding limit: the scaled effort is
  const int elbow = robot_->JointIndex("RARM_JOINT3");
  EXPECT_NEAR(TorqueLimit(capped.limits, elbow, robot_->joints()[elbow].effort_limit),
              *fit.limits.torque_scale * robot_->joints()[elbow].effort_limit, kTolerance);
  // an absolute threshold (hrpsys's 0.2 rad) scales the cap with it
  replay.stop_rad = 0.2;
  const FitOptions hrpsys = WithServoTorqueCaps(fit, *robot_, replay);
  EXPECT_NEAR(hrpsys.limits.torque_cap_nm[yaw], 0.8 * 430.0 * 0.2, 1e-9);
}

}  // namespace
}  // namespace odori
