#include <algorithm>
#include "motion/retarget.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <limits>
#include <random>

#include "motion/bvh.h"
#include "motion/synthetic_bvh.h"

namespace odori {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr double kRoundTripTolerance = 1e-6;  // [rad], the figure
constexpr double kHandTolerance = 1e-9;       // [m]
constexpr double kMirrorTolerance = 1e-9;     // [rad]
constexpr char kModelPath[] = "models/hrp2_upper.xml";

// Random HRP-2 poses inside the limits and away from the IK singularities
// (elbow bent >= 0.3 rad, arm not along the y axis, |wrist pitch| <= 1.3), in
// Hrp2JointNames() order.
std::vector<Eigen::VectorXd> RandomPoses(int n, unsigned seed) {
  std::mt19937 rng(seed);
  auto u = [&rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  std::vector<Eigen::VectorXd> poses;
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(18);
    q << u(-0.7, 0.7), u(0.0, 1.0), u(-0.7, 0.7), u(-0.5, 0.7),  // chest, neck
        u(-2.5, 0.6), u(-1.3, 0.1), u(-1.5, 1.5), u(-2.3, -0.3), u(-1.5, 1.5), u(-1.3, 1.3),
        0.0,  // right arm
        u(-2.5, 0.6), u(-0.1, 1.3), u(-1.5, 1.5), u(-2.3, -0.3), u(-1.5, 1.5), u(-1.3, 1.3), 0.0;  // left arm
    poses.push_back(q);
  }
  return poses;
}

class RetargetTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { robot_ = new RobotModel(RobotModel::Load(kModelPath)); }
  static void TearDownTestSuite() { delete robot_; }
  static RobotModel* robot_;
};
RobotModel* RetargetTest::robot_ = nullptr;

TEST_F(RetargetTest, ModelArmGeometryMatchesParameters) {
  const ArmGeometry arms = ArmGeometryFromModel(*robot_);
  EXPECT_NEAR((arms.right_shoulder - Eigen::Vector3d(0.008, -0.28, 0.181)).norm(), 0.0, kHandTolerance);
  EXPECT_NEAR((arms.left_shoulder - Eigen::Vector3d(0.008, 0.28, 0.181)).norm(), 0.0, kHandTolerance);
  EXPECT_NEAR(arms.right_length, 0.5, kHandTolerance);
  EXPECT_NEAR(arms.left_length, 0.5, kHandTolerance);
  // the arm ranges the IK aims for are the model's
  for (int j = 0; j < 6; ++j) {
    const JointInfo& right = robot_->Joint("RARM_JOINT" + std::to_string(j));
    const JointInfo& left = robot_->Joint("LARM_JOINT" + std::to_string(j));
    EXPECT_EQ(arms.right_ranges[j].lower, right.range_lower) << j;
    EXPECT_EQ(arms.right_ranges[j].upper, right.range_upper) << j;
    EXPECT_EQ(arms.left_ranges[j].lower, left.range_lower) << j;
    EXPECT_EQ(arms.left_ranges[j].upper, left.range_upper) << j;
  }
  EXPECT_GT(arms.left_ranges[1].upper, 1.0);  // the left roll range is mirrored
}

