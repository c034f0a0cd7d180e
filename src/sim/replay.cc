#include "sim/replay.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>

#include "sim/contact_monitor.h"
#include "sim/servo.h"
#include "sim/stop_rule.h"

namespace odori {

namespace {

// physics_dt_s must fit a whole number of times into the control period
constexpr double kStepRatioTolerance = 1e-6;

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// One model joint as the replay drives it.
struct DrivenJoint {
  const JointInfo* info = nullptr;
  int column = -1;       // column of the trajectory, -1 when held at 0
  bool servoed = false;  // kp > 0 and an actuator
  ServoGains gains;
  double gear = 1.0;       // actuator gear (joint torque = gear * ctrl)
  double damping = 0.0;    // the copy's dof_damping, cancelled in the command
  double threshold = 0.0;  // stop threshold [rad]
};

std::string Describe(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void ValidateTrajectory(const RobotModel& robot, const JointTrajectory& trajectory) {
  // shape, rate, names and values of the reference
  if (trajectory.num_samples() < 1)
    throw std::invalid_argument("replay: the commanded trajectory has no samples (need >= 1)");
  if (!(trajectory.rate_hz > 0.0) || !std::isfinite(trajectory.rate_hz))
    throw std::invalid_argument("replay: commanded rate_hz = " + Describe(trajectory.rate_hz) +
                                " must be a finite number > 0");
  if (static_cast<int>(trajectory.joint_names.size()) != trajectory.num_joints())
    throw std::invalid_argument("replay: the commanded trajectory has " +
                                std::to_string(trajectory.joint_names.size()) + " joint names but " +
                                std::to_string(trajectory.num_joints()) + " columns");
  std::set<std::string> names;
  for (const std::string& name : trajectory.joint_names) {
    if (robot.JointIndex(name) < 0)
      throw std::invalid_argument("replay: commanded joint '" + name + "' is not a joint of the model " +
                                  robot.path());
    if (!names.insert(name).second)
      throw std::invalid_argument("replay: commanded joint '" + name + "' appears twice");
  }
  for (int c = 0; c < trajectory.num_joints(); ++c)
    for (int r = 0; r < trajectory.num_samples(); ++r)
      if (!std::isfinite(trajectory.angles(r, c)))
        throw std::invalid_argument("replay: commanded " + trajectory.joint_names[c] + " at sample " +
                                    std::to_string(r) + " is " + Describe(trajectory.angles(r, c)) +
                                    " (angles must be finite)");
}

int StepsPerControlPeriod(double rate_hz, double physics_dt_s) {
  if (!(physics_dt_s > 0.0) || !std::isfinite(physics_dt_s))
    throw std::invalid_argument("replay.physics_dt_s = " + Describe(physics_dt_s) +
                                " must be a finite number > 0");
  const double period = 1.0 / rate_hz;
  const double ratio = period / physics_dt_s;
  const long steps = std::lround(ratio);
  if (steps < 1 || std::abs(ratio - steps) > kStepRatioTolerance * ratio)
    throw std::invalid_argument("replay.physics_dt_s = " + Describe(physics_dt_s) +
                                " must divide the control period " + Describe(period) +
                                " s (1 / rate_hz) into a whole number of steps");
  return static_cast<int>(steps);
}

// The replay's own model: physics step, contacts, servo actuators as motors.
std::unique_ptr<mjModel, ModelDeleter> MakeSimModel(const RobotModel& robot, const ReplayOptions& options) {
  std::unique_ptr<mjModel, ModelDeleter> m(mj_copyModel(nullptr, robot.model()));
  if (!m) throw std::runtime_error("replay: mj_copyModel failed for " + robot.path());
  m->opt.timestep = options.physics_dt_s;
  if (!options.self_collision) m->opt.disableflags |= mjDSBL_CONTACT;

  // every actuator becomes a plain torque motor; the servo law is ours
  for (int a = 0; a < m->nu; ++a) {
    m->actuator_dyntype[a] = mjDYN_NONE;
    m->actuator_gaintype[a] = mjGAIN_FIXED;
    m->actuator_biastype[a] = mjBIAS_NONE;
    std::fill(m->actuator_gainprm + a * mjNGAIN, m->actuator_gainprm + (a + 1) * mjNGAIN, 0.0);
    std::fill(m->actuator_biasprm + a * mjNBIAS, m->actuator_biasprm + (a + 1) * mjNBIAS, 0.0);
    m->actuator_gainprm[a * mjNGAIN] = 1.0;
    m->actuator_ctrllimited[a] = 0;
    m->actuator_forcelimited[a] = 0;  // the envelope is applied in the command
  }
  return m;
}

// The first MuJoCo warning raised, or a non-finite state; empty when healthy.
std::string SimulatorFailure(const mjModel* m, const mjData* d) {
  for (int w = 0; w < mjNWARNING; ++w) {
    if (w == mjWARN_VGEOMFULL) continue;  // visualization only
    if (d->warning[w].number > 0)
      return std::string("MuJoCo warning: ") + mju_warningText(w, d->warning[w].lastinfo);
  }
  for (int i = 0; i < m->nq; ++i)
    if (!std::isfinite(d->qpos[i])) return "non-finite state: qpos[" + std::to_string(i) + "]";
  for (int i = 0; i < m->nv; ++i)
    if (!std::isfinite(d->qvel[i])) return "non-finite state: qvel[" + std::to_string(i) + "]";
  return "";
}

}  // namespace

ReplayResult Replay(const RobotModel& robot, const JointTrajectory& commanded, const ReplayOptions& options) {
  ValidateTrajectory(robot, commanded);
  const int steps_per_period = StepsPerControlPeriod(commanded.rate_hz, options.physics_dt_s);
  const int num_samples = commanded.num_samples();
  const int num_columns = commanded.num_joints();
  const double rate = commanded.rate_hz;
  const mjModel* source = robot.model();

  // the model's joints, their servo and their stop threshold
  std::vector<DrivenJoint> driven;
  for (const JointInfo& info : robot.joints()) {
    DrivenJoint joint;
    joint.info = &info;
    joint.column = commanded.JointIndex(info.name);
    joint.servoed = info.kp > 0.0 && info.actuator_id >= 0;
    joint.gains = ServoGains{info.kp, info.kd, info.effort_limit, info.velocity_limit};
    if (info.actuator_id >= 0) joint.gear = source->actuator_gear[info.actuator_id * 6];
    joint.damping = source->dof_damping[info.dof_adr];
    joint.threshold = StopThreshold(info, options);
    if (joint.servoed && !(joint.gear != 0.0))
      throw std::invalid_argument("replay: actuator of " + info.name + " in " + robot.path() +
                                  " has gear 0 (must be nonzero)");
    driven.push_back(joint);
  }
  std::unique_ptr<mjModel, ModelDeleter> model = MakeSimModel(robot, options);
  mjModel* m = model.get();
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(m));
  if (!data) throw std::runtime_error("replay: mj_makeData failed for " + robot.path());
  mjData* d = data.get();

