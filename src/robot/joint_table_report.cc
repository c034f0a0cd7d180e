#include "robot/joint_table_report.h"

#include <iomanip>

#include <mujoco/mujoco.h>

namespace odori {

void PrintJointTable(const RobotModel& robot, std::ostream& out) {
  const std::ios_base::fmtflags flags = out.flags();
  const std::streamsize precision = out.precision();

  // header: file and counts
  out << "model: " << robot.path() << "\n";
  out << "joints: " << robot.num_joints() << " (timestep " << robot.model()->opt.timestep << " s)\n";
  out << std::left << std::setw(14) << "name" << std::right << std::setw(5) << "qpos" << std::setw(5)
      << "dof" << std::setw(11) << "lower" << std::setw(11) << "upper" << std::setw(11) << "vel_limit"
      << std::setw(11) << "effort" << std::setw(10) << "kp" << std::setw(8) << "kd" << std::setw(10)
      << "armature" << "\n";
  out << std::left << std::setw(14) << "" << std::right << std::setw(5) << "" << std::setw(5) << ""
      << std::setw(11) << "[rad]" << std::setw(11) << "[rad]" << std::setw(11) << "[rad/s]"
      << std::setw(11) << "[N m]" << std::setw(10) << "[N m/rad]" << std::setw(8) << "[N m s]"
      << std::setw(10) << "[kg m^2]" << "\n";

  // one row per joint
  for (const JointInfo& j : robot.joints()) {
    out << std::left << std::setw(14) << j.name << std::right << std::setw(5) << j.qpos_adr
        << std::setw(5) << j.dof_adr << std::fixed << std::setprecision(6) << std::setw(11)
        << j.range_lower << std::setw(11) << j.range_upper << std::setprecision(5) << std::setw(11)
        << j.velocity_limit << std::setprecision(2) << std::setw(11) << j.effort_limit
        << std::setprecision(0) << std::setw(10) << j.kp << std::setw(8) << j.kd
        << std::setprecision(6) << std::setw(10) << j.armature << "\n";
  }

  // moving mass: every body below the world that is not welded to it
  const mjModel* m = robot.model();
  double moving_mass = 0.0;
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_weldid[b] != 0) moving_mass += m->body_mass[b];
  }
  out << "moving mass: " << std::fixed << std::setprecision(4) << moving_mass << " kg\n";

  out.flags(flags);
  out.precision(precision);
}

}  // namespace odori
