#include "experiment/servo_torque_caps.h"

#include <limits>

#include "sim/stop_rule.h"

namespace odori {

FitOptions WithServoTorqueCaps(const FitOptions& fit, const RobotModel& robot, const ReplayOptions& replay) {
  FitOptions capped = fit;
  if (!fit.limits.servo_error_fraction || !fit.limits.torque_scale) return capped;
  capped.limits.torque_cap_nm.assign(robot.num_joints(), std::numeric_limits<double>::infinity());
  for (int i = 0; i < robot.num_joints(); ++i) {
    const JointInfo& joint = robot.joints()[i];
    if (joint.kp <= 0.0) continue;
    // the static servo torque at the allowed share of the stop threshold
    capped.limits.torque_cap_nm[i] = *fit.limits.servo_error_fraction * joint.kp * StopThreshold(joint, replay);
  }
  return capped;
}

}  // namespace odori
