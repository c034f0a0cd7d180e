// Small inline MJCF models and helpers for the sim/ tests.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <string>
#include <vector>

#include "motion/joint_trajectory.h"

namespace odori::testing {

// A two-link planar arm (SHOULDER, ELBOW pitch about y) hanging from a fixed
// base, with the project's conventions: joint user = "velocity_limit
// effort_limit", damping = servo D gain, position actuators with forcerange.
// A fixed box body "chest" stands in front of the arm (x > 0) so that pitching
// the shoulder forward (negative angle) drives the arm into it.
struct ArmSpec {
  double gravity_z = -9.81;    // [m/s^2]
  double shoulder_kp = 800.0;  // [N m/rad]
  double elbow_kp = 500.0;
  double kd = 20.0;                // [N m s/rad], both joints
  double shoulder_velocity = 2.0;  // [rad/s]
  double elbow_velocity = 3.0;
  double shoulder_effort = 40.0;  // [N m]
  double elbow_effort = 20.0;
  bool chest = true;
};

inline std::string Num(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.17g", x);
  return buffer;
}

inline std::string TwoLinkArmXml(const ArmSpec& spec) {
  std::string xml = R"(<mujoco model="two_link_arm">
  <compiler angle="radian" autolimits="false"/>
  <option timestep="0.001" gravity="0 0 )" +
                    Num(spec.gravity_z) + R"("/>
  <size nuser_jnt="2"/>
  <default>
    <joint limited="true" armature="0.01" damping=")" +
                    Num(spec.kd) + R"("/>
    <position ctrllimited="false" forcelimited="true"/>
  </default>
  <worldbody>
    <body name="base" pos="0 0 1">
      <geom name="base" type="sphere" size="0.03" mass="1"/>
      <body name="upper">
        <joint name="SHOULDER" axis="0 1 0" range="-2 2" user=")" +
                    Num(spec.shoulder_velocity) + " " + Num(spec.shoulder_effort) + R"("/>
        <geom type="capsule" fromto="0 0 -0.08 0 0 -0.3" size="0.04" mass="1"/>
        <body name="lower" pos="0 0 -0.3">
          <joint name="ELBOW" axis="0 1 0" range="-2.5 0.2" user=")" +
                    Num(spec.elbow_velocity) + " " + Num(spec.elbow_effort) + R"("/>
          <geom type="capsule" fromto="0 0 -0.05 0 0 -0.25" size="0.035" mass="0.6"/>
        </body>
      </body>
    </body>)";
  if (spec.chest)
    xml += R"(
    <body name="chest" pos="0.35 0 0.75">
      <geom name="chest" type="box" size="0.1 0.2 0.15" mass="5"/>
    </body>)";
  xml += R"(
  </worldbody>
  <actuator>
    <position name="SHOULDER" joint="SHOULDER" kp=")" +
         Num(spec.shoulder_kp) + R"(" forcerange=")" + Num(-spec.shoulder_effort) + " " +
         Num(spec.shoulder_effort) + R"("/>
    <position name="ELBOW" joint="ELBOW" kp=")" +
         Num(spec.elbow_kp) + R"(" forcerange=")" + Num(-spec.elbow_effort) + " " + Num(spec.elbow_effort) +
         R"("/>
  </actuator>
</mujoco>)";
  return xml;
}

// A trajectory with `names` columns, num_samples rows at 200 Hz, filled by
// f(time_s, column).
template <typename F>
JointTrajectory MakeTrajectory(const std::vector<std::string>& names, int num_samples, F f) {
  JointTrajectory trajectory;
  trajectory.joint_names = names;
  trajectory.angles.resize(num_samples, static_cast<int>(names.size()));
  for (int r = 0; r < num_samples; ++r)
    for (int c = 0; c < static_cast<int>(names.size()); ++c)
      trajectory.angles(r, c) = f(trajectory.time(r), c);
  return trajectory;
}

// A smooth rest-to-rest move from a to b over [t_start, t_start + duration]:
// a + (b - a) (1 - cos(pi s)) / 2, peak speed |b - a| pi / (2 duration).
inline double CosineMove(double t, double a, double b, double t_start, double duration) {
  const double s = std::clamp((t - t_start) / duration, 0.0, 1.0);
  return a + (b - a) * 0.5 * (1.0 - std::cos(M_PI * s));
}

// Turns MuJoCo warnings printed through mju_warning into test failures
// (unless a test declares them expected) and keeps MuJoCo from writing
// MUJOCO_LOG.TXT into the working directory.
class MujocoWarningTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Warnings().clear();
    previous_ = mju_user_warning;
    mju_user_warning = [](const char* message) { Warnings().push_back(message); };
  }
  void TearDown() override {
    mju_user_warning = previous_;
    if (!expect_warnings_)
      for (const std::string& warning : Warnings()) ADD_FAILURE() << "MuJoCo warning: " << warning;
  }
  static std::vector<std::string>& Warnings() {
    static std::vector<std::string> warnings;
    return warnings;
  }
  bool expect_warnings_ = false;

 private:
  void (*previous_)(const char*) = nullptr;
};

}  // namespace odori::testing
