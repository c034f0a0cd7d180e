#include "motion/demo_dance.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "motion/arm_ik.h"
#include "motion/retarget.h"

namespace odori {
namespace {

constexpr double kAngleBuffer = 0.0873;    // [rad] the fit's default range buffer
constexpr double kClapGap = 0.12;          // [m] wrists at most this far apart at a clap
constexpr double kHandLength = 0.114;      // [m] wrist pitch to the hand joint (PARAMETERS.md)
constexpr double kCrossSeparation = 0.10;  // [m] right forearm above the left when crossed

class DemoDanceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    robot_ = new RobotModel(RobotModel::Load("models/hrp2_upper.xml"));
    demo_ = new RetargetResult(MakeDemoDance(*robot_, RetargetOptions()));
  }
  static void TearDownTestSuite() {
    delete demo_;
    delete robot_;
  }
  static Eigen::VectorXd Pose(double t) {
    return demo_->trajectory.angles.row(static_cast<int>(std::lround(t * 200))).transpose();
  }
  // hand point (wrist + hand length along the hand) in the chest frame
  static Eigen::Vector3d HandPoint(Side side, const Eigen::VectorXd& q) {
    const std::string prefix = side == Side::kRight ? "RARM_JOINT" : "LARM_JOINT";
    ArmAngles a;
    for (int j = 0; j < 6; ++j) a[j] = q[robot_->JointIndex(prefix + std::to_string(j))];
    return robot_->HandPosition(side, q) + kHandLength * ArmDirectionsFromAngles(a).hand();
  }
  static RobotModel* robot_;
  static RetargetResult* demo_;
};
RobotModel* DemoDanceTest::robot_ = nullptr;
RetargetResult* DemoDanceTest::demo_ = nullptr;

TEST_F(DemoDanceTest, TenSecondsAt200HzInModelOrder) {
  EXPECT_EQ(demo_->dialect, "builtin:demo");
  EXPECT_EQ(demo_->trajectory.num_samples(), 2001);
  EXPECT_EQ(demo_->trajectory.joint_names, robot_->JointNames());
  EXPECT_EQ(demo_->hands.right.rows(), 2001);
}

TEST_F(DemoDanceTest, InsideRangesAndStartsWithinTheBuffer) {
  const JointTrajectory& t = demo_->trajectory;
  for (int j = 0; j < t.num_joints(); ++j) {
    const JointInfo& info = robot_->Joint(t.joint_names[j]);
    EXPECT_GE(t.angles.col(j).minCoeff(), info.range_lower) << info.name;
    EXPECT_LE(t.angles.col(j).maxCoeff(), info.range_upper) << info.name;
    for (int k : {0, t.num_samples() - 1}) {
      EXPECT_GE(t.angles(k, j), info.range_lower + kAngleBuffer) << info.name << " sample " << k;
      EXPECT_LE(t.angles(k, j), info.range_upper - kAngleBuffer) << info.name << " sample " << k;
    }
  }
  for (const JointExcess& e : demo_->excess) EXPECT_EQ(e.fraction_outside_range, 0.0) << e.joint;
}

TEST_F(DemoDanceTest, FastGesturesExceedVelocityLimits) {
  int exceeded = 0;
  for (const JointExcess& e : demo_->excess) {
    if (e.peak_velocity > e.velocity_limit) ++exceeded;
    EXPECT_LT(e.peak_velocity, 2.5 * e.velocity_limit) << e.joint;  // physically reasonable
  }
  EXPECT_GE(exceeded, 4);
}

// C2: the largest change of the acceleration between neighbouring samples
// shrinks in proportion to the step (bounded jerk); a jump in acceleration
// would not shrink.
double WorstAccelerationStep(int joint, double rate_hz) {
  const int n = static_cast<int>(kDemoDurationS * rate_hz);
  std::vector<double> q(n + 1);
  for (int k = 0; k <= n; ++k) q[k] = DemoDancePose(k / rate_hz, 0.0)[joint];
  double worst = 0.0;
  for (int k = 2; k < n; ++k) {
    const double a1 = (q[k + 1] - 2 * q[k] + q[k - 1]) * rate_hz * rate_hz;
    const double a0 = (q[k] - 2 * q[k - 1] + q[k - 2]) * rate_hz * rate_hz;
    worst = std::max(worst, std::abs(a1 - a0));
  }
  return worst;
}

