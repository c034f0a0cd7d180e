#include "experiment/result_files.h"

#include <algorithm>

namespace odori {
namespace {

// Central differences of the columns of `x` sampled every dt (one-sided at
// the ends), the derivative estimate used for the raw motion's plots.
Eigen::MatrixXd Differentiate(const Eigen::MatrixXd& x, double dt) {
  const Eigen::Index n = x.rows();
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, x.cols());
  if (n < 2) return d;
  d.row(0) = (x.row(1) - x.row(0)) / dt;
  d.row(n - 1) = (x.row(n - 1) - x.row(n - 2)) / dt;
  for (Eigen::Index i = 1; i + 1 < n; ++i) d.row(i) = (x.row(i + 1) - x.row(i - 1)) / (2.0 * dt);
  return d;
}

// τ at each sample for (q, q̇, q̈) given per trajectory column; columns are
// mapped into the model's joint order by name.
Eigen::MatrixXd Torques(const std::vector<std::string>& names, const Eigen::MatrixXd& q, const Eigen::MatrixXd& qd,
                        const Eigen::MatrixXd& qdd, const std::vector<std::string>& model_joints,
                        InverseDynamics& dynamics) {
  const int m = static_cast<int>(model_joints.size());
  std::vector<int> to_model(names.size(), -1);
  for (size_t j = 0; j < names.size(); ++j) {
    const auto it = std::find(model_joints.begin(), model_joints.end(), names[j]);
    if (it != model_joints.end()) to_model[j] = static_cast<int>(it - model_joints.begin());
  }
  Eigen::MatrixXd tau = Eigen::MatrixXd::Zero(q.rows(), q.cols());
  Eigen::VectorXd mq(m), mqd(m), mqdd(m);
  for (Eigen::Index i = 0; i < q.rows(); ++i) {
    mq.setZero();
    mqd.setZero();
    mqdd.setZero();
    for (size_t j = 0; j < names.size(); ++j) {
      if (to_model[j] < 0) continue;
      mq[to_model[j]] = q(i, j);
      mqd[to_model[j]] = qd(i, j);
      mqdd[to_model[j]] = qdd(i, j);
    }
    const Eigen::VectorXd t = dynamics.Compute(mq, mqd, mqdd);
    for (size_t j = 0; j < names.size(); ++j)
      if (to_model[j] >= 0) tau(i, j) = t[to_model[j]];
  }
  return tau;
}

}  // namespace

JointTrajectory SampleSpline(const CubicSpline& spline, const JointTrajectory& like) {
  JointTrajectory out;
  out.t0_s = like.t0_s;
  out.rate_hz = like.rate_hz;
  out.joint_names = spline.joint_names();
  out.angles.resize(like.num_samples(), spline.num_joints());
  for (int i = 0; i < like.num_samples(); ++i)
    for (int j = 0; j < spline.num_joints(); ++j) out.angles(i, j) = spline.Value(j, like.time(i));
  return out;
}

CsvTable TrajectoryTable(const JointTrajectory& trajectory) {
  CsvTable table;
  table.columns.push_back("time_s");
  for (const std::string& name : trajectory.joint_names) table.columns.push_back(name);
  table.values.resize(trajectory.num_samples(), trajectory.num_joints() + 1);
  for (int i = 0; i < trajectory.num_samples(); ++i) {
    table.values(i, 0) = trajectory.time(i);
    table.values.row(i).tail(trajectory.num_joints()) = trajectory.angles.row(i);
  }
  return table;
}

JointTrajectory TrajectoryFromTable(const CsvTable& table, const std::string& origin) {
  if (table.columns.empty() || table.columns[0] != "time_s") throw CsvError(origin + ": first column must be time_s");
  JointTrajectory t;
  t.joint_names.assign(table.columns.begin() + 1, table.columns.end());
  t.angles = table.values.rightCols(table.values.cols() - 1);
  if (table.values.rows() > 0) t.t0_s = table.values(0, 0);
  if (table.values.rows() > 1) t.rate_hz = 1.0 / (table.values(1, 0) - table.values(0, 0));
  return t;
}

