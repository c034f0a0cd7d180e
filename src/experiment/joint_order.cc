#include "experiment/joint_order.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <regex>

#include "experiment/config.h"
#include "experiment/yaml_text.h"

namespace odori {
namespace {

namespace fs = std::filesystem;

// The keys of `map` (checked scalar, unique, known), in file order.
void CheckKeys(const YAML::Node& map, const std::string& origin, const std::string& where,
               const std::vector<std::string>& known) {
  std::string known_text;
  for (const std::string& k : known) known_text += (known_text.empty() ? "" : ", ") + k;
  std::map<std::string, int> seen;  // key -> line
  for (const auto& item : map) {
    const YAML::Node key = item.first;
    if (!key.IsScalar()) throw ConfigError(YamlWhere(origin, key) + ": " + where + ": keys must be names (known: " + known_text + ")");
    const std::string name = key.Scalar();
    const std::string path = where.empty() ? name : where + "." + name;
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw ConfigError(YamlWhere(origin, key) + ": " + path + " is an unknown key (known: " + known_text + ")");
    const int line = key.Mark().line + 1;
    if (!seen.emplace(name, line).second)
      throw ConfigError(YamlWhere(origin, key) + ": " + path + " appears twice (first on line " + std::to_string(seen[name]) +
                        ")");
  }
  for (const std::string& k : known)
    if (!map[k].IsDefined())
      throw ConfigError(YamlWhere(origin, map) + ": " + (where.empty() ? k : where + "." + k) + " is missing (keys: " +
                        known_text + ")");
}

double ReadNumber(const YAML::Node& node, const std::string& origin, const std::string& path, const std::string& unit) {
  double value = 0.0;
  bool ok = node.IsScalar() && node.Tag() != "!";  // a quoted scalar is text
  if (ok) {
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok || !std::isfinite(value))
    throw ConfigError(YamlWhere(origin, node) + ": " + path + " = " + YamlFlowText(node) + " must be a finite number " + unit);
  return value;
}

}  // namespace

int JointOrder::Index(const std::string& name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string DefaultJointOrderPath() { return (fs::path(SourceRoot()) / "models" / "hrp2_joint_order.yaml").string(); }

JointOrder ParseJointOrder(const std::string& yaml_text, const std::string& origin) {
  // the file: a YAML map with exactly robot, num_joints, joints
  const YAML::Node root = ParseYamlText(yaml_text, origin);
  if (!root.IsMap()) throw ConfigError(origin + ": must be a YAML map with the keys robot, num_joints, joints");
  CheckKeys(root, origin, "", {"robot", "num_joints", "joints"});
  JointOrder order;
  order.origin = origin;
  if (!root["robot"].IsScalar()) throw ConfigError(YamlWhere(origin, root["robot"]) + ": robot = " + YamlFlowText(root["robot"]) + " must be text");
  order.robot = root["robot"].Scalar();
  const double count = ReadNumber(root["num_joints"], origin, "num_joints", "(the robot model's joint count)");
  if (count < 1 || count != std::floor(count))
    throw ConfigError(YamlWhere(origin, root["num_joints"]) + ": num_joints = " + YamlFlowText(root["num_joints"]) +
                      " must be a positive integer (the robot model's joint count)");

  // joints: [{name, pose_rad}], names unique
  const YAML::Node joints = root["joints"];
  if (!joints.IsSequence() || joints.size() == 0)
    throw ConfigError(YamlWhere(origin, joints) + ": joints must be a non-empty list of {name, pose_rad}");
  for (size_t i = 0; i < joints.size(); ++i) {
    const YAML::Node entry = joints[i];
    const std::string where = "joints[" + std::to_string(i) + "]";
    if (!entry.IsMap()) throw ConfigError(YamlWhere(origin, entry) + ": " + where + " = " + YamlFlowText(entry) + " must be {name, pose_rad}");
    CheckKeys(entry, origin, where, {"name", "pose_rad"});
    JointPose joint;
    joint.line = entry.Mark().line + 1;
    const YAML::Node name = entry["name"];
    if (!name.IsScalar() || !std::regex_match(name.Scalar(), std::regex("[A-Za-z0-9_]+")))
      throw ConfigError(YamlWhere(origin, name) + ": " + where + ".name = " + YamlFlowText(name) + " must be a joint name [A-Za-z0-9_]+");
    joint.name = name.Scalar();
    joint.pose_rad = ReadNumber(entry["pose_rad"], origin, where + ".pose_rad", "[rad]");
    const int earlier = order.Index(joint.name);
    if (earlier >= 0)
      throw ConfigError(YamlWhere(origin, name) + ": " + where + ".name = " + joint.name + " is listed twice (first on line " +
                        std::to_string(order.joints[static_cast<size_t>(earlier)].line) +
                        "); every joint appears once");
    order.joints.push_back(joint);
  }
  if (static_cast<double>(order.joints.size()) != count)
    throw ConfigError(YamlWhere(origin, root["num_joints"]) + ": num_joints = " + YamlFlowText(root["num_joints"]) + " but joints lists " +
                      std::to_string(order.joints.size()) +
                      " (a .pos line must hold exactly the robot model's joints; one is missing or extra)");
  return order;
}

JointOrder LoadJointOrder(const std::string& path) {
  return ParseJointOrder(ReadConfigText(path, "joint order"), path);
}

WholeBodySamples SampleWholeBody(const CubicSpline& spline, const std::string& spline_origin, const JointOrder& order,
                                 const std::vector<double>& times) {
  // every spline joint needs its column in the whole-body order
  for (const std::string& name : spline.joint_names())
    if (order.Index(name) < 0)
      throw ConfigError(order.origin + ": joint " + name + " of " + spline_origin +
                        " is not in the joint order (every joint the spline moves needs its column)");

  // spline joints from the spline, the others hold their pose
  WholeBodySamples samples;
  samples.time_s = times;
  samples.angles.resize(static_cast<Eigen::Index>(times.size()), static_cast<Eigen::Index>(order.joints.size()));
  for (size_t c = 0; c < order.joints.size(); ++c) {
    const JointPose& joint = order.joints[c];
    samples.joint_names.push_back(joint.name);
    const int j = spline.JointIndex(joint.name);
    for (size_t k = 0; k < times.size(); ++k)
      samples.angles(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(c)) =
          j >= 0 ? spline.Value(j, times[k]) : joint.pose_rad;
  }
  return samples;
}

}  // namespace odori
