// Integration: the five real clips in ../shared/mocap parse and retarget.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "motion/bvh.h"
#include "motion/retarget.h"

namespace odori {
namespace {

constexpr double kReachTolerance = 0.01;              // [m] Catmull-Rom may overshoot between frames
constexpr double kElbowOvershoot = 0.1;               // [rad] likewise, past the straight elbow
constexpr double kMinArmMotion = 0.1;                 // [rad] a dancing arm joint moves at least this much
constexpr double kMaxArmMotion = 2 * M_PI + 2 * 0.3;  // [rad] one turn + KeepWithinTurn's margins
constexpr double kMaxStep = M_PI / 2;  // [rad] per 5 ms sample (near-singular shoulders move fast)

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
      EXPECT_LT(motion, kMaxArmMotion) << c.file << " " << name;
      // no jumps, except whole-turn steps half a turn away from the range
      const JointInfo& info = robot_->Joint(name);
      for (int k = 1; k < q.size(); ++k) {
        if (std::abs(q[k] - q[k - 1]) < kMaxStep) continue;
        EXPECT_GT(std::abs(q[k] - q[k - 1]), M_PI) << c.file << " " << name << " sample " << k;
        for (double v : {q[k - 1], q[k]})
          EXPECT_TRUE(v < info.range_lower || v > info.range_upper) << c.file << " " << name << " " << v;
      }
    }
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

INSTANTIATE_TEST_SUITE_P(Clips, RealClipsTest,
                         ::testing::Values(ClipCase{"cmu_60_12_salsa_lead.bvh", "cmu", 0.05},
                                           ClipCase{"cmu_61_12_salsa_follow.bvh", "cmu", 0.05},
                                           ClipCase{"bandai1_dance-short_normal_001.bvh", "bandai", 0.0},
                                           ClipCase{"bandai1_byebye_happy_001.bvh", "bandai", 0.0},
                                           ClipCase{"bandai2_raise-up-both-hands_active_001.bvh", "bandai",
                                                    0.0}),
                         [](const ::testing::TestParamInfo<ClipCase>& param_info) {
                           std::string name = param_info.param.file;
                           name = name.substr(0, name.find('.'));
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace odori
