// Replay on the real HRP-2 upper body (models/hrp2_upper.xml): a gentle dance
// is tracked, a reference twice a joint's velocity limit is stopped naming the
// joint, the right forearm driven into the chest is reported and stopped, and
// the output is bit-identical between runs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "robot/robot_model.h"
#include "sim/replay.h"
#include "test_models.h"

namespace odori {
namespace {

using testing::CosineMove;

constexpr double kGentleErrorRatio = 0.1;  // issue 6: gentle motion under 10 % of the threshold
constexpr double kTorqueTolerance = 1e-9;  // [N m]
// the forearm first touches the chest at this right shoulder yaw (static
// collision check of the model along the path, elbow -2.1 rad) [rad]
constexpr double kFirstTouchYaw = 0.7;
constexpr double kFirstTouchYawTolerance = 0.05;

class Hrp2ReplayTest : public testing::MujocoWarningTest {
 protected:
  static const RobotModel& Robot() {
    static const RobotModel robot = RobotModel::Load(kDefaultModelPath);
    return robot;
  }
  // A free pose: arms slightly abducted, elbows bent, everything else at 0
  // (kept at least 15 % of the range inside every limit).
  static Eigen::VectorXd RestPose() {
    const RobotModel& robot = Robot();
    std::map<std::string, double> pose{
        {"RARM_JOINT1", -0.3}, {"LARM_JOINT1", 0.3}, {"RARM_JOINT3", -0.5}, {"LARM_JOINT3", -0.5}};
    Eigen::VectorXd q(robot.num_joints());
    for (int j = 0; j < robot.num_joints(); ++j) {
      const JointInfo& joint = robot.joints()[j];
      const double margin = 0.15 * joint.range();
      const double wanted = pose.count(joint.name) ? pose[joint.name] : 0.0;
      q[j] = std::clamp(wanted, joint.range_lower + margin, joint.range_upper - margin);
    }
    return q;
  }
  // every joint of the model at the rest pose, with f(t, joint index, q) applied
  template <typename F>
  static JointTrajectory Motion(double seconds, F f) {
    const RobotModel& robot = Robot();
    const Eigen::VectorXd rest = RestPose();
    JointTrajectory trajectory;
    trajectory.joint_names = robot.JointNames();
    const int samples = static_cast<int>(seconds * trajectory.rate_hz) + 1;
    trajectory.angles.resize(samples, robot.num_joints());
    for (int r = 0; r < samples; ++r)
      for (int j = 0; j < robot.num_joints(); ++j)
        trajectory.angles(r, j) = f(trajectory.time(r), j, rest[j]);
    return trajectory;
  }
  // right arm down (roll 0), elbow folded to -2.1 rad so the forearm points
  // forward and up, then the shoulder yaws inward from 0 to 1.2 rad in 2 s:
  // the forearm sweeps into the chest (touching from a yaw of about 0.7 rad)
  static JointTrajectory ForearmIntoChest() {
    const RobotModel& robot = Robot();
    const int yaw = robot.JointIndex("RARM_JOINT2");
    const int roll = robot.JointIndex("RARM_JOINT1");
    const int elbow = robot.JointIndex("RARM_JOINT3");
    return Motion(2.5, [&](double t, int j, double rest) {
      if (j == yaw) return CosineMove(t, 0.0, 1.2, 0.1, 2.0);
      if (j == roll) return 0.0;
      if (j == elbow) return -2.1;
      return rest;
    });
  }
};

// each joint swings by 10 % of its range at no more than 30 % of its
// velocity limit, fading in from rest over the first second
TEST_F(Hrp2ReplayTest, GentleMotionInsideEveryLimitCompletesWellUnderTheThreshold) {
  const RobotModel& robot = Robot();
  const JointTrajectory dance = Motion(4.0, [&](double t, int j, double rest) {
    const JointInfo& joint = robot.joints()[j];
    const double amplitude = 0.1 * joint.range();
    const double omega = std::min(2.0 * M_PI * (0.4 + 0.02 * j), 0.3 * joint.velocity_limit / amplitude);
    const double fade = t < 1.0 ? 0.5 * (1.0 - std::cos(M_PI * t)) : 1.0;
    return rest + fade * amplitude * std::sin(omega * t);
  });
  const ReplayResult result = Replay(robot, dance, ReplayOptions());
  ASSERT_TRUE(result.completed) << result.stop->joint << " " << result.stop->reason << " at "
                                << result.stop->time_s;
  EXPECT_TRUE(result.contacts.empty()) << result.contacts[0].body1 << "-" << result.contacts[0].body2;
  ASSERT_EQ(static_cast<int>(result.joints.size()), robot.num_joints());
  for (const JointReplayStats& joint : result.joints) {
    EXPECT_TRUE(joint.monitored) << joint.joint;
    EXPECT_LT(joint.error_ratio, kGentleErrorRatio) << joint.joint;
    EXPECT_LE(joint.torque_ratio, 1.0 + kTorqueTolerance) << joint.joint;
  }
}

// One joint moves rest to rest by 40 % of its range at `speed_factor` times
// its velocity limit (peak); the others hold the rest pose.
class Hrp2VelocityTest : public Hrp2ReplayTest, public ::testing::WithParamInterface<const char*> {
 protected:
  static JointTrajectory FastMove(const std::string& name, double speed_factor) {
    const RobotModel& robot = Robot();
    const int index = robot.JointIndex(name);
    const JointInfo& joint = robot.Joint(name);
    const double start = RestPose()[index];
    const double lower = joint.range_lower + 0.1 * joint.range();
    const double upper = joint.range_upper - 0.1 * joint.range();
    // move toward the side with more room
    const double target =
        (upper - start > start - lower) ? start + 0.4 * joint.range() : start - 0.4 * joint.range();
    const double duration = M_PI * std::abs(target - start) / (2.0 * speed_factor * joint.velocity_limit);
    return Motion(duration + 0.5, [&](double t, int j, double rest) {
      return j == index ? CosineMove(t, start, target, 0.1, duration) : rest;
    });
  }
};

TEST_P(Hrp2VelocityTest, TwiceTheVelocityLimitIsStoppedNamingTheJoint) {
  const std::string name = GetParam();
  const ReplayResult result = Replay(Robot(), FastMove(name, 2.0), ReplayOptions());
  EXPECT_FALSE(result.completed);
  ASSERT_TRUE(result.stop.has_value());
  EXPECT_EQ(result.stop->joint, name);
  EXPECT_EQ(result.stop->reason, "tracking error");
  EXPECT_GT(result.stop->error_rad, result.stop->threshold_rad);
}

TEST_P(Hrp2VelocityTest, HalfTheVelocityLimitCompletes) {
  const std::string name = GetParam();
  const ReplayResult result = Replay(Robot(), FastMove(name, 0.5), ReplayOptions());
  EXPECT_TRUE(result.completed) << result.stop->joint << " at " << result.stop->time_s;
}

INSTANTIATE_TEST_SUITE_P(Joints, Hrp2VelocityTest,
                         ::testing::Values("RARM_JOINT3", "LARM_JOINT0", "RARM_JOINT1", "CHEST_JOINT0"));

TEST_F(Hrp2ReplayTest, RightForearmIntoTheChestIsReportedAndStopsWhenBlocked) {
  const JointTrajectory trajectory = ForearmIntoChest();
  const ReplayResult result = Replay(Robot(), trajectory, ReplayOptions());
  ASSERT_FALSE(result.contacts.empty());
  EXPECT_EQ(result.contacts[0].body1, "CHEST_LINK1");
  EXPECT_EQ(result.contacts[0].body2, "RARM_LINK3");
  // first touch where the static model says: shoulder yaw about 0.7 rad
  const int yaw =
      static_cast<int>(std::find(result.joint_names.begin(), result.joint_names.end(), "RARM_JOINT2") -
                       result.joint_names.begin());
  const int touch_row =
      static_cast<int>(std::lround((result.contacts[0].time_s - trajectory.t0_s) * kControlRateHz));
  ASSERT_LT(touch_row, result.actual.rows());
  EXPECT_NEAR(result.actual(touch_row, yaw), kFirstTouchYaw, kFirstTouchYawTolerance);
  EXPECT_FALSE(result.completed);
  ASSERT_TRUE(result.stop.has_value());
  EXPECT_EQ(result.stop->joint, "RARM_JOINT2");
  EXPECT_GT(result.stop->time_s, result.contacts[0].time_s);

  // without self-collision the forearm passes through the chest
  ReplayOptions no_collision;
  no_collision.self_collision = false;
  const ReplayResult ghost = Replay(Robot(), trajectory, no_collision);
  EXPECT_TRUE(ghost.completed);
  EXPECT_TRUE(ghost.contacts.empty());
}

TEST_F(Hrp2ReplayTest, TwoRunsAreBitIdentical) {
  const JointTrajectory trajectory = ForearmIntoChest();
  ReplayOptions hrpsys;
  hrpsys.stop_rad = 0.2;  // long enough to include the contact
  const ReplayResult a = Replay(Robot(), trajectory, hrpsys);
  const ReplayResult b = Replay(Robot(), trajectory, hrpsys);
  ASSERT_GT(a.actual.size(), 0);
  ASSERT_EQ(a.actual.rows(), b.actual.rows());
  auto same = [](const auto& x, const auto& y) {
    return std::memcmp(x.data(), y.data(), sizeof(double) * x.size()) == 0;
  };
  EXPECT_TRUE(same(a.time_s, b.time_s));
  EXPECT_TRUE(same(a.commanded, b.commanded));
  EXPECT_TRUE(same(a.actual, b.actual));
  EXPECT_TRUE(same(a.torque, b.torque));
  EXPECT_EQ(a.contacts.size(), b.contacts.size());
}

}  // namespace
}  // namespace odori
