// The CSV files of a results directory (DESIGN.md §3), all 200 Hz, one row
// per control sample, header row first, shortest round-trip numbers:
//   reference_raw.csv / reference.csv: time_s, <joint>... [s, rad]
//   dynamics.csv: time_s, then per joint <joint>_vel, <joint>_acc, <joint>_tau
//     (the optimized reference: q̇ [rad/s], q̈ [rad/s^2] from the spline and
//     τ = mj_inverse [N m], all joints coupled) and <joint>_vel_raw,
//     <joint>_acc_raw, <joint>_tau_raw (the raw retargeted motion, central
//     differences), for the plots
//   replay.csv: time_s, then per joint <joint>_cmd, <joint>_act [rad] and
//     <joint>_tau [N m] (servo motor torque), up to the stop
#pragma once

#include <string>
#include <vector>

#include "experiment/csv_table.h"
#include "motion/joint_trajectory.h"
#include "robot/inverse_dynamics.h"
#include "sim/replay.h"
#include "spline/cubic_spline.h"

namespace odori {

// `spline` sampled at the times of `like` (its t0, rate and sample count),
// columns = spline joints.
JointTrajectory SampleSpline(const CubicSpline& spline, const JointTrajectory& like);

CsvTable TrajectoryTable(const JointTrajectory& trajectory);
JointTrajectory TrajectoryFromTable(const CsvTable& table, const std::string& origin);

// The dynamics table described above. `dynamics` has the model's joints in
// `model_joints` order; joints of the trajectories missing from it get τ = 0.
CsvTable DynamicsTable(const CubicSpline& spline, const JointTrajectory& raw, const std::vector<std::string>& model_joints,
                       InverseDynamics& dynamics);

CsvTable ReplayTable(const ReplayResult& replay);

// What `odori render` needs back from replay.csv.
struct ReplayTrack {
  std::vector<std::string> joint_names;
  Eigen::VectorXd time_s;
  Eigen::MatrixXd commanded, actual, torque;
};
// @throws CsvError naming the file when a joint's columns are incomplete.
ReplayTrack ReadReplayCsv(const std::string& path);

}  // namespace odori
