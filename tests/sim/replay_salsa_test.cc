// The raw retargeted CMU salsa clip (fit.solver: none) on the simulated HRP-2:
// far beyond the velocity limits from its first frames, so the servos cannot
// follow and the replay stops early, under every threshold setting.
#include <gtest/gtest.h>

#include "motion/retarget.h"
#include "robot/robot_model.h"
#include "sim/replay.h"
#include "test_models.h"

namespace odori {
namespace {

constexpr char kSalsaLead[] = "../shared/mocap/cmu_60_12_salsa_lead.bvh";
constexpr double kTrimS = 0.05;      // the clip's T-pose lead-in [s]
constexpr double kEarlyStopS = 1.0;  // "stopped early": within the first second [s]

class SalsaReplayTest : public testing::MujocoWarningTest {
 protected:
  static const RobotModel& Robot() {
    static const RobotModel robot = RobotModel::Load(kDefaultModelPath);
    return robot;
  }
  static const JointTrajectory& RawSalsa() {
    static const JointTrajectory trajectory = [] {
      RetargetOptions options;
      options.trim_start_s = kTrimS;
      return RetargetFile(kSalsaLead, Robot(), options).trajectory;
    }();
    return trajectory;
  }
  static void ExpectEarlyTrackingStop(const ReplayResult& result) {
    EXPECT_FALSE(result.completed);
    ASSERT_TRUE(result.stop.has_value());
    EXPECT_EQ(result.stop->reason, "tracking error");
    EXPECT_LT(result.stop->time_s, kEarlyStopS);
    EXPECT_GT(result.stop->error_rad, result.stop->threshold_rad);
    EXPECT_GE(Robot().JointIndex(result.stop->joint), 0) << result.stop->joint;
    EXPECT_NEAR(result.time_s[result.time_s.size() - 1], result.stop->time_s, 1e-12);
  }
};

TEST_F(SalsaReplayTest, RawRetargetedMotionIsStoppedEarlyAtTwoPercent) {
  ASSERT_GT(RawSalsa().duration_s(), 10.0);
  ExpectEarlyTrackingStop(Replay(Robot(), RawSalsa(), ReplayOptions()));
}

TEST_F(SalsaReplayTest, RawRetargetedMotionIsStoppedEarlyEvenAtHrpsysPointTwoRadians) {
  ReplayOptions hrpsys;
  hrpsys.stop_rad = 0.2;
  ExpectEarlyTrackingStop(Replay(Robot(), RawSalsa(), hrpsys));
}

}  // namespace
}  // namespace odori