TEST_F(DemoDanceTest, IsSmoothC2) {
  constexpr double kRefinement = 10.0;
  constexpr double kShrinkAtLeast = 5.0;  // ideal 10 for bounded jerk
  for (int j = 0; j < 18; ++j) {
    const double coarse = WorstAccelerationStep(j, 200.0);
    const double fine = WorstAccelerationStep(j, 200.0 * kRefinement);
    if (coarse == 0.0) continue;  // a constant joint (the hands)
    EXPECT_LT(fine * kShrinkAtLeast, coarse) << Hrp2JointNames()[j];
  }
}

TEST_F(DemoDanceTest, HandsComeTogetherInAClap) {
  double closest = 1e9;
  for (double t = 5.0; t < 6.2; t += 0.005) {
    const Eigen::VectorXd q = Pose(t);
    closest = std::min(closest,
                       (robot_->HandPosition(Side::kRight, q) - robot_->HandPosition(Side::kLeft, q)).norm());
  }
  EXPECT_LT(closest, kClapGap);
  // in front of the chest (x > 0.15 m)
  EXPECT_GT(robot_->HandPosition(Side::kRight, Pose(5.6)).x(), 0.15);
}

TEST_F(DemoDanceTest, ArmsCrossInFrontOfTheChest) {
  const Eigen::VectorXd q = Pose(7.0);
  const Eigen::Vector3d right = HandPoint(Side::kRight, q), left = HandPoint(Side::kLeft, q);
  EXPECT_GT(right.y(), 0.0);  // the right hand is past the midline, on the left
  EXPECT_LT(left.y(), 0.0);
  EXPECT_GT(right.z() - left.z(), kCrossSeparation);
  EXPECT_GT(std::min(right.x(), left.x()), 0.15);
}

TEST_F(DemoDanceTest, NoSelfPenetrationAtAnySample) {
  // MuJoCo's collision detection on the model (arms against torso, head and
  // each other); a pose driving the forearm into the chest does collide
  const mjModel* m = robot_->model();
  mjData* d = mj_makeData(m);
  auto penetrations = [&](const Eigen::VectorXd& q) {
    for (int j = 0; j < robot_->num_joints(); ++j) d->qpos[robot_->joints()[j].qpos_adr] = q[j];
    mj_forward(m, d);
    int count = 0;
    for (int c = 0; c < d->ncon; ++c)
      if (d->contact[c].dist < 0) ++count;
    return count;
  };
  Eigen::VectorXd into_chest = Eigen::VectorXd::Zero(robot_->num_joints());
  into_chest[robot_->JointIndex("RARM_JOINT0")] = -1.2;
  into_chest[robot_->JointIndex("RARM_JOINT2")] = 1.6;
  into_chest[robot_->JointIndex("RARM_JOINT3")] = -2.3;
  EXPECT_GT(penetrations(into_chest), 0);
  for (int k = 0; k < demo_->trajectory.num_samples(); ++k) {
    EXPECT_EQ(penetrations(demo_->trajectory.angles.row(k).transpose()), 0)
        << "t = " << demo_->trajectory.time(k);
  }
  mj_deleteData(d);
}

TEST_F(DemoDanceTest, HandTargetsAreTheDemosWrists) {
  for (int k = 0; k < demo_->trajectory.num_samples(); k += 97) {
    const Eigen::VectorXd q = demo_->trajectory.angles.row(k).transpose();
    EXPECT_NEAR((demo_->hands.left.row(k).transpose() - robot_->HandPosition(Side::kLeft, q)).norm(), 0.0,
                1e-12);
  }
}

}  // namespace
}  // namespace odori
