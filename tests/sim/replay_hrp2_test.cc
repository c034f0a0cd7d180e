// Replay on the real HRP-2 upper body (models/hrp2_upper.xml): a gentle dance
// is tracked, a reference twice a joint's velocity limit is stopped naming the
// joint, the right forearm driven into the chest and the right hand driven
// into the left hand are self-contact stops, and the output is bit-identical
// between runs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>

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
// the palms first touch at this right shoulder yaw (static collision check of
// the model along the path of HandIntoHand(): between 0.72 and 0.73 rad) [rad]
constexpr double kPalmTouchYaw = 0.725;
constexpr double kPalmTouchYawTolerance = 0.02;
constexpr double kTimeTolerance = 1e-12;  // [s]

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
  // both arms straight forward (shoulder pitch -pi/2), elbows bent -1.5 rad so
  // the forearms point inward; the left arm holds its shoulder yaw at -0.75
  // rad, the right one yaws inward from 0 to `right_yaw` in 1.5 s: the right
  // palm runs into the left palm (fingers opened away, hands at -0.9 / 0.9).
  static JointTrajectory HandIntoHand(double right_yaw) {
    const RobotModel& robot = Robot();
    const std::map<std::string, double> pose{
        {"RARM_JOINT0", -M_PI / 2}, {"LARM_JOINT0", -M_PI / 2}, {"RARM_JOINT1", 0.0},
        {"LARM_JOINT1", 0.0},       {"RARM_JOINT3", -1.5},      {"LARM_JOINT3", -1.5},
        {"LARM_JOINT2", -0.75},     {"RARM_JOINT6", -0.9},      {"LARM_JOINT6", 0.9}};
    const int yaw = robot.JointIndex("RARM_JOINT2");
    return Motion(2.5, [&](double t, int j, double rest) {
      if (j == yaw) return CosineMove(t, 0.0, right_yaw, 0.25, 1.5);
      const auto it = pose.find(robot.joints()[j].name);
      return it != pose.end() ? it->second : rest;
    });
  }
  // Whether the model at the replay's actual angles of row `row` has
  // RARM_LINK5 touching LARM_LINK5 (a static collision check).
  static bool PalmsTouch(const ReplayResult& result, int row) {
    const mjModel* m = Robot().model();
    std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
    for (size_t c = 0; c < result.joint_names.size(); ++c)
      d->qpos[Robot().Joint(result.joint_names[c]).qpos_adr] = result.actual(row, static_cast<int>(c));
    mj_forward(m, d.get());
    const int right = mj_name2id(m, mjOBJ_BODY, "RARM_LINK5");
    const int left = mj_name2id(m, mjOBJ_BODY, "LARM_LINK5");
    for (int i = 0; i < d->ncon; ++i) {
      const int b1 = m->geom_bodyid[d->contact[i].geom1], b2 = m->geom_bodyid[d->contact[i].geom2];
      if (d->contact[i].dist <= 0.0 && std::min(b1, b2) == std::min(right, left) &&
          std::max(b1, b2) == std::max(right, left))
        return true;
    }
    return false;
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

TEST_F(Hrp2ReplayTest, RightHandIntoTheLeftHandIsASelfContactStop) {
  const JointTrajectory trajectory = HandIntoHand(0.76);
  const ReplayResult result = Replay(Robot(), trajectory, ReplayOptions());
  EXPECT_FALSE(result.completed);
  ASSERT_TRUE(result.stop.has_value());
  EXPECT_EQ(result.stop->reason, "self-contact");
  EXPECT_EQ(result.stop->body1, "RARM_LINK5");
  EXPECT_EQ(result.stop->body2, "LARM_LINK5");
  EXPECT_EQ(result.stop->geom1, "RARM_palm");
  EXPECT_EQ(result.stop->geom2, "LARM_palm");
  EXPECT_TRUE(result.stop->joint.empty());
  ASSERT_EQ(result.contacts.size(), 1u);
  EXPECT_EQ(result.contacts[0].time_s, result.stop->time_s);
  EXPECT_EQ(result.contacts[0].body1, "RARM_LINK5");

  // the rows end at the last sample at or before the touch (t_k <= stop <
  // t_k + period); a static check of the model agrees: no row before the stop
  // touches, a row at the stop does; at the yaw where the static model first
  // touches
  const int last = static_cast<int>(result.time_s.size()) - 1;
  ASSERT_GT(last, 0);
  EXPECT_LE(result.time_s[last], result.stop->time_s + kTimeTolerance);
  EXPECT_LT(result.stop->time_s, result.time_s[last] + 1.0 / kControlRateHz - kTimeTolerance);
  for (int row = 0; row <= last; ++row)
    EXPECT_EQ(PalmsTouch(result, row), result.time_s[row] >= result.stop->time_s - kTimeTolerance) << row;
  const int yaw =
      static_cast<int>(std::find(result.joint_names.begin(), result.joint_names.end(), "RARM_JOINT2") -
                       result.joint_names.begin());
  EXPECT_NEAR(result.actual(last, yaw), kPalmTouchYaw, kPalmTouchYawTolerance);

  // with contacts only logged the hands press together briefly and the
  // replay completes, the contact in its log at the same time
  ReplayOptions log_only;
  log_only.self_contact_stops = false;
  const ReplayResult pressed = Replay(Robot(), trajectory, log_only);
  EXPECT_TRUE(pressed.completed) << pressed.stop->reason << " " << pressed.stop->joint << " at "
                                 << pressed.stop->time_s;
  ASSERT_FALSE(pressed.contacts.empty());
  EXPECT_EQ(pressed.contacts[0].time_s, result.stop->time_s);
  EXPECT_EQ(pressed.contacts[0].body1, "RARM_LINK5");
  EXPECT_EQ(pressed.contacts[0].body2, "LARM_LINK5");
  // same rows up to the stop, and the first row from the stop on touches
  ASSERT_GT(pressed.actual.rows(), last + 1);
  EXPECT_EQ(pressed.actual.topRows(last + 1), result.actual);
  const int first_touching = result.time_s[last] >= result.stop->time_s - kTimeTolerance ? last : last + 1;
  EXPECT_TRUE(PalmsTouch(pressed, first_touching));
}

TEST_F(Hrp2ReplayTest, RightForearmIntoTheChestIsASelfContactStop) {
  const ReplayResult result = Replay(Robot(), ForearmIntoChest(), ReplayOptions());
  EXPECT_FALSE(result.completed);
  ASSERT_TRUE(result.stop.has_value());
  EXPECT_EQ(result.stop->reason, "self-contact");
  EXPECT_EQ(result.stop->body1, "CHEST_LINK1");
  EXPECT_EQ(result.stop->body2, "RARM_LINK3");
}

TEST_F(Hrp2ReplayTest, RightForearmIntoTheChestIsReportedAndStopsWhenBlocked) {
  // with contacts only logged, the blocked arm trips the tracking-error stop
  const JointTrajectory trajectory = ForearmIntoChest();
  ReplayOptions log_only;
  log_only.self_contact_stops = false;
  const ReplayResult result = Replay(Robot(), trajectory, log_only);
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
  hrpsys.self_contact_stops = false;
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
