#include "motion/bvh_kinematics.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace odori {
namespace {

constexpr double kTolerance = 1e-12;

TEST(BvhKinematicsTest, ChannelOrderAndPositionChannels) {
  // root translated by its position channels; child rotated Z then X (90 deg each)
  const char* text =
      "HIERARCHY\nROOT a\n{\nOFFSET 5 5 5\nCHANNELS 3 Xposition Yposition Zposition\n"
      "JOINT b\n{\nOFFSET 1 0 0\nCHANNELS 2 Zrotation Xrotation\n"
      "JOINT c\n{\nOFFSET 0 1 0\nCHANNELS 0\nEnd Site\n{\nOFFSET 0 0 1\n}\n}\n}\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.5\n1 2 3 90 90\n";
  const BvhClip clip = ParseBvhString(text, "fk.bvh");
  BvhPose pose;
  BvhForwardKinematics(clip, 0, &pose);
  // position channels replace the offset
  EXPECT_NEAR((pose.position[0] - Eigen::Vector3d(1, 2, 3)).norm(), 0.0, kTolerance);
  EXPECT_NEAR((pose.position[1] - Eigen::Vector3d(2, 2, 3)).norm(), 0.0, kTolerance);
  // R_b = Rz(90) Rx(90): local y -> Rz(90) (0, 0, 1) = (0, 0, 1)
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_NEAR((pose.rotation[1] - expected).norm(), 0.0, kTolerance);
  EXPECT_NEAR((pose.position[2] - Eigen::Vector3d(2, 2, 4)).norm(), 0.0, kTolerance);
}

TEST(BvhKinematicsTest, RealClipBonesKeepTheirLengths) {
  const BvhClip clip = ParseBvhFile("../shared/mocap/bandai2_raise-up-both-hands_active_001.bvh");
  const int upper = clip.JointIndex("UpperArm_L"), lower = clip.JointIndex("LowerArm_L");
  BvhPose pose;
  for (int f = 0; f < clip.num_frames(); f += 5) {
    BvhForwardKinematics(clip, f, &pose);
    EXPECT_NEAR((pose.position[lower] - pose.position[upper]).norm(), clip.joints[lower].offset.norm(), 1e-3)
        << f;
  }
}

}  // namespace
}  // namespace odori
