#include "motion/skeleton_dialect.h"

#include <yaml-cpp/yaml.h>

#include <set>

namespace odori {
namespace {

constexpr const char* kSegmentNames[kNumSegments] = {"pelvis",          "chest",         "head",
                                                     "right_upper_arm", "right_forearm", "right_hand",
                                                     "left_upper_arm",  "left_forearm",  "left_hand"};

// Human-readable segment name for messages: "right forearm".
std::string SegmentLabel(int s) {
  std::string label = kSegmentNames[s];
  for (char& c : label)
    if (c == '_') c = ' ';
  return label;
}

int MatchCount(const BvhClip& clip, const SkeletonDialect& dialect) {
  int count = 0;
  for (const std::string& name : dialect.joints)
    if (clip.JointIndex(name) >= 0) ++count;
  return count;
}

Eigen::Vector3d ParseAxis(const YAML::Node& node, const std::string& where) {
  const std::string text = node.IsScalar() ? node.as<std::string>() : std::string();
  static const std::pair<const char*, Eigen::Vector3d> kAxes[] = {
      {"+X", Eigen::Vector3d::UnitX()}, {"-X", -Eigen::Vector3d::UnitX()},
      {"+Y", Eigen::Vector3d::UnitY()}, {"-Y", -Eigen::Vector3d::UnitY()},
      {"+Z", Eigen::Vector3d::UnitZ()}, {"-Z", -Eigen::Vector3d::UnitZ()}};
  for (const auto& [name, axis] : kAxes)
    if (text == name) return axis;
  throw MotionInputError(where + " = '" + text + "' must be one of +X -X +Y -Y +Z -Z");
}

}  // namespace

const char* SegmentName(Segment segment) { return kSegmentNames[static_cast<int>(segment)]; }

SkeletonDialect CmuDialect() {
  SkeletonDialect d;
  d.name = "cmu";
  d.joints = {"hip", "chest", "head", "rShldr", "rForeArm", "rHand", "lShldr", "lForeArm", "lHand"};
  // every CMU joint frame is world-aligned in the T-pose rest: Y up, facing +Z, left +X
  for (int s = 0; s < kNumTrunkSegments; ++s) {
    d.up[s] = Eigen::Vector3d::UnitY();
    d.left[s] = Eigen::Vector3d::UnitX();
  }
  return d;
}

SkeletonDialect BandaiDialect() {
  SkeletonDialect d;
  d.name = "bandai";
  d.joints = {"Hips",   "Chest",      "Head",       "UpperArm_R", "LowerArm_R",
              "Hand_R", "UpperArm_L", "LowerArm_L", "Hand_L"};
  // bones run along local +X; the hips' local -Y points to the left leg
  // (UpperLeg_L offset -6.47 in y), the chest's and head's +Z to the left
  // shoulder (Shoulder_L offset +4.98 in z); checked on the clips' frames
  d.up = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX()};
  d.left = {-Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()};
  return d;
}

SkeletonDialect DetectDialect(const BvhClip& clip) {
  const SkeletonDialect cmu = CmuDialect();
  const SkeletonDialect bandai = BandaiDialect();
  const int cmu_count = MatchCount(clip, cmu);
  const int bandai_count = MatchCount(clip, bandai);
  if (cmu_count == 0 && bandai_count == 0) {
    throw MotionInputError(
        clip.origin +
        ": cannot detect the skeleton dialect: no joint named like CMU (hip, chest, head, rShldr, "
        "rForeArm, rHand, ...) or Bandai (Hips, Chest, Head, UpperArm_R, LowerArm_R, Hand_R, ...); "
        "give a YAML dialect file mapping segments to joint names");
  }
  SkeletonDialect best = cmu_count >= bandai_count ? cmu : bandai;
  ResolveSegments(clip, best);  // throws naming a missing segment
  return best;
}

