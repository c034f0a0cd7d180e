// PrintJointTable: the joint table of a robot model as aligned text, one row
// per joint in model order, for `odori model-info MJCF`.
#pragma once

#include <ostream>

#include "robot/robot_model.h"

namespace odori {

// Writes a header line naming the model file and the joint count, then per
// joint: name, qpos/dof address, range [rad], velocity limit [rad/s], effort
// limit [N m], kp [N m/rad], kd [N m s/rad], armature [kg m^2]; then the total
// moving mass [kg]. Deterministic (fixed precision).
void PrintJointTable(const RobotModel& robot, std::ostream& out);

}  // namespace odori
