// HumanSkeleton: the retargeted human's arms beside the replay, and the
// pipeline drawing it when render.skeleton is on.
#include "experiment/human_skeleton.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "experiment/config.h"
#include "experiment/pipeline.h"
#include "motion/demo_dance.h"

namespace odori {
namespace {

namespace fs = std::filesystem;

constexpr double kExact = 1e-12;        // [m]
constexpr double kResampledArm = 0.02;  // [m]: Catmull-Rom between source frames bends bone lengths a little

const RobotModel& Hrp2() {
  static const RobotModel* robot = new RobotModel(RobotModel::Load("models/hrp2_upper.xml"));
  return *robot;
}

const RetargetResult& Salsa() {
  static const RetargetResult* motion = [] {
    RetargetOptions options;
    options.trim_start_s = 0.05;
    return new RetargetResult(RetargetFile("../shared/mocap/cmu_60_12_salsa_lead.bvh", Hrp2(), options));
  }();
  return *motion;
}

TEST(HumanSkeletonTest, ArmsAreTheRobotScaledHumanOnTheReferenceChest) {
  const RetargetResult& motion = Salsa();
  const ArmGeometry arms = ArmGeometryFromModel(Hrp2());
  const Eigen::VectorXd time_s = Eigen::VectorXd::LinSpaced(50, 0.0, motion.trajectory.duration_s());
  const auto skeleton = HumanSkeleton(motion, Hrp2(), time_s);
  ASSERT_EQ(skeleton.size(), 50u);
  const Eigen::Vector3d beside(0.0, kSkeletonBesideM, 0.0);
  for (int k = 0; k < 50; ++k) {
    ASSERT_EQ(skeleton[k].size(), 7u);
    const int i = static_cast<int>(std::round(time_s[k] * motion.trajectory.rate_hz));
    const Eigen::Isometry3d chest = Hrp2().ChestToWorld(motion.trajectory.angles.row(i).transpose());
    // shoulder bar: the robot's shoulders; right wrist: the hand target of (5.2)
    EXPECT_LT((skeleton[k][0].first - (chest * arms.right_shoulder + beside)).norm(), kExact);
    EXPECT_LT((skeleton[k][0].second - (chest * arms.left_shoulder + beside)).norm(), kExact);
    const Eigen::Vector3d wrist = chest * Eigen::Vector3d(motion.hands.right.row(i).transpose()) + beside;
    EXPECT_LT((skeleton[k][4].second - wrist).norm(), kExact);
    // each arm is as long as the robot's (rigid BVH bones, scaled)
    for (int s = 0; s < 2; ++s) {
      const double length = (skeleton[k][3 + 2 * s].second - skeleton[k][3 + 2 * s].first).norm() +
                            (skeleton[k][4 + 2 * s].second - skeleton[k][4 + 2 * s].first).norm();
      EXPECT_NEAR(length, s == 0 ? arms.right_length : arms.left_length, kResampledArm) << "t=" << time_s[k];
    }
  }
}

TEST(HumanSkeletonTest, TimesOutsideTheMotionTakeItsEnds) {
  const RetargetResult& motion = Salsa();
  Eigen::VectorXd times(2);
  times << -1.0, motion.trajectory.duration_s() + 5.0;
  Eigen::VectorXd ends(2);
  ends << 0.0, motion.trajectory.duration_s();
  const auto clamped = HumanSkeleton(motion, Hrp2(), times);
  const auto exact = HumanSkeleton(motion, Hrp2(), ends);
  ASSERT_EQ(clamped.size(), 2u);
  for (int k = 0; k < 2; ++k)
    for (int s = 0; s < 7; ++s) EXPECT_EQ(clamped[k][s].second, exact[k][s].second);
}

TEST(HumanSkeletonTest, TheDemoHasNoHuman) {
  const RetargetResult demo = MakeDemoDance(Hrp2(), RetargetOptions());
  EXPECT_TRUE(HumanSkeleton(demo, Hrp2(), Eigen::VectorXd::LinSpaced(5, 0.0, 1.0)).empty());
}

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(HumanSkeletonTest, RenderSkeletonDrawsIt) {
  // render.skeleton had no effect before: no stage passed the human to the renderer
  const fs::path root = fs::temp_directory_path() / ("odori_skeleton_test_" + std::to_string(::getpid()));
  fs::remove_all(root);
  std::string frame[2];
  for (int on = 0; on < 2; ++on) {
    ExperimentConfig config = LoadConfig(
        "experiments/thesis/velocity_0.8.yaml",
        {ParseOverride("motion.duration_s=0.3"), ParseOverride("fit.solver=none"), ParseOverride("refine.levels=0"),
         ParseOverride("render.width=160"), ParseOverride("render.height=120"),
         ParseOverride(std::string("render.skeleton=") + (on ? "true" : "false"))});
    ApplyRunModes(config, false, false);
    RunOptions options;
    options.out_dir = (root / (on ? "on" : "off")).string();
    options.write_index = false;
    options.plots = false;
    RunExperiment(config, options);
    frame[on] = Slurp(root / (on ? "on" : "off") / "frames" / "000000.png");
    ASSERT_FALSE(frame[on].empty());
  }
  EXPECT_NE(frame[0], frame[1]);
  fs::remove_all(root);
}

}  // namespace
}  // namespace odori
