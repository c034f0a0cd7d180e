// Skeleton dialects: which BVH joint carries each body segment the retarget
// needs, and the local axes of the trunk segments in their neutral pose.
// Built in: "cmu" (CMU/Daz names: hip, chest, head, rShldr, rForeArm, rHand,
// ...; Y up, facing +Z, every joint frame world-aligned at rest) and "bandai"
// (Bandai Namco: Hips, Chest, Head, UpperArm_R, LowerArm_R, Hand_R, ...;
// bones along local X). Any other skeleton: a YAML mapping file.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "motion/bvh.h"

namespace odori {

enum class Segment {
  kPelvis,
  kChest,
  kHead,
  kRightUpperArm,
  kRightForearm,
  kRightHand,
  kLeftUpperArm,
  kLeftForearm,
  kLeftHand,
};
inline constexpr int kNumSegments = 9;
inline constexpr int kNumTrunkSegments = 3;  // pelvis, chest, head carry axes

// "pelvis", "chest", "head", "right_upper_arm", ... (also the YAML keys).
const char* SegmentName(Segment segment);

// A segment's joint is the BVH joint whose origin is the segment's proximal
// joint and whose rotation moves it: upper arm = the shoulder joint, forearm =
// the elbow joint, hand = the wrist joint.
struct SkeletonDialect {
  std::string name;                              // "cmu", "bandai" or the YAML path
  std::array<std::string, kNumSegments> joints;  // BVH joint name per Segment
  // For pelvis, chest and head: unit vectors in the joint's local frame that
  // point up and to the subject's left in the neutral upright pose. The
  // anatomical frame (x forward, y left, z up, the robot's chest convention)
  // is R_global * [left x up, left, up] (up re-orthogonalized against left).
  std::array<Eigen::Vector3d, kNumTrunkSegments> up;
  std::array<Eigen::Vector3d, kNumTrunkSegments> left;

  const std::string& joint(Segment s) const { return joints[static_cast<int>(s)]; }
};

SkeletonDialect CmuDialect();
SkeletonDialect BandaiDialect();

// Chooses the built-in dialect whose joint names the clip matches best.
// @throws MotionInputError when neither matches at all (asks for a dialect
// file) or when the best match lacks a segment (names the segment and joint).
SkeletonDialect DetectDialect(const BvhClip& clip);

// Reads a YAML dialect:
//   segments: {pelvis: NAME, chest: NAME, head: NAME, right_upper_arm: NAME,
//              right_forearm: NAME, right_hand: NAME, left_upper_arm: NAME,
//              left_forearm: NAME, left_hand: NAME}        # all required
//   axes:     {pelvis: {up: "+Y", left: "+X"}, chest: ..., head: ...}
//             # optional, each axis one of +X -X +Y -Y +Z -Z; default up +Y, left +X
// @throws MotionInputError naming the file and key on a missing, unknown or bad entry.
SkeletonDialect LoadDialectFile(const std::string& path);

// Index of each segment's joint in the clip.
// @throws MotionInputError "<clip>: lacks the <segment> segment (dialect <d> expects joint '<j>')".
std::array<int, kNumSegments> ResolveSegments(const BvhClip& clip, const SkeletonDialect& dialect);

}  // namespace odori
