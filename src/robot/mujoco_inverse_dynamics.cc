#include "robot/mujoco_inverse_dynamics.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace odori {
namespace {

// A copy of the robot's model for free-space inverse dynamics: no constraint
// solver (so no collision detection, contact or joint-limit forces) and no
// sensors. Gravity and armature stay on. The damping of a servoed joint is
// the servo's D gain, not friction: the servo acts on the velocity error
// (sim/servo.h), which is zero along the reference, so it is no load on the
// motor and is removed here (a 100 N m s/rad D term would otherwise put the
// neck past its 9.6 N m effort at 0.1 rad/s).
//
// With servo_step_s = h > 0 the servo's D gain adds kd h to each servoed
// joint's rotor inertia: MuJoCo integrates joint damping implicitly, so a
// joint of the replay at step h accelerates as (M + kd h) q̈ = motor torque
// + ..., and a servo clamped at its effort cannot supply the kd h q̈ that
// the feedback otherwise hides (the wrist yaw: kd h = 0.1 kg m^2, 3.4x its
// own 0.03; its servo saturated at 0.62 of the effort by plain mj_inverse).
std::shared_ptr<const mjModel> MakeFreeSpaceModel(const RobotModel& robot, double servo_step_s) {
  if (!(servo_step_s >= 0.0))
    throw std::invalid_argument(robot.path() + ": servo step " + std::to_string(servo_step_s) + " s must be >= 0");
  mjModel* copy = mj_copyModel(nullptr, robot.model());
  if (copy == nullptr) throw std::runtime_error(robot.path() + ": mj_copyModel failed");
  copy->opt.disableflags |= mjDSBL_CONSTRAINT | mjDSBL_CONTACT | mjDSBL_LIMIT | mjDSBL_SENSOR;
  for (const JointInfo& joint : robot.joints()) {
    if (joint.actuator_id < 0 || joint.kp <= 0.0) continue;
    copy->dof_damping[joint.dof_adr] = 0.0;
    copy->dof_armature[joint.dof_adr] += joint.kd * servo_step_s;
  }
  return std::shared_ptr<const mjModel>(copy, [](const mjModel* m) { mj_deleteModel(const_cast<mjModel*>(m)); });
}

mjData* MakeDataOrThrow(const mjModel* m, const std::string& origin) {
  mjData* d = mj_makeData(m);
  if (d == nullptr) throw std::runtime_error(origin + ": mj_makeData failed");
  return d;
}

}  // namespace

MujocoInverseDynamics::MujocoInverseDynamics(const RobotModel& robot, double servo_step_s)
    : MujocoInverseDynamics(robot, MakeFreeSpaceModel(robot, servo_step_s)) {}

MujocoInverseDynamics::MujocoInverseDynamics(const RobotModel& robot,
                                             std::shared_ptr<const mjModel> model)
    : robot_(robot), model_(std::move(model)), data_(MakeDataOrThrow(model_.get(), robot.path())) {}

MujocoInverseDynamics::~MujocoInverseDynamics() { mj_deleteData(data_); }

int MujocoInverseDynamics::num_joints() const { return robot_.num_joints(); }

void MujocoInverseDynamics::SetState(const Eigen::VectorXd& q, const char* caller) {
  const int n = robot_.num_joints();
  if (q.size() != n) {
    throw std::invalid_argument(robot_.path() + ": " + caller + ": q has " + std::to_string(q.size()) +
                                " entries, the model has " + std::to_string(n) + " joints");
  }
  const mjModel* m = model_.get();
  mju_copy(data_->qpos, m->qpos0, m->nq);
  mju_zero(data_->qvel, m->nv);
  mju_zero(data_->qacc, m->nv);
  const auto& joints = robot_.joints();
  for (int i = 0; i < n; ++i) data_->qpos[joints[i].qpos_adr] = q[i];
}

Eigen::VectorXd MujocoInverseDynamics::Compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                               const Eigen::VectorXd& qdd) {
  const int n = robot_.num_joints();
  if (qd.size() != n || qdd.size() != n) {
    throw std::invalid_argument(robot_.path() + ": InverseDynamics::Compute: qd has " +
                                std::to_string(qd.size()) + " and qdd " + std::to_string(qdd.size()) +
                                " entries, the model has " + std::to_string(n) + " joints");
  }
  SetState(q, "InverseDynamics::Compute");
  const auto& joints = robot_.joints();
  for (int i = 0; i < n; ++i) {
    data_->qvel[joints[i].dof_adr] = qd[i];
    data_->qacc[joints[i].dof_adr] = qdd[i];
  }

  // thesis eq. (5.18): tau = M(q) qdd + c(q, qd) with rotor inertia Ia qdd in M;
  // (the servo damping was removed from the model copy above)
  Torque(true);
  Eigen::VectorXd tau(n);
  for (int i = 0; i < n; ++i) tau[i] = data_->qfrc_inverse[joints[i].dof_adr];
  return tau;
}