  // per-column bookkeeping for the result (the reference's joints, in order)
  std::vector<int> column_joint(num_columns, -1);  // column -> index into driven
  for (int j = 0; j < static_cast<int>(driven.size()); ++j)
    if (driven[j].column >= 0) column_joint[driven[j].column] = j;
  std::vector<std::string> model_names;
  std::vector<bool> monitored;
  Eigen::VectorXd thresholds(driven.size());
  for (int j = 0; j < static_cast<int>(driven.size()); ++j) {
    model_names.push_back(driven[j].info->name);
    monitored.push_back(driven[j].servoed);
    thresholds[j] = driven[j].threshold;
  }
  auto reference = [&](int sample, int j) {
    const int c = driven[j].column;
    return c >= 0 ? commanded.angles(sample, c) : 0.0;
  };

  ReplayResult result;
  result.joint_names = commanded.joint_names;
  result.time_s.resize(num_samples);
  result.commanded.resize(num_samples, num_columns);
  result.actual.resize(num_samples, num_columns);
  result.torque.resize(num_samples, num_columns);
  Eigen::VectorXd step_torque = Eigen::VectorXd::Zero(driven.size());
  Eigen::VectorXd peak_torque = Eigen::VectorXd::Zero(driven.size());
  Eigen::VectorXd command_now(driven.size()), actual_now(driven.size());

  // initial state: the first sample at rest
  mj_resetData(m, d);
  for (int j = 0; j < static_cast<int>(driven.size()); ++j)
    d->qpos[driven[j].info->qpos_adr] = reference(0, j);
  mj_forward(m, d);

