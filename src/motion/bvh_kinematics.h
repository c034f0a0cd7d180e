// Forward kinematics of a parsed BVH skeleton: the global rotation and
// position of every joint for one frame, in the file's world frame and units.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "motion/bvh.h"

namespace odori {

// Global frames of all joints of a clip for one frame (index = joint index).
struct BvhPose {
  std::vector<Eigen::Matrix3d> rotation;  // joint frame -> world
  std::vector<Eigen::Vector3d> position;  // joint origin in the world [file units]
};

// The joint's local rotation for `frame`: the product of its rotation
// channels in file order, R = R_c1 R_c2 R_c3 (BVH convention; degrees in the
// file). Identity for a joint without rotation channels.
Eigen::Matrix3d BvhLocalRotation(const BvhClip& clip, int joint, int frame);

// The joint's translation in its parent frame for `frame`: its OFFSET, with
// each component that has a position channel replaced by the channel's value
// (the Bandai files repeat the offsets in their position channels; the CMU
// root's offset is zero, so replacing and adding agree there).
Eigen::Vector3d BvhLocalTranslation(const BvhClip& clip, int joint, int frame);

// Global frames: R_j = R_parent R_local, p_j = p_parent + R_parent t_local.
// @pre 0 <= frame < clip.num_frames().
void BvhForwardKinematics(const BvhClip& clip, int frame, BvhPose* pose);

}  // namespace odori