std::array<int, kNumSegments> ResolveSegments(const BvhClip& clip, const SkeletonDialect& dialect) {
  std::array<int, kNumSegments> index;
  for (int s = 0; s < kNumSegments; ++s) {
    index[s] = clip.JointIndex(dialect.joints[s]);
    if (index[s] < 0) {
      throw MotionInputError(clip.origin + ": lacks the " + SegmentLabel(s) + " segment (dialect " +
                             dialect.name + " expects joint '" + dialect.joints[s] + "')");
    }
  }
  // the arm chains must be parent-to-child: shoulder above elbow above wrist
  for (int side = 0; side < 2; ++side) {
    const int base =
        side == 0 ? static_cast<int>(Segment::kRightUpperArm) : static_cast<int>(Segment::kLeftUpperArm);
    for (int k = 1; k < 3; ++k) {
      bool descends = false;
      for (int j = index[base + k]; j >= 0; j = clip.joints[j].parent)
        if (j == index[base + k - 1]) descends = true;
      if (!descends) {
        throw MotionInputError(clip.origin + ": joint '" + dialect.joints[base + k] + "' (" +
                               SegmentLabel(base + k) + ") is not a descendant of '" +
                               dialect.joints[base + k - 1] + "' (" + SegmentLabel(base + k - 1) + ")");
      }
    }
  }
  return index;
}

SkeletonDialect LoadDialectFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw MotionInputError(path + ": cannot open the dialect file");
  } catch (const YAML::Exception& e) {
    throw MotionInputError(path + ":" + std::to_string(e.mark.line + 1) + ": YAML error: " + e.msg);
  }
  if (!root.IsMap())
    throw MotionInputError(path + ": a dialect file must be a mapping with 'segments' (and optional 'axes')");
  SkeletonDialect d = CmuDialect();
  d.name = path;
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (key != "segments" && key != "axes") {
      throw MotionInputError(path + ":" + std::to_string(entry.first.Mark().line + 1) + ": unknown key '" +
                             key + "' (expected segments, axes)");
    }
  }
  const YAML::Node segments = root["segments"];
  if (!segments || !segments.IsMap()) throw MotionInputError(path + ": missing 'segments' mapping");
  std::set<std::string> seen;
  for (const auto& entry : segments) {
    const std::string key = entry.first.as<std::string>();
    int s = 0;
    while (s < kNumSegments && key != kSegmentNames[s]) ++s;
    if (s == kNumSegments) {
      throw MotionInputError(
          path + ":" + std::to_string(entry.first.Mark().line + 1) + ": segments." + key +
          " is not a segment (expected pelvis, chest, head, right_upper_arm, right_forearm, "
          "right_hand, left_upper_arm, left_forearm, left_hand)");
    }
    if (!entry.second.IsScalar() || entry.second.as<std::string>().empty()) {
      throw MotionInputError(path + ": segments." + key + " must be a joint name");
    }
    d.joints[s] = entry.second.as<std::string>();
    seen.insert(key);
  }
  for (int s = 0; s < kNumSegments; ++s) {
    if (!seen.count(kSegmentNames[s]))
      throw MotionInputError(path + ": segments." + kSegmentNames[s] +
                             " is missing (every segment is required)");
  }
  if (const YAML::Node axes = root["axes"]) {
    if (!axes.IsMap())
      throw MotionInputError(path + ": 'axes' must be a mapping of pelvis/chest/head to {up, left}");
    for (const auto& entry : axes) {
      const std::string key = entry.first.as<std::string>();
      int s = 0;
      while (s < kNumTrunkSegments && key != kSegmentNames[s]) ++s;
      if (s == kNumTrunkSegments)
        throw MotionInputError(path + ": axes." + key +
                               " is not a trunk segment (expected pelvis, chest, head)");
      for (const auto& axis : entry.second) {
        const std::string which = axis.first.as<std::string>();
        const std::string where = path + ": axes." + key + "." + which;
        if (which == "up")
          d.up[s] = ParseAxis(axis.second, where);
        else if (which == "left")
          d.left[s] = ParseAxis(axis.second, where);
        else
          throw MotionInputError(where + " is unknown (expected up, left)");
      }
      if (std::abs(d.up[s].dot(d.left[s])) > 0.5)
        throw MotionInputError(path + ": axes." + key + ": up and left must be different axes");
    }
  }
  return d;
}

}  // namespace odori