TEST_F(RetargetTest, RoundTripFromKnownJointAnglesThroughTheModel) {
  // a BVH written from known angles at 200 Hz, the body facing an odd direction
  const std::vector<Eigen::VectorXd> poses = RandomPoses(200, 11);
  const BvhClip clip =
      ParseBvhString(testing::SyntheticHrp2Bvh(poses, 0.005, Eigen::Vector3d(30, -40, 10)), "synthetic.bvh");
  const RetargetResult result = Retarget(clip, *robot_, RetargetOptions());
  EXPECT_EQ(result.dialect, "cmu");
  EXPECT_EQ(result.source_frames, 200);
  EXPECT_NEAR(result.source_rate_hz, 200.0, 1e-9);
  ASSERT_EQ(result.trajectory.num_samples(), 200);
  ASSERT_EQ(result.trajectory.joint_names, robot_->JointNames());
  const std::vector<std::string>& names = Hrp2JointNames();
  for (int k = 0; k < 200; ++k) {
    Eigen::VectorXd truth_model_order(robot_->num_joints());
    for (int j = 0; j < 18; ++j) {
      const int c = result.trajectory.JointIndex(names[j]);
      ASSERT_GE(c, 0) << names[j];
      EXPECT_NEAR(result.trajectory.angles(k, c), poses[k][j], kRoundTripTolerance)
          << "frame " << k << " " << names[j];
      truth_model_order[robot_->JointIndex(names[j])] = poses[k][j];
    }
    // hand targets (ratio 1 here) equal the model's forward kinematics: this
    // checks the IK's signs against RobotModel::HandPosition
    EXPECT_NEAR(
        (result.hands.right.row(k).transpose() - robot_->HandPosition(Side::kRight, truth_model_order))
            .norm(),
        0.0, kHandTolerance)
        << k;
    EXPECT_NEAR(
        (result.hands.left.row(k).transpose() - robot_->HandPosition(Side::kLeft, truth_model_order)).norm(),
        0.0, kHandTolerance)
        << k;
  }
  // inside the limits: no range excess, but random poses 5 ms apart are fast
  ASSERT_EQ(result.excess.size(), static_cast<size_t>(robot_->num_joints()));
  for (const JointExcess& e : result.excess) {
    EXPECT_EQ(e.range_excess_rad, 0.0) << e.joint;
    EXPECT_EQ(e.fraction_outside_range, 0.0) << e.joint;
    EXPECT_EQ(e.velocity_limit, robot_->Joint(e.joint).velocity_limit);
  }
  EXPECT_GT(result.excess[robot_->JointIndex("RARM_JOINT0")].peak_velocity, 10.0);
}

TEST_F(RetargetTest, TrimDropsTheLeadInAndStartsAtZero) {
  const std::vector<Eigen::VectorXd> poses = RandomPoses(60, 5);
  const BvhClip clip =
      ParseBvhString(testing::SyntheticHrp2Bvh(poses, 0.005, Eigen::Vector3d(0, 0, 0)), "synthetic.bvh");
  RetargetOptions options;
  const RetargetResult full = Retarget(clip, *robot_, options);
  options.trim_start_s = 0.05;
  const RetargetResult trimmed = Retarget(clip, *robot_, options);
  EXPECT_EQ(trimmed.trajectory.t0_s, 0.0);
  ASSERT_EQ(trimmed.trajectory.num_samples(), full.trajectory.num_samples() - 10);
  EXPECT_NEAR((trimmed.trajectory.angles.row(0) - full.trajectory.angles.row(10)).norm(), 0.0, 1e-9);
  options.trim_start_s = 1.0;
  EXPECT_THAT(
      [&] {
        try {
          Retarget(clip, *robot_, options);
        } catch (const MotionInputError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      AllOf(HasSubstr("synthetic.bvh"), HasSubstr("trim_start_s = 1 s it leaves 0 samples"),
            HasSubstr("the fit needs at least 4")));
  // a trim that leaves 3 samples is as bad: a cubic B-spline fit needs 4
  options.trim_start_s = 0.295 - 0.01;
  EXPECT_THROW(Retarget(clip, *robot_, options), MotionInputError);
  options.trim_start_s = 0.295 - 0.015;
  EXPECT_EQ(Retarget(clip, *robot_, options).trajectory.num_samples(), 4);
  options.trim_start_s = -0.1;
  EXPECT_THROW(Retarget(clip, *robot_, options), MotionInputError);
}

TEST_F(RetargetTest, ClipLackingASegmentNamesIt) {
  std::string text = testing::SyntheticHrp2Bvh(RandomPoses(3, 1), 0.01, Eigen::Vector3d::Zero());
  text.replace(text.find("rForeArm"), 8, "rElbowXY");
  // the line where the missing joint was expected: its parent segment's
  const long shoulder_line = 1 + std::count(text.begin(), text.begin() + text.find("rShldr"), '\n');
  try {
    Retarget(ParseBvhString(text, "no_forearm.bvh"), *robot_, RetargetOptions());
    FAIL() << "expected MotionInputError";
  } catch (const MotionInputError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("no_forearm.bvh:" + std::to_string(shoulder_line) + ":"),
                                HasSubstr("lacks the right forearm segment"), HasSubstr("'rForeArm'"),
                                HasSubstr("below joint 'rShldr'")));
  }
}