CsvTable DynamicsTable(const CubicSpline& spline, const JointTrajectory& raw, const std::vector<std::string>& model_joints,
                       InverseDynamics& dynamics) {
  const int n = raw.num_samples();
  const int joints = spline.num_joints();
  // optimized: exact derivatives of the spline at the raw sample times
  Eigen::MatrixXd q(n, joints), qd(n, joints), qdd(n, joints);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < joints; ++j) {
      q(i, j) = spline.Value(j, raw.time(i));
      qd(i, j) = spline.Velocity(j, raw.time(i));
      qdd(i, j) = spline.Acceleration(j, raw.time(i));
    }
  }
  const Eigen::MatrixXd tau = Torques(spline.joint_names(), q, qd, qdd, model_joints, dynamics);
  // raw: central differences, columns reordered to the spline's joints
  Eigen::MatrixXd rq = Eigen::MatrixXd::Zero(n, joints);
  for (int j = 0; j < joints; ++j) {
    const int c = raw.JointIndex(spline.joint_names()[j]);
    if (c >= 0) rq.col(j) = raw.angles.col(c);
  }
  const Eigen::MatrixXd rqd = Differentiate(rq, raw.dt());
  const Eigen::MatrixXd rqdd = Differentiate(rqd, raw.dt());
  const Eigen::MatrixXd rtau = Torques(spline.joint_names(), rq, rqd, rqdd, model_joints, dynamics);

  CsvTable table;
  table.columns.push_back("time_s");
  for (const std::string& name : spline.joint_names())
    for (const char* suffix : {"_vel", "_acc", "_tau", "_vel_raw", "_acc_raw", "_tau_raw"})
      table.columns.push_back(name + suffix);
  table.values.resize(n, 1 + 6 * joints);
  for (int i = 0; i < n; ++i) {
    table.values(i, 0) = raw.time(i);
    for (int j = 0; j < joints; ++j) {
      const int c = 1 + 6 * j;
      table.values(i, c) = qd(i, j);
      table.values(i, c + 1) = qdd(i, j);
      table.values(i, c + 2) = tau(i, j);
      table.values(i, c + 3) = rqd(i, j);
      table.values(i, c + 4) = rqdd(i, j);
      table.values(i, c + 5) = rtau(i, j);
    }
  }
  return table;
}

CsvTable ReplayTable(const ReplayResult& replay) {
  CsvTable table;
  table.columns.push_back("time_s");
  for (const std::string& name : replay.joint_names)
    for (const char* suffix : {"_cmd", "_act", "_tau"}) table.columns.push_back(name + suffix);
  const Eigen::Index n = replay.time_s.size();
  const int joints = static_cast<int>(replay.joint_names.size());
  table.values.resize(n, 1 + 3 * joints);
  for (Eigen::Index i = 0; i < n; ++i) {
    table.values(i, 0) = replay.time_s[i];
    for (int j = 0; j < joints; ++j) {
      table.values(i, 1 + 3 * j) = replay.commanded(i, j);
      table.values(i, 2 + 3 * j) = replay.actual(i, j);
      table.values(i, 3 + 3 * j) = replay.torque(i, j);
    }
  }
  return table;
}

ReplayTrack ReadReplayCsv(const std::string& path) {
  const CsvTable table = ReadCsv(path);
  if (table.columns.empty() || table.columns[0] != "time_s") throw CsvError(path + ":1: first column must be time_s");
  ReplayTrack track;
  for (size_t c = 1; c < table.columns.size(); ++c) {
    const std::string& col = table.columns[c];
    if (col.size() > 4 && col.compare(col.size() - 4, 4, "_cmd") == 0) track.joint_names.push_back(col.substr(0, col.size() - 4));
  }
  if (track.joint_names.empty()) throw CsvError(path + ":1: no <joint>_cmd columns");
  const Eigen::Index n = table.values.rows();
  const int joints = static_cast<int>(track.joint_names.size());
  track.time_s = table.values.col(0);
  track.commanded.resize(n, joints);
  track.actual.resize(n, joints);
  track.torque.resize(n, joints);
  for (int j = 0; j < joints; ++j) {
    const std::string& name = track.joint_names[j];
    const int cmd = table.Column(name + "_cmd"), act = table.Column(name + "_act"), tau = table.Column(name + "_tau");
    if (act < 0 || tau < 0) throw CsvError(path + ":1: joint " + name + " lacks its _act or _tau column");
    track.commanded.col(j) = table.values.col(cmd);
    track.actual.col(j) = table.values.col(act);
    track.torque.col(j) = table.values.col(tau);
  }
  return track;
}

}  // namespace odori
