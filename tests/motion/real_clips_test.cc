// Integration: the five real clips in ../shared/mocap parse and retarget.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "motion/angle_continuity.h"
#include "motion/bvh.h"
#include "motion/retarget.h"

namespace odori {
namespace {

constexpr double kReachTolerance = 0.01;  // [m] Catmull-Rom may overshoot between frames
constexpr double kElbowOvershoot = 0.1;   // [rad] likewise, past the straight elbow
constexpr double kMinArmMotion = 0.1;     // [rad] a dancing arm joint moves at least this much
// [rad] per 5 ms sample: no joint jumps by a turn (2 pi) or anything near
// it. Human arm joints peak near 20-30 rad/s (0.1-0.15 rad per sample), but
// an arm passing over the shoulder's pitch axis (the sideways singularity)
// makes the held pitch and the coaxial shoulder yaw turn by up to pi while
// it crosses the singular zone; a 30 Hz Bandai clip crosses it in 2-3
// source frames, and the largest such step is 0.64 rad (Bandai dance,
// right shoulder at 18.75 s).
constexpr double kMaxStep = 0.7;

struct ClipCase {
  const char* file;
  const char* dialect;
  double trim_s;
};

class RealClipsTest : public ::testing::TestWithParam<ClipCase> {
 protected:
  static void SetUpTestSuite() { robot_ = new RobotModel(RobotModel::Load("models/hrp2_upper.xml")); }
  static void TearDownTestSuite() { delete robot_; }
  static RobotModel* robot_;
};
RobotModel* RealClipsTest::robot_ = nullptr;

TEST_P(RealClipsTest, RetargetsWithPlausibleArmMotion) {
  const ClipCase& c = GetParam();
  RetargetOptions options;
  options.trim_start_s = c.trim_s;
  const BvhClip clip = ParseBvhFile(std::string("../shared/mocap/") + c.file);
  const RetargetResult r = Retarget(clip, *robot_, options);
  EXPECT_EQ(r.dialect, c.dialect);
  EXPECT_EQ(r.source_frames, clip.num_frames());
  const double duration = (clip.num_frames() - 1) * clip.frame_time_s - c.trim_s;
  EXPECT_EQ(r.trajectory.num_samples(), static_cast<int>(std::floor(duration * 200.0 + 1e-6)) + 1);
  EXPECT_EQ(r.trajectory.num_joints(), robot_->num_joints());
  ASSERT_TRUE(r.trajectory.angles.allFinite());
  for (const char* side : {"RARM", "LARM"}) {
    for (int j = 0; j < 4; ++j) {
      const std::string name = std::string(side) + "_JOINT" + std::to_string(j);
      const Eigen::VectorXd q = r.trajectory.angles.col(r.trajectory.JointIndex(name));
      const double motion = q.maxCoeff() - q.minCoeff();
      EXPECT_GT(motion, kMinArmMotion) << c.file << " " << name;
    }
  }
  // every joint continuous: no whole-turn step, no implausible step
  ASSERT_EQ(r.excess.size(), static_cast<size_t>(robot_->num_joints()));
  for (int j = 0; j < r.trajectory.num_joints(); ++j) {
    const std::string& name = r.trajectory.joint_names[j];
    const Eigen::VectorXd q = r.trajectory.angles.col(j);
    double largest = 0.0;
    for (int k = 1; k < q.size(); ++k) largest = std::max(largest, std::abs(q[k] - q[k - 1]));
    EXPECT_LT(largest, kMaxStep) << c.file << " " << name;
    EXPECT_EQ(CountTurnSteps(q), 0) << c.file << " " << name;
    EXPECT_EQ(r.excess[j].turn_steps, 0) << c.file << " " << name;
    // and on its best turn
    const JointInfo& info = robot_->Joint(name);
    EXPECT_EQ(TurnOffsetIntoRange(q, AngleRange{info.range_lower, info.range_upper}), 0)
        << c.file << " " << name;
  }
  // the elbow only flexes; hand targets stay within the robot's reach
  EXPECT_LE(r.trajectory.angles.col(r.trajectory.JointIndex("RARM_JOINT3")).maxCoeff(), kElbowOvershoot);
  const ArmGeometry arms = ArmGeometryFromModel(*robot_);
  for (int k = 0; k < r.trajectory.num_samples(); ++k) {
    EXPECT_LE((r.hands.right.row(k).transpose() - arms.right_shoulder).norm(),
              arms.right_length + kReachTolerance);
    EXPECT_LE((r.hands.left.row(k).transpose() - arms.left_shoulder).norm(),
              arms.left_length + kReachTolerance);
  }
  // the raw motion breaks some velocity limit (../shared/mocap/README.md)
  double worst = 0.0;
  for (const JointExcess& e : r.excess) worst = std::max(worst, e.peak_velocity / e.velocity_limit);
  EXPECT_GT(worst, 1.0) << c.file;
}

INSTANTIATE_TEST_SUITE_P(
    Clips, RealClipsTest,
    ::testing::Values(ClipCase{"cmu_60_12_salsa_lead.bvh", "cmu", 0.05},
                      ClipCase{"cmu_61_12_salsa_follow.bvh", "cmu", 0.05},
                      ClipCase{"cmu_60_12_salsa_lead.bvh", "cmu", 0.0},
                      ClipCase{"cmu_61_12_salsa_follow.bvh", "cmu", 0.0},
                      ClipCase{"bandai1_dance-short_normal_001.bvh", "bandai", 0.0},
                      ClipCase{"bandai1_byebye_happy_001.bvh", "bandai", 0.0},
                      ClipCase{"bandai2_raise-up-both-hands_active_001.bvh", "bandai", 0.0}),
    [](const ::testing::TestParamInfo<ClipCase>& param_info) {
      std::string name = param_info.param.file;
      name = name.substr(0, name.find('.'));
      for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return name + "_trim" + std::to_string(static_cast<int>(std::lround(1000 * param_info.param.trim_s))) +
             "ms";
    });

}  // namespace
}  // namespace odori