TEST_F(RetargetTest, YamlDialectMapsOtherNames) {
  const std::vector<Eigen::VectorXd> poses = RandomPoses(20, 2);
  std::string text = testing::SyntheticHrp2Bvh(poses, 0.005, Eigen::Vector3d(0, 90, 0));
  for (auto [from, to] : std::vector<std::pair<std::string, std::string>>{{"ROOT hip", "ROOT Pelvis"},
                                                                          {"JOINT chest", "JOINT Thorax"},
                                                                          {"JOINT head", "JOINT Skull"},
                                                                          {"JOINT rShldr", "JOINT R_Arm"},
                                                                          {"JOINT rForeArm", "JOINT R_Elbow"},
                                                                          {"JOINT rHand", "JOINT R_Wrist"},
                                                                          {"JOINT lShldr", "JOINT L_Arm"},
                                                                          {"JOINT lForeArm", "JOINT L_Elbow"},
                                                                          {"JOINT lHand", "JOINT L_Wrist"}}) {
    text.replace(text.find(from), from.size(), to);
  }
  const std::string yaml_path = ::testing::TempDir() + "/odori_dialect.yaml";
  std::ofstream(yaml_path) << "segments:\n  pelvis: Pelvis\n  chest: Thorax\n  head: Skull\n"
                              "  right_upper_arm: R_Arm\n  right_forearm: R_Elbow\n  right_hand: R_Wrist\n"
                              "  left_upper_arm: L_Arm\n  left_forearm: L_Elbow\n  left_hand: L_Wrist\n"
                              "axes:\n  pelvis: {up: '+Y', left: '+X'}\n";
  const BvhClip clip = ParseBvhString(text, "custom.bvh");
  EXPECT_THROW(Retarget(clip, *robot_, RetargetOptions()), MotionInputError);  // not detectable
  RetargetOptions options;
  options.dialect_file = yaml_path;
  const RetargetResult result = Retarget(clip, *robot_, options);
  EXPECT_EQ(result.dialect, yaml_path);
  const int c = result.trajectory.JointIndex("LARM_JOINT3");
  for (int k = 0; k < 20; ++k) EXPECT_NEAR(result.trajectory.angles(k, c), poses[k][14], kRoundTripTolerance);
  std::remove(yaml_path.c_str());
}

TEST(MeasureExcessTest, VelocityRangeAndTurnSteps) {
  // a joint turning continuously past pi at 2 rad/s: no turn step, and the
  // velocity from plain differences
  JointTrajectory t;
  t.joint_names = {"A", "C"};
  t.angles.resize(5, 2);
  t.angles.col(0) << 3.12, 3.13, 3.14, 3.15, 3.16;
  t.angles.col(1) << 0.0, 0.01, 0.02 + 2 * M_PI, 0.03 + 2 * M_PI, 0.04 + 2 * M_PI;  // one 2 pi step
  JointInfo a;
  a.name = "A";
  a.range_lower = -1.0;
  a.range_upper = 1.0;
  a.velocity_limit = 3.0;
  JointInfo c = a;
  c.name = "C";
  JointInfo missing;
  missing.name = "B";
  const std::vector<JointExcess> e = MeasureExcess(t, {a, missing, c});
  ASSERT_EQ(e.size(), 3u);
  EXPECT_NEAR(e[0].peak_velocity, 2.0, 1e-9);
  EXPECT_EQ(e[0].turn_steps, 0);
  EXPECT_NEAR(e[0].range_excess_rad, 3.16 - 1.0, 1e-12);
  EXPECT_NEAR(e[0].fraction_outside_range, 1.0, 1e-12);
  EXPECT_EQ(e[0].velocity_limit, 3.0);
  EXPECT_EQ(e[1].peak_velocity, 0.0);
  // a step is counted and, being no motion the robot could make, not hidden
  // from the velocity
  EXPECT_EQ(e[2].turn_steps, 1);
  EXPECT_GT(e[2].peak_velocity, M_PI / (2 * t.dt()));
}

