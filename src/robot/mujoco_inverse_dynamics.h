// InverseDynamics through MuJoCo: mj_inverse's torque, which includes armature
// and passive joint forces (mj_rne alone does not), from only the functions
// it reads (Torque). Owns its mjData, so one instance per
// thread; Clone() makes another.
//
// The torque is free-space inverse dynamics, tau = M(q) qdd + c(q, qd) + g(q)
// with armature, the force the actuators must deliver along the reference.
// The joint damping of a servoed joint is the servo's D gain (MuJoCo 2.2 has no
// kv), which acts on the velocity error, zero along the reference: it is left
// out (DESIGN.md §4 counted it as a passive load; that is wrong for a servo). It runs on a private copy of the robot's mjModel with
// the constraint solver disabled (no contacts, no joint-limit forces, hence no
// collision detection), shared by all clones. Joints of the model that are not
// in robot.joints() stay at qpos0 with zero velocity and acceleration.
#pragma once

#include <memory>

#include "robot/inverse_dynamics.h"
#include "robot/robot_model.h"

struct mjData_;
typedef struct mjData_ mjData;

namespace odori {

class MujocoInverseDynamics : public InverseDynamics {
 public:
  // `robot` must outlive this object. Joints are robot.joints() in order.
  // servo_step_s: the replay's physics step h; each servoed joint's rotor
  // inertia gains kd h, the inertia MuJoCo's implicit integration of the
  // servo's D gain adds in the replay (see the .cc); 0 = the plain model.
  // @throws std::invalid_argument for servo_step_s < 0.
  explicit MujocoInverseDynamics(const RobotModel& robot, double servo_step_s = 0.0);
  ~MujocoInverseDynamics() override;

  int num_joints() const override;
  Eigen::VectorXd Compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const Eigen::VectorXd& qdd) override;
  Eigen::MatrixXd MassMatrix(const Eigen::VectorXd& q) override;
  std::unique_ptr<InverseDynamics> Clone() const override;
  // Same values as the default, bit for bit, faster: the qd columns reuse
  // the position stage (Torque), and the mass matrix is that of the
  // nominal state.
  void ComputeWithDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                              const Eigen::VectorXd& qdd, Eigen::VectorXd* tau,
                              Eigen::MatrixXd* dtau_dq, Eigen::MatrixXd* dtau_dqd,
                              double step = kDefaultDerivativeStep, Eigen::MatrixXd* mass = nullptr) override;
  // Likewise over `columns`.
  void ComputeWithColumnDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                    const Eigen::VectorXd& qdd, const std::vector<int>& columns,
                                    Eigen::VectorXd* tau, Eigen::MatrixXd* dtau_dq, Eigen::MatrixXd* dtau_dqd,
                                    double step = kDefaultDerivativeStep, Eigen::MatrixXd* mass = nullptr) override;

 private:
  MujocoInverseDynamics(const RobotModel& robot, std::shared_ptr<const mjModel> model);
  void SetState(const Eigen::VectorXd& q, const char* caller);
  // qfrc_inverse of the state in data_, from its positions (`position`) or
  // from its velocities on: mj_inverse's torque, bit for bit (see the .cc).
  void Torque(bool position);
  // M(q) of the robot's joints from the inertia in data_ (mj_crb's qM).
  Eigen::MatrixXd MassOfData() const;

  const RobotModel& robot_;
  std::shared_ptr<const mjModel> model_;  // constraint-free copy, shared by clones
  mjData* data_;
};

}  // namespace odori
