// RobotModel::HandPosition / HandJacobian: the wrist point in the chest frame.
#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include <gmock/gmock.h>

#include "robot/mujoco_test_fixture.h"
#include "robot/robot_model.h"

namespace odori {
namespace {

using ::testing::HasSubstr;

constexpr double kPositionTolerance = 1e-12;     // [m], exact arithmetic up to rounding
constexpr double kFiniteDifferenceStep = 1e-6;   // [rad]
constexpr double kJacobianTolerance = 1e-8;      // [m/rad], central differences
constexpr double kPi = 3.14159265358979323846;
// PARAMETERS.md: shoulder origin in the chest, upper arm and forearm lengths
const Eigen::Vector3d kRightShoulder(0.008, -0.28, 0.181);
constexpr double kUpperArm = 0.25;  // [m]
constexpr double kForearm = 0.25;   // [m]

Eigen::VectorXd RandomPose(const RobotModel& robot, std::mt19937& rng) {
  Eigen::VectorXd q(robot.num_joints());
  for (int i = 0; i < robot.num_joints(); ++i) {
    const JointInfo& j = robot.joints()[i];
    q[i] = std::uniform_real_distribution<double>(j.range_lower, j.range_upper)(rng);
  }
  return q;
}

class HandKinematicsTest : public testing::MujocoTest {
 protected:
  RobotModel robot_ = RobotModel::Load(kDefaultModelPath);
  Eigen::VectorXd Zero() const { return Eigen::VectorXd::Zero(robot_.num_joints()); }
};

TEST_F(HandKinematicsTest, ZeroPoseHangsTheArmsBelowTheShoulders) {
  const Eigen::Vector3d right = kRightShoulder - Eigen::Vector3d(0, 0, kUpperArm + kForearm);
  const Eigen::Vector3d left(right.x(), -right.y(), right.z());
  EXPECT_LT((robot_.HandPosition(Side::kRight, Zero()) - right).norm(), kPositionTolerance);
  EXPECT_LT((robot_.HandPosition(Side::kLeft, Zero()) - left).norm(), kPositionTolerance);
}

TEST_F(HandKinematicsTest, ShoulderPitchAndElbowMoveTheWristAsThePlanarArm) {
  // shoulder pitch -pi/2: the straight arm points forward (+x)
  Eigen::VectorXd q = Zero();
  q[robot_.JointIndex("RARM_JOINT0")] = -kPi / 2;
  EXPECT_LT((robot_.HandPosition(Side::kRight, q) - (kRightShoulder + Eigen::Vector3d(kUpperArm + kForearm, 0, 0))).norm(),
            kPositionTolerance);
  // elbow -pi/2 with the upper arm hanging: the forearm points forward
  q = Zero();
  q[robot_.JointIndex("RARM_JOINT3")] = -kPi / 2;
  EXPECT_LT((robot_.HandPosition(Side::kRight, q) - (kRightShoulder + Eigen::Vector3d(kForearm, 0, -kUpperArm))).norm(),
            kPositionTolerance);
}

TEST_F(HandKinematicsTest, ChestHeadAndWristJointsDoNotMoveTheWristPointInTheChestFrame) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q = RandomPose(robot_, rng);
    const Eigen::Vector3d right = robot_.HandPosition(Side::kRight, q);
    for (const char* name : {"CHEST_JOINT0", "CHEST_JOINT1", "HEAD_JOINT0", "HEAD_JOINT1", "RARM_JOINT5",
                             "RARM_JOINT6", "LARM_JOINT0", "LARM_JOINT3"}) {
      q[robot_.JointIndex(name)] = robot_.Joint(name).range_lower;
    }
    EXPECT_LT((robot_.HandPosition(Side::kRight, q) - right).norm(), kPositionTolerance);
  }
}