TEST(ShiftTurnsIntoRangeTest, ShiftsEachJointByWholeTurns) {
  JointTrajectory t;
  t.joint_names = {"A", "B", "C"};
  t.angles.resize(3, 3);
  t.angles.col(0) << 0.1 + 4 * M_PI, 0.2 + 4 * M_PI, 0.3 + 4 * M_PI;  // two turns up
  t.angles.col(1) << 5.0, 6.0, 7.0;                                   // no range
  t.angles.col(2) << -0.5, 0.0, 0.5;                                  // inside
  JointInfo a;
  a.name = "A";
  a.range_lower = -1.0;
  a.range_upper = 1.0;
  JointInfo b;
  b.name = "B";
  b.range_lower = -std::numeric_limits<double>::infinity();
  b.range_upper = std::numeric_limits<double>::infinity();
  JointInfo c = a;
  c.name = "C";
  JointInfo missing = a;
  missing.name = "D";
  const Eigen::MatrixXd before = t.angles;
  ShiftTurnsIntoRange({a, b, c, missing}, &t);
  EXPECT_NEAR((t.angles.col(0) - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 0.0, 1e-12);
  EXPECT_EQ(t.angles.col(1), before.col(1));
  EXPECT_EQ(t.angles.col(2), before.col(2));
}

// Mirrors a clip left/right: X (the CMU left axis) negated in offsets and
// positions, Y and Z rotations negated, r/l joint names swapped.
BvhClip MirrorCmuClip(BvhClip clip) {
  for (BvhJoint& joint : clip.joints) {
    joint.offset.x() = -joint.offset.x();
    joint.end_site.x() = -joint.end_site.x();
    if (joint.name.size() > 1 && (joint.name[0] == 'r' || joint.name[0] == 'l') &&
        std::isupper(joint.name[1])) {
      joint.name[0] = joint.name[0] == 'r' ? 'l' : 'r';
    } else if (joint.name == "rightEye" || joint.name == "leftEye") {
      joint.name = joint.name == "rightEye" ? "leftEye" : "rightEye";
    }
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      const BvhChannel ch = joint.channels[c];
      if (ch == BvhChannel::kXposition || ch == BvhChannel::kYrotation || ch == BvhChannel::kZrotation) {
        clip.motion.col(joint.first_channel + static_cast<int>(c)) *= -1.0;
      }
    }
  }
  return clip;
}

TEST_F(RetargetTest, MirroredClipGivesMirroredAngles) {
  RetargetOptions options;
  options.trim_start_s = 0.05;
  const BvhClip clip = ParseBvhFile("../shared/mocap/cmu_60_12_salsa_lead.bvh");
  const RetargetResult original = Retarget(clip, *robot_, options);
  const RetargetResult mirrored = Retarget(MirrorCmuClip(clip), *robot_, options);
  ASSERT_EQ(original.trajectory.num_samples(), mirrored.trajectory.num_samples());
  // joint -> (mirror joint, sign)
  std::vector<std::tuple<std::string, std::string, double>> pairs = {{"CHEST_JOINT0", "CHEST_JOINT0", -1},
                                                                     {"CHEST_JOINT1", "CHEST_JOINT1", 1},
                                                                     {"HEAD_JOINT0", "HEAD_JOINT0", -1},
                                                                     {"HEAD_JOINT1", "HEAD_JOINT1", 1}};
  const double arm_sign[6] = {1, -1, -1, 1, -1, 1};
  for (int j = 0; j < 6; ++j) {
    pairs.emplace_back("RARM_JOINT" + std::to_string(j), "LARM_JOINT" + std::to_string(j), arm_sign[j]);
    pairs.emplace_back("LARM_JOINT" + std::to_string(j), "RARM_JOINT" + std::to_string(j), arm_sign[j]);
  }
  for (const auto& [joint, mirror, sign] : pairs) {
    const Eigen::VectorXd a = original.trajectory.angles.col(original.trajectory.JointIndex(joint));
    const Eigen::VectorXd b = mirrored.trajectory.angles.col(mirrored.trajectory.JointIndex(mirror));
    EXPECT_NEAR((a - sign * b).cwiseAbs().maxCoeff(), 0.0, kMirrorTolerance) << joint << " vs " << mirror;
  }
  // hand targets mirror in y
  Eigen::MatrixXd left = mirrored.hands.left;
  left.col(1) *= -1.0;
  EXPECT_NEAR((original.hands.right - left).cwiseAbs().maxCoeff(), 0.0, kHandTolerance);
}

}  // namespace
}  // namespace odori