Eigen::MatrixXd MujocoInverseDynamics::MassMatrix(const Eigen::VectorXd& q) {
  SetState(q, "InverseDynamics::MassMatrix");
  const mjModel* m = model_.get();

  // composite rigid body inertia (mj_crb adds the armature), then dense form
  mj_kinematics(m, data_);
  mj_comPos(m, data_);
  mj_crb(m, data_);
  return MassOfData();
}

Eigen::MatrixXd MujocoInverseDynamics::MassOfData() const {
  const mjModel* m = model_.get();
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> full(m->nv, m->nv);
  mj_fullM(m, full.data(), data_->qM);

  const auto& joints = robot_.joints();
  const int n = robot_.num_joints();
  Eigen::MatrixXd mass(n, n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) mass(r, c) = full(joints[r].dof_adr, joints[c].dof_adr);
  }
  return mass;
}

void MujocoInverseDynamics::ComputeWithDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                   const Eigen::VectorXd& qdd, Eigen::VectorXd* tau,
                                                   Eigen::MatrixXd* dtau_dq, Eigen::MatrixXd* dtau_dqd,
                                                   double step, Eigen::MatrixXd* mass) {
  std::vector<int> all(robot_.num_joints());
  for (int i = 0; i < robot_.num_joints(); ++i) all[i] = i;
  ComputeWithColumnDerivatives(q, qd, qdd, all, tau, dtau_dq, dtau_dqd, step, mass);
}

// mj_inverse (MuJoCo 2.2.2, engine_inverse.c) also computes the camera,
// tendon and actuator quantities, the inertia and its factor and the bias
// forces, none of which its torque reads on this model copy (no tendons;
// the constraint solver off, so qfrc_constraint is zero). This runs only the
// functions the torque reads, on the same inputs, so it gives the same bits
// (InverseDynamicsTest.ComputeIsMjInverseBitForBit):
// kinematics and com positions (`position`), com velocities, passive forces,
// then qfrc_inverse = rne + armature qacc - passive. A model with tendons
// takes mj_inverse itself.
void MujocoInverseDynamics::Torque(bool position) {
  const mjModel* m = model_.get();
  if (m->ntendon > 0) {
    position ? mj_inverse(m, data_) : mj_inverseSkip(m, data_, mjSTAGE_POS, 1);
    return;
  }
  if (position) {
    mj_kinematics(m, data_);
    mj_comPos(m, data_);
  }
  mj_comVel(m, data_);
  mj_passive(m, data_);
  mj_rne(m, data_, 1, data_->qfrc_inverse);
  for (int i = 0; i < m->nv; ++i)
    data_->qfrc_inverse[i] += m->dof_armature[i] * data_->qacc[i] - data_->qfrc_passive[i];
}

void MujocoInverseDynamics::ComputeWithColumnDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                         const Eigen::VectorXd& qdd, const std::vector<int>& columns,
                                                         Eigen::VectorXd* tau, Eigen::MatrixXd* dtau_dq,
                                                         Eigen::MatrixXd* dtau_dqd, double step,
                                                         Eigen::MatrixXd* mass) {
  const auto& joints = robot_.joints();
  const int n = robot_.num_joints();
  const int nc = static_cast<int>(columns.size());
  auto read_tau = [&](Eigen::VectorXd* out) {
    for (int i = 0; i < n; ++i) (*out)[i] = data_->qfrc_inverse[joints[i].dof_adr];
  };

  // nominal torque; leaves the position stage of q in data_, from which
  // mj_crb gives M(q) as MassMatrix does
  *tau = Compute(q, qd, qdd);
  if (mass) {
    mj_crb(model_.get(), data_);
    *mass = MassOfData();
  }
  dtau_dq->resize(n, nc);
  dtau_dqd->resize(n, nc);
  Eigen::VectorXd shifted(n);

  // velocity columns: position-dependent quantities are unchanged
  for (int c = 0; c < nc; ++c) {
    const int dof = joints[columns[c]].dof_adr;
    data_->qvel[dof] = qd[columns[c]] + step;
    Torque(false);
    read_tau(&shifted);
    dtau_dqd->col(c) = (shifted - *tau) / step;
    data_->qvel[dof] = qd[columns[c]];
  }

  // position columns: full inverse dynamics at each shifted angle
  for (int c = 0; c < nc; ++c) {
    const int adr = joints[columns[c]].qpos_adr;
    data_->qpos[adr] = q[columns[c]] + step;
    Torque(true);
    read_tau(&shifted);
    dtau_dq->col(c) = (shifted - *tau) / step;
    data_->qpos[adr] = q[columns[c]];
  }
}

std::unique_ptr<InverseDynamics> MujocoInverseDynamics::Clone() const {
  return std::unique_ptr<InverseDynamics>(new MujocoInverseDynamics(robot_, model_));
}

}  // namespace odori