TEST_F(HandKinematicsTest, LeftHandMirrorsRightHand) {
  std::mt19937 rng(11);
  const Eigen::Vector3d flip_y(1, -1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = RandomPose(robot_, rng);
    // the mirror pose: pitch (y axis) angles equal, roll and yaw (x, z) negated;
    // left ranges are the mirror of the right ones, so the pose stays in range
    Eigen::VectorXd mirrored = q;
    for (int k = 0; k <= 6; ++k) {
      const int r = robot_.JointIndex("RARM_JOINT" + std::to_string(k));
      const int l = robot_.JointIndex("LARM_JOINT" + std::to_string(k));
      const bool pitch = robot_.model()->jnt_axis[3 * robot_.joints()[r].joint_id + 1] == 1.0;
      mirrored[l] = pitch ? q[r] : -q[r];
    }
    const Eigen::Vector3d right = robot_.HandPosition(Side::kRight, q);
    EXPECT_LT((robot_.HandPosition(Side::kLeft, mirrored) - right.cwiseProduct(flip_y)).norm(), kPositionTolerance);
  }
}

TEST_F(HandKinematicsTest, JacobianMatchesCentralDifferences) {
  std::mt19937 rng(3);
  for (Side side : {Side::kRight, Side::kLeft}) {
    for (int trial = 0; trial < 10; ++trial) {
      const Eigen::VectorXd q = RandomPose(robot_, rng);
      const Eigen::Matrix3Xd jacobian = robot_.HandJacobian(side, q);
      ASSERT_EQ(jacobian.cols(), robot_.num_joints());
      for (int i = 0; i < robot_.num_joints(); ++i) {
        Eigen::VectorXd plus = q, minus = q;
        plus[i] += kFiniteDifferenceStep;
        minus[i] -= kFiniteDifferenceStep;
        const Eigen::Vector3d numeric =
            (robot_.HandPosition(side, plus) - robot_.HandPosition(side, minus)) / (2 * kFiniteDifferenceStep);
        EXPECT_LT((jacobian.col(i) - numeric).norm(), kJacobianTolerance) << robot_.joints()[i].name;
      }
    }
  }
}

TEST_F(HandKinematicsTest, ConcurrentCallsAgreeWithSerialOnes) {
  constexpr int kPoses = 400;
  std::mt19937 rng(5);
  std::vector<Eigen::VectorXd> poses;
  std::vector<Eigen::Vector3d> serial;
  for (int i = 0; i < kPoses; ++i) {
    poses.push_back(RandomPose(robot_, rng));
    serial.push_back(robot_.HandPosition(i % 2 ? Side::kLeft : Side::kRight, poses.back()));
  }
  std::vector<Eigen::Vector3d> parallel(kPoses);
  auto work = [&](int start) {
    for (int i = start; i < kPoses; i += 2) parallel[i] = robot_.HandPosition(i % 2 ? Side::kLeft : Side::kRight, poses[i]);
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  for (int i = 0; i < kPoses; ++i) EXPECT_EQ(parallel[i], serial[i]) << "pose " << i;
}

TEST_F(HandKinematicsTest, ChestToWorldFollowsTheTrunkJoints) {
  // the model: BODY at z 0.707, CHEST_LINK0 0.032 forward and 0.3507 up,
  // CHEST_LINK1 at the same origin (the yaw and pitch axes cross there)
  const Eigen::Vector3d origin(0.032, 0.0, 0.707 + 0.3507);
  Eigen::Isometry3d pose = robot_.ChestToWorld(Zero());
  EXPECT_LT((pose.translation() - origin).norm(), kPositionTolerance);
  EXPECT_TRUE(pose.linear().isIdentity(kPositionTolerance));
  Eigen::VectorXd q = Zero();
  q[robot_.JointIndex("CHEST_JOINT0")] = kPi / 2;  // yaw: chest x points to world y
  pose = robot_.ChestToWorld(q);
  EXPECT_LT((pose.translation() - origin).norm(), kPositionTolerance);
  EXPECT_LT((pose.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), kPositionTolerance);
  // the arms do not move the chest
  q[robot_.JointIndex("RARM_JOINT0")] = -1.0;
  EXPECT_TRUE(robot_.ChestToWorld(q).isApprox(pose, kPositionTolerance));
}

TEST_F(HandKinematicsTest, WrongSizeIsRejected) {
  try {
    robot_.HandPosition(Side::kRight, Eigen::VectorXd::Zero(3));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("q has 3 entries, the model has 18 joints"));
  }
  EXPECT_THROW(robot_.HandJacobian(Side::kLeft, Eigen::VectorXd::Zero(19)), std::invalid_argument);
  EXPECT_THROW(robot_.ChestToWorld(Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

}  // namespace
}  // namespace odori
