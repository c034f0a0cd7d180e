// Shared helpers of the fit tests: the HRP-2 model and synthetic references.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "motion/joint_trajectory.h"
#include "robot/mujoco_inverse_dynamics.h"
#include "robot/robot_model.h"

namespace odori::fit_test {

inline const RobotModel& Hrp2() {
  static const RobotModel* robot = new RobotModel(RobotModel::Load(kDefaultModelPath));
  return *robot;
}

// Inverse dynamics of Hrp2(), one instance for the test program's one thread.
inline MujocoInverseDynamics& Hrp2Dynamics() {
  static MujocoInverseDynamics* dynamics = new MujocoInverseDynamics(Hrp2());
  return *dynamics;
}

// A reference of `names` sampled at 200 Hz for `duration_s`, joint j following
// f(j, t).
template <typename F>
JointTrajectory MakeReference(const std::vector<std::string>& names, double duration_s, F f) {
  JointTrajectory ref;
  ref.joint_names = names;
  const int n = static_cast<int>(std::lround(duration_s * ref.rate_hz)) + 1;
  ref.angles.resize(n, names.size());
  for (int i = 0; i < n; ++i)
    for (size_t j = 0; j < names.size(); ++j) ref.angles(i, j) = f(static_cast<int>(j), ref.time(i));
  return ref;
}

}  // namespace odori::fit_test
