// JointOrder: the whole-body joint order of a robot's own software (its
// model's joint list) and the pose of every joint odori does not move, read
// strictly from a small YAML (models/hrp2_joint_order.yaml for HRP-2), and
// odori's spline sampled into that order (the export's rows).
#pragma once

#include <string>
#include <vector>

#include "experiment/hrpsys_pattern.h"
#include "spline/cubic_spline.h"

namespace odori {

// One joint of the whole-body order.
struct JointPose {
  std::string name;       // e.g. "RLEG_JOINT2"
  double pose_rad = 0.0;  // held when the spline does not move the joint [rad]
  int line = 0;           // line in the YAML (messages)
};

// The whole-body joint order of models/hrp2_joint_order.yaml:
//   robot: text
//   num_joints: N        (the robot model's joint count, = length of joints)
//   joints: [{name: RLEG_JOINT0, pose_rad: 0.0}, ...]
struct JointOrder {
  std::string origin;  // the file as named
  std::string robot;   // robot
  std::vector<JointPose> joints;
  // Index of `name` in joints, or -1.
  int Index(const std::string& name) const;
};

// <source root>/models/hrp2_joint_order.yaml.
std::string DefaultJointOrderPath();

// Strict: every key above required, no other key, names [A-Za-z0-9_]+ and
// unique, poses finite numbers, num_joints == joints' length.
// @throws ConfigError "<origin>:<line>: <key> ... <rule>".
JointOrder ParseJointOrder(const std::string& yaml_text, const std::string& origin);
JointOrder LoadJointOrder(const std::string& path);

// The whole-body samples at `times`: a joint of `spline` takes the spline's
// value, any other joint of `order` its pose. `spline_origin` names the
// spline in messages. @throws ConfigError naming a spline joint that `order`
// lacks.
WholeBodySamples SampleWholeBody(const CubicSpline& spline, const std::string& spline_origin, const JointOrder& order,
                                 const std::vector<double>& times);

}  // namespace odori
