// The model's position servos at the 1 ms timestep: holding a pose under
// gravity settles to the static error tau_gravity / kp predicted from the
// inverse dynamics, for every joint, with no MuJoCo warning.
#include <cmath>

#include <gmock/gmock.h>
#include <mujoco/mujoco.h>

#include "robot/mujoco_inverse_dynamics.h"
#include "robot/mujoco_test_fixture.h"
#include "robot/robot_model.h"

namespace odori {
namespace {

constexpr double kSettleTime = 1.5;                  // [s], > 20 servo time constants kd/kp
constexpr double kStaticErrorRelTolerance = 0.02;    // linearisation of tau_g around the target
constexpr double kStaticErrorAbsTolerance = 1e-5;    // [rad] for joints with ~zero load
constexpr double kSettledVelocity = 1e-4;            // [rad/s]
constexpr double kPi = 3.14159265358979323846;

class ServoHoldTest : public testing::MujocoTest {
 protected:
  // Commands `target` from rest at `target`, runs kSettleTime, checks
  // q - target = -tau_g(target) / kp joint by joint.
  void ExpectHoldsWithStaticError(const Eigen::VectorXd& target) {
    const mjModel* m = robot_.model();
    mjData* d = mj_makeData(m);
    for (int i = 0; i < robot_.num_joints(); ++i) {
      const JointInfo& j = robot_.joints()[i];
      d->qpos[j.qpos_adr] = target[i];
      d->ctrl[j.actuator_id] = target[i];
    }
    const int steps = static_cast<int>(std::lround(kSettleTime / m->opt.timestep));
    for (int s = 0; s < steps; ++s) mj_step(m, d);

    MujocoInverseDynamics dynamics(robot_);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot_.num_joints());
    const Eigen::VectorXd gravity = dynamics.Compute(target, zero, zero);
    EXPECT_EQ(d->ncon, 0);
    for (int i = 0; i < robot_.num_joints(); ++i) {
      const JointInfo& j = robot_.joints()[i];
      const double error = d->qpos[j.qpos_adr] - target[i];
      const double predicted = -gravity[i] / j.kp;
      EXPECT_NEAR(error, predicted, kStaticErrorRelTolerance * std::abs(predicted) + kStaticErrorAbsTolerance)
          << j.name;
      EXPECT_LT(std::abs(d->qvel[j.dof_adr]), kSettledVelocity) << j.name;
    }
    ExpectNoDataWarnings(d);
    mj_deleteData(d);
  }

  RobotModel robot_ = RobotModel::Load(kDefaultModelPath);
};

TEST_F(ServoHoldTest, ZeroPose) { ExpectHoldsWithStaticError(Eigen::VectorXd::Zero(robot_.num_joints())); }

TEST_F(ServoHoldTest, ArmsForwardAndBentChestLeaning) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot_.num_joints());
  q[robot_.JointIndex("CHEST_JOINT1")] = 0.3;
  q[robot_.JointIndex("HEAD_JOINT1")] = 0.4;
  q[robot_.JointIndex("RARM_JOINT0")] = -kPi / 2;
  q[robot_.JointIndex("RARM_JOINT5")] = 0.5;
  q[robot_.JointIndex("RARM_JOINT6")] = 0.5;
  q[robot_.JointIndex("LARM_JOINT0")] = -1.0;
  q[robot_.JointIndex("LARM_JOINT1")] = 0.6;
  q[robot_.JointIndex("LARM_JOINT3")] = -1.2;
  ExpectHoldsWithStaticError(q);
}

}  // namespace
}  // namespace odori
