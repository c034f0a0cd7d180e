// Shared by the fit benchmarks: the HRP-2 model and the CMU salsa clips
// retargeted at 200 Hz with the lead-in trimmed, each read once.
#pragma once

#include <map>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "motion/retarget.h"
#include "robot/robot_model.h"

namespace odori::bench {

inline const RobotModel& Robot() {
  static const RobotModel* robot = new RobotModel(RobotModel::Load("models/hrp2_upper.xml"));
  return *robot;
}

// The clip at `path` retargeted at 200 Hz from `trim_start_s` (default
// 0.05 s: the CMU lead-in frames, mocap README); cached per path and trim.
inline const JointTrajectory& RetargetedClip(const std::string& path, double trim_start_s = 0.05) {
  static std::map<std::pair<std::string, double>, JointTrajectory> cache;
  const auto key = std::make_pair(path, trim_start_s);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  RetargetOptions options;
  options.trim_start_s = trim_start_s;
  return cache.emplace(key, RetargetFile(path, Robot(), options).trajectory).first->second;
}

// The clip at `path` (RetargetedClip), looped (whole repeats, then cut) to
// `duration_s` when > 0; cached per path and duration.
inline const JointTrajectory& LoopedClip(const std::string& path, double duration_s) {
  static std::map<std::pair<std::string, double>, JointTrajectory> cache;
  const auto key = std::make_pair(path, duration_s);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  JointTrajectory ref = RetargetedClip(path);
  if (duration_s > 0.0) {
    const int n = ref.num_samples();
    const int want = static_cast<int>(duration_s * ref.rate_hz) + 1;
    Eigen::MatrixXd looped(want, ref.num_joints());
    for (int i = 0; i < want; ++i) looped.row(i) = ref.angles.row(i % n);
    ref.angles = looped;
  }
  return cache.emplace(key, std::move(ref)).first->second;
}

}  // namespace odori::bench
