#include "motion/bvh_kinematics.h"

#include <Eigen/Geometry>
#include <cassert>
#include <cmath>

namespace odori {
namespace {
constexpr double kDegToRad = M_PI / 180.0;
}  // namespace

Eigen::Matrix3d BvhLocalRotation(const BvhClip& clip, int joint, int frame) {
  const BvhJoint& j = clip.joints[joint];
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  for (size_t c = 0; c < j.channels.size(); ++c) {
    const double angle = clip.motion(frame, j.first_channel + static_cast<int>(c)) * kDegToRad;
    switch (j.channels[c]) {
      case BvhChannel::kXrotation:
        rotation = rotation * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX());
        break;
      case BvhChannel::kYrotation:
        rotation = rotation * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY());
        break;
      case BvhChannel::kZrotation:
        rotation = rotation * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ());
        break;
      default:
        break;
    }
  }
  return rotation;
}

Eigen::Vector3d BvhLocalTranslation(const BvhClip& clip, int joint, int frame) {
  const BvhJoint& j = clip.joints[joint];
  Eigen::Vector3d translation = j.offset;
  for (size_t c = 0; c < j.channels.size(); ++c) {
    const double value = clip.motion(frame, j.first_channel + static_cast<int>(c));
    switch (j.channels[c]) {
      case BvhChannel::kXposition:
        translation.x() = value;
        break;
      case BvhChannel::kYposition:
        translation.y() = value;
        break;
      case BvhChannel::kZposition:
        translation.z() = value;
        break;
      default:
        break;
    }
  }
  return translation;
}

void BvhForwardKinematics(const BvhClip& clip, int frame, BvhPose* pose) {
  assert(frame >= 0 && frame < clip.num_frames());
  const size_t n = clip.joints.size();
  pose->rotation.resize(n);
  pose->position.resize(n);
  // parents precede children in file order, so one forward pass suffices
  for (size_t j = 0; j < n; ++j) {
    const int parent = clip.joints[j].parent;
    const Eigen::Matrix3d local = BvhLocalRotation(clip, static_cast<int>(j), frame);
    const Eigen::Vector3d t = BvhLocalTranslation(clip, static_cast<int>(j), frame);
    if (parent < 0) {
      pose->rotation[j] = local;
      pose->position[j] = t;
    } else {
      pose->rotation[j] = pose->rotation[parent] * local;
      pose->position[j] = pose->position[parent] + pose->rotation[parent] * t;
    }
  }
}

}  // namespace odori
