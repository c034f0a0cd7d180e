// WithServoTorqueCaps: the fit's torque limits tightened to what HRP-2's PD
// servo can deliver before its own stop rule trips.
#pragma once

#include "fit/fit_options.h"
#include "robot/robot_model.h"
#include "sim/replay.h"

namespace odori {

// A PD servo produces a torque tau only with a tracking error of about
// tau / kp, and the replay stops past the joint's threshold. With
// fit.limits.torque.servo_error_fraction f set (and a torque limit on), each
// model joint's torque limit is capped at f x kp x StopThreshold(joint,
// replay); joints without a servo (kp = 0) get no cap. Otherwise `fit` is
// returned unchanged.
FitOptions WithServoTorqueCaps(const FitOptions& fit, const RobotModel& robot, const ReplayOptions& replay);

}  // namespace odori