  // servo torques for one physics step of period k at fraction s of the period
  auto apply_servo = [&](int k, double s) {
    const int next = std::min(k + 1, num_samples - 1);
    for (int j = 0; j < static_cast<int>(driven.size()); ++j) {
      const DrivenJoint& joint = driven[j];
      if (joint.info->actuator_id < 0) continue;
      if (!joint.servoed) {
        d->ctrl[joint.info->actuator_id] = 0.0;
        step_torque[j] = 0.0;
        continue;
      }
      double q_ref = reference(k, j);
      double qd_ref = 0.0;
      if (options.interpolation == CommandInterpolation::kLinear) {
        q_ref += s * (reference(next, j) - reference(k, j));
        qd_ref = (reference(next, j) - reference(k, j)) * rate;
      } else if (k > 0) {
        qd_ref = (reference(k, j) - reference(k - 1, j)) * rate;
      }
      if (!options.velocity_feedforward) qd_ref = 0.0;
      const double q = d->qpos[joint.info->qpos_adr];
      const double qd = d->qvel[joint.info->dof_adr];
      const double tau = ServoTorque(joint.gains, q_ref, qd_ref, q, qd);
      // the model's damping is integrated implicitly: command it back in
      d->ctrl[joint.info->actuator_id] = (tau + joint.damping * qd) / joint.gear;
      step_torque[j] = tau;
      peak_torque[j] = std::max(peak_torque[j], std::abs(tau));
    }
  };

  // one row of the result at control sample k
  int rows = 0;
  auto record = [&](int k) {
    result.time_s[k] = commanded.time(k);
    for (int j = 0; j < static_cast<int>(driven.size()); ++j) {
      command_now[j] = reference(k, j);
      actual_now[j] = d->qpos[driven[j].info->qpos_adr];
    }
    for (int c = 0; c < num_columns; ++c) {
      const int j = column_joint[c];
      result.commanded(k, c) = command_now[j];
      result.actual(k, c) = actual_now[j];
      result.torque(k, c) = step_torque[j];
    }
    rows = k + 1;
    return CheckStop(commanded.time(k), model_names, command_now, actual_now, thresholds, monitored);
  };

  // a link touching another link stops the replay at the touching state
  ContactMonitor contacts;
  auto contact_stop = [&](int fresh) -> std::optional<StopEvent> {
    if (fresh == 0 || !options.self_contact_stops) return std::nullopt;
    return SelfContactStop(contacts.events()[contacts.events().size() - fresh]);
  };
  const int touching_at_start = contacts.Scan(m, d, commanded.t0_s);
  apply_servo(0, 0.0);
  std::optional<StopEvent> stop = record(0);
  if (!stop.has_value()) stop = contact_stop(touching_at_start);

  // control periods k -> k+1, each a whole number of physics steps
  for (int k = 0; k + 1 < num_samples && !stop.has_value(); ++k) {
    for (int step = 0; step < steps_per_period; ++step) {
      const double step_start = commanded.t0_s + result.physics_steps * options.physics_dt_s;
      apply_servo(k, static_cast<double>(step) / steps_per_period);
      mj_step(m, d);
      ++result.physics_steps;
      const std::string failure = SimulatorFailure(m, d);
      if (!failure.empty()) {
        // the time of the state MuJoCo rejected (it resets mjData on bad qacc)
        stop = StopEvent{step_start, "", 0.0, 0.0, failure};
        break;
      }
      // mj_step detected contacts on the state at step_start
      stop = contact_stop(contacts.Scan(m, d, step_start));
      if (stop.has_value()) break;
    }
    if (stop.has_value()) break;
    stop = record(k + 1);
  }
  // the final state has not been through collision detection yet
  if (!stop.has_value() && num_samples > 1) {
    mj_forward(m, d);
    stop = contact_stop(contacts.Scan(m, d, commanded.time(num_samples - 1)));
  }

  // trim to the rows replayed and summarize per joint
  result.time_s.conservativeResize(rows);
  result.commanded.conservativeResize(rows, num_columns);
  result.actual.conservativeResize(rows, num_columns);
  result.torque.conservativeResize(rows, num_columns);
  for (int c = 0; c < num_columns; ++c) {
    const DrivenJoint& joint = driven[column_joint[c]];
    JointReplayStats stats;
    stats.joint = joint.info->name;
    stats.max_tracking_error_rad =
        rows > 0 ? (result.commanded.col(c) - result.actual.col(c)).cwiseAbs().maxCoeff() : 0.0;
    stats.threshold_rad = joint.threshold;
    stats.error_ratio = stats.max_tracking_error_rad / joint.threshold;
    stats.peak_torque = peak_torque[column_joint[c]];
    stats.effort_limit = joint.info->effort_limit;
    stats.torque_ratio = stats.peak_torque / joint.info->effort_limit;
    stats.monitored = joint.servoed;
    result.joints.push_back(stats);
  }
  result.contacts = contacts.events();
  result.stop = stop;
  result.completed = !stop.has_value();
  result.simulated_s = result.physics_steps * options.physics_dt_s;
  return result;
}

}  // namespace odori
