#include "motion/skeleton_dialect.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "motion/text_encoding.h"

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
  const std::string text = node.IsScalar() ? node.Scalar() : std::string();
  static const std::pair<const char*, Eigen::Vector3d> kAxes[] = {
      {"+X", Eigen::Vector3d::UnitX()}, {"-X", -Eigen::Vector3d::UnitX()},
      {"+Y", Eigen::Vector3d::UnitY()}, {"-Y", -Eigen::Vector3d::UnitY()},
      {"+Z", Eigen::Vector3d::UnitZ()}, {"-Z", -Eigen::Vector3d::UnitZ()}};
  for (const auto& [name, axis] : kAxes)
    if (text == name) return axis;
  throw MotionInputError(where + " = '" + text + "' must be one of +X -X +Y -Y +Z -Z");
}

// "<path>:<line>" of a node, or the path when it has no mark.
std::string LineOf(const std::string& path, const YAML::Node& node) {
  return node.Mark().is_null() ? path : path + ":" + std::to_string(node.Mark().line + 1);
}

// A mapping key, which must be a plain scalar: `? [a, b]` is YAML but no key of ours.
std::string ScalarKey(const YAML::Node& key, const std::string& path, const std::string& prefix) {
  if (!key.IsScalar())
    throw MotionInputError(LineOf(path, key) + ": " + (prefix.empty() ? "a key" : "a key under " + prefix) +
                           " must be a plain name, not a sequence or mapping");
  return key.Scalar();
}

// The file's text as YAML: a regular file of at most 1 MiB of UTF-8.
YAML::Node LoadDialectYaml(const std::string& path) {
  namespace fs = std::filesystem;
  constexpr std::uintmax_t kMaxDialectBytes = 1 << 20;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::is_directory(status)) throw MotionInputError(path + ": the dialect file is a directory");
  if (!fs::is_regular_file(status)) throw MotionInputError(path + ": cannot open the dialect file (no such file)");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec || size > kMaxDialectBytes)
    throw MotionInputError(path + ": the dialect file is larger than the cap of 1 MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MotionInputError(path + ": cannot open the dialect file");
  std::string text(static_cast<size_t>(size) + 1, '\0');  // bounded: one byte tells a file that grew
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  if (text.size() > size) throw MotionInputError(path + ": the dialect file grew while it was read");
  if (const size_t bad = FirstInvalidUtf8(text); bad != std::string::npos)
    throw MotionInputError(path + ":" + std::to_string(1 + std::count(text.begin(), text.begin() + bad, '\n')) +
                           ": the dialect file is not UTF-8 text");
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw MotionInputError(path + ":" + std::to_string(e.mark.line + 1) + ": YAML error: " + e.msg);
  }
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
  // the segment each one hangs from (pelvis, chest, head, arms), to say
  // where in the hierarchy a missing joint was expected
  constexpr int kProximal[kNumSegments] = {-1, 0, 1, 1, 3, 4, 1, 6, 7};
  std::array<int, kNumSegments> index;
  for (int s = 0; s < kNumSegments; ++s) index[s] = clip.JointIndex(dialect.joints[s]);
  for (int s = 0; s < kNumSegments; ++s) {
    if (index[s] >= 0) continue;
    int p = kProximal[s];
    while (p >= 0 && index[p] < 0) p = kProximal[p];
    const int line = p >= 0 ? clip.joints[index[p]].line : (clip.joints.empty() ? 1 : clip.joints[0].line);
    const std::string under = p >= 0 ? " below joint '" + dialect.joints[p] + "' (" + SegmentLabel(p) + ")" : "";
    throw MotionInputError(clip.origin + ":" + std::to_string(line) + ": lacks the " + SegmentLabel(s) +
                           " segment (dialect " + dialect.name + " expects a joint '" + dialect.joints[s] + "'" +
                           under + ")");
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
        throw MotionInputError(clip.origin + ":" + std::to_string(clip.joints[index[base + k]].line) + ": joint '" +
                               dialect.joints[base + k] + "' (" +
                               SegmentLabel(base + k) + ") is not a descendant of '" +
                               dialect.joints[base + k - 1] + "' (" + SegmentLabel(base + k - 1) + ")");
      }
    }
  }
  return index;
}

SkeletonDialect LoadDialectFile(const std::string& path) {
  const YAML::Node root = LoadDialectYaml(path);
  if (!root.IsMap())
    throw MotionInputError(path + ": a dialect file must be a mapping with 'segments' (and optional 'axes')");
  SkeletonDialect d = CmuDialect();
  d.name = path;
  for (const auto& entry : root) {
    const std::string key = ScalarKey(entry.first, path, "");
    if (key != "segments" && key != "axes") {
      throw MotionInputError(LineOf(path, entry.first) + ": unknown key '" + key + "' (expected segments, axes)");
    }
  }
  const YAML::Node segments = root["segments"];
  if (!segments || !segments.IsMap()) throw MotionInputError(path + ": missing 'segments' mapping");
  std::set<std::string> seen;
  for (const auto& entry : segments) {
    const std::string key = ScalarKey(entry.first, path, "segments.");
    int s = 0;
    while (s < kNumSegments && key != kSegmentNames[s]) ++s;
    if (s == kNumSegments) {
      throw MotionInputError(
          LineOf(path, entry.first) + ": segments." + key +
          " is not a segment (expected pelvis, chest, head, right_upper_arm, right_forearm, "
          "right_hand, left_upper_arm, left_forearm, left_hand)");
    }
    if (!entry.second.IsScalar() || entry.second.Scalar().empty()) {
      throw MotionInputError(LineOf(path, entry.second) + ": segments." + key + " must be a joint name");
    }
    d.joints[s] = entry.second.Scalar();
    seen.insert(key);
  }
  for (int s = 0; s < kNumSegments; ++s) {
    if (!seen.count(kSegmentNames[s]))
      throw MotionInputError(path + ": segments." + kSegmentNames[s] +
                             " is missing (every segment is required)");
  }
  if (const YAML::Node axes = root["axes"]) {
    if (!axes.IsMap())
      throw MotionInputError(LineOf(path, axes) + ": 'axes' must be a mapping of pelvis/chest/head to {up, left}");
    for (const auto& entry : axes) {
      const std::string key = ScalarKey(entry.first, path, "axes.");
      int s = 0;
      while (s < kNumTrunkSegments && key != kSegmentNames[s]) ++s;
      if (s == kNumTrunkSegments)
        throw MotionInputError(LineOf(path, entry.first) + ": axes." + key +
                               " is not a trunk segment (expected pelvis, chest, head)");
      if (!entry.second.IsMap())
        throw MotionInputError(LineOf(path, entry.second) + ": axes." + key +
                               " must be a mapping {up: AXIS, left: AXIS}");
      for (const auto& axis : entry.second) {
        const std::string which = ScalarKey(axis.first, path, "axes." + key + ".");
        const std::string where = LineOf(path, axis.first) + ": axes." + key + "." + which;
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
