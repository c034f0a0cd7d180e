// MujocoInverseDynamics: gravity torque against the table, the
// forward/inverse round trip (MuJoCo's mj_compareFwdInv idea), the mass
// matrix, damping, clones and threads.
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <thread>
#include <vector>

#include <Eigen/Cholesky>
#include <gmock/gmock.h>
#include <mujoco/mujoco.h>

#include "robot/mujoco_inverse_dynamics.h"
#include "robot/mujoco_test_fixture.h"
#include "robot/robot_model.h"

namespace odori {
namespace {

using ::testing::HasSubstr;

constexpr double kGravityRelTolerance = 1e-6;   // the bound
constexpr double kRoundTripTolerance = 1e-8;    // [rad/s^2], the bound
constexpr double kLinearityTolerance = 1e-9;    // [N m], tau is affine in qdd, odd part linear in qd
constexpr double kCentralStep = 1e-5;                  // [rad], [rad/s]
constexpr double kForwardDifferenceTolerance = 1e-4;   // [N m/rad], O(step) truncation
constexpr double kGravity = 9.81;               // [m/s^2], MuJoCo's default
constexpr double kPi = 3.14159265358979323846;
constexpr int kRandomStates = 200;
constexpr double kMaxVelocity = 3.0;       // [rad/s] random qd in +-this
constexpr double kMaxAcceleration = 20.0;  // [rad/s^2] random qdd in +-this

struct State {
  Eigen::VectorXd q, qd, qdd;
};

State RandomState(const RobotModel& robot, std::mt19937& rng) {
  const int n = robot.num_joints();
  State s{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < n; ++i) {
    const JointInfo& j = robot.joints()[i];
    s.q[i] = std::uniform_real_distribution<double>(j.range_lower, j.range_upper)(rng);
    s.qd[i] = kMaxVelocity * unit(rng);
    s.qdd[i] = kMaxAcceleration * unit(rng);
  }
  return s;
}

// A point mass of PARAMETERS.md [JSK] on the right arm: COM in the link frame
// plus the link's origin below the shoulder in the zero pose [m].
struct ArmMass {
  double mass;        // [kg]
  double offset_z;    // [m] link origin below the shoulder, zero pose
  double com_x, com_z;
};
// The fingers' COM (0, 0, -0.035) is the model's documented choice (a box).
const std::vector<ArmMass> kRightArm = {
    {0.810076, 0.0, -0.00989448, -0.00015316},     // RARM_LINK0
    {1.03448, 0.0, -0.0105646, -0.00948156},       // RARM_LINK1
    {1.59929, 0.0, -0.00543072, -0.166872},        // RARM_LINK2
    {0.77725, -0.25, -9.27e-06, -0.0627015},       // RARM_LINK3
    {0.328543, -0.5, -0.00840122, 0.0472199},      // RARM_LINK4 (wrist yaw)
    {0.460767, -0.5, 0.00361678, -0.00656872},     // JSK wrist-roll link, merged into LINK4
    {1.33256, -0.5, 0.00067085, -0.085722},        // hand link (wrist pitch)
    {0.3293, -0.5 - 0.114, 0.0, -0.035},           // fingers
};

class InverseDynamicsTest : public testing::MujocoTest {
 protected:
  RobotModel robot_ = RobotModel::Load(kDefaultModelPath);
  MujocoInverseDynamics dynamics_{robot_};
  Eigen::VectorXd Zero() const { return Eigen::VectorXd::Zero(robot_.num_joints()); }
};

TEST_F(InverseDynamicsTest, GravityTorqueOfTheHorizontalArmIsTheMomentOfItsLinkMasses) {
  // shoulder pitch -pi/2 turns the hanging arm to point forward; a point
  // (x, z) below the shoulder then sits at horizontal distance -z, so the
  // holding torque about +y is g * sum m_i * z_i  (negative: it lifts)
  double expected = 0.0;
  for (const ArmMass& link : kRightArm) expected += kGravity * link.mass * (link.offset_z + link.com_z);

  Eigen::VectorXd q = Zero();
  const int shoulder = robot_.JointIndex("RARM_JOINT0");
  q[shoulder] = -kPi / 2;
  const Eigen::VectorXd tau = dynamics_.Compute(q, Zero(), Zero());
  EXPECT_LT(expected, 0.0);
  EXPECT_NEAR(tau[shoulder], expected, kGravityRelTolerance * std::abs(expected));

  // the hanging arm needs almost nothing: only the COMs' small x offsets
  double hanging = 0.0;
  for (const ArmMass& link : kRightArm) hanging -= kGravity * link.mass * link.com_x;
  EXPECT_NEAR(dynamics_.Compute(Zero(), Zero(), Zero())[shoulder], hanging,
              kGravityRelTolerance * std::abs(expected));
}

TEST_F(InverseDynamicsTest, ForwardDynamicsWithTheInverseTorqueReproducesTheAcceleration) {
  // forward model: the same free-space setting as the inverse (no constraint
  // solver, servo D gains not a load), actuators off, so qfrc_applied is the
  // only control force
  mjModel* forward = mj_copyModel(nullptr, robot_.model());
  forward->opt.disableflags |= mjDSBL_CONSTRAINT | mjDSBL_ACTUATION;
  for (const JointInfo& j : robot_.joints()) forward->dof_damping[j.dof_adr] = 0.0;
  mjData* d = mj_makeData(forward);
  std::mt19937 rng(42);
  double worst = 0.0;
  for (int trial = 0; trial < kRandomStates; ++trial) {
    const State s = RandomState(robot_, rng);
    const Eigen::VectorXd tau = dynamics_.Compute(s.q, s.qd, s.qdd);
    for (int i = 0; i < robot_.num_joints(); ++i) {
      const JointInfo& j = robot_.joints()[i];
      d->qpos[j.qpos_adr] = s.q[i];
      d->qvel[j.dof_adr] = s.qd[i];
      d->qfrc_applied[j.dof_adr] = tau[i];
    }
    mj_forward(forward, d);
    for (int i = 0; i < robot_.num_joints(); ++i) {
      worst = std::max(worst, std::abs(d->qacc[robot_.joints()[i].dof_adr] - s.qdd[i]));
    }
  }
  EXPECT_LT(worst, kRoundTripTolerance);
  ExpectNoDataWarnings(d);
  mj_deleteData(d);
  mj_deleteModel(forward);
}

TEST_F(InverseDynamicsTest, FullModelWithSelfContactsAlsoRoundTrips) {
  // the model's soft contacts and joint limits are invertible too: raw
  // mj_inverse on the full model (contacts on), forward with actuators off
  mjModel* forward = mj_copyModel(nullptr, robot_.model());
  forward->opt.disableflags |= mjDSBL_ACTUATION;
  mjData* inverse = mj_makeData(robot_.model());
  mjData* d = mj_makeData(forward);
  std::mt19937 rng(43);
  double worst = 0.0;
  int states_with_contacts = 0;
  for (int trial = 0; trial < kRandomStates; ++trial) {
    const State s = RandomState(robot_, rng);
    for (int i = 0; i < robot_.num_joints(); ++i) {
      const JointInfo& j = robot_.joints()[i];
      inverse->qpos[j.qpos_adr] = s.q[i];
      inverse->qvel[j.dof_adr] = s.qd[i];
      inverse->qacc[j.dof_adr] = s.qdd[i];
    }
    mj_inverse(robot_.model(), inverse);
    mju_copy(d->qpos, inverse->qpos, forward->nq);
    mju_copy(d->qvel, inverse->qvel, forward->nv);
    mju_copy(d->qfrc_applied, inverse->qfrc_inverse, forward->nv);
    mj_forward(forward, d);
    states_with_contacts += d->ncon > 0;
    for (int v = 0; v < forward->nv; ++v) worst = std::max(worst, std::abs(d->qacc[v] - inverse->qacc[v]));
  }
  EXPECT_GT(states_with_contacts, 0);  // random poses do collide the arms
  EXPECT_LT(worst, kRoundTripTolerance);
  ExpectNoDataWarnings(d);
  ExpectNoDataWarnings(inverse);
  mj_deleteData(d);
  mj_deleteData(inverse);
  mj_deleteModel(forward);
}

TEST_F(InverseDynamicsTest, MassMatrixIsTheQddColumnsOfTheTorqueAndIncludesArmature) {
  std::mt19937 rng(9);
  const int n = robot_.num_joints();
  for (int trial = 0; trial < 10; ++trial) {
    const State s = RandomState(robot_, rng);
    const Eigen::MatrixXd mass = dynamics_.MassMatrix(s.q);
    ASSERT_EQ(mass.rows(), n);
    ASSERT_EQ(mass.cols(), n);
    EXPECT_LT((mass - mass.transpose()).cwiseAbs().maxCoeff(), kLinearityTolerance);
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(mass).info(), Eigen::Success);
    // tau is affine in qdd: tau(e_i) - tau(0) is column i of M
    const Eigen::VectorXd base = dynamics_.Compute(s.q, s.qd, Zero());
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd unit = Zero();
      unit[i] = 1.0;
      EXPECT_LT((dynamics_.Compute(s.q, s.qd, unit) - base - mass.col(i)).cwiseAbs().maxCoeff(), kLinearityTolerance);
      EXPECT_GT(mass(i, i), robot_.joints()[i].armature);
    }
  }
}

TEST_F(InverseDynamicsTest, ServoDampingIsNoLoad) {
  // Coriolis/centrifugal terms are quadratic in qd: with the servo's D term
  // (the joints' damping) left out, tau(qd) is even in qd
  std::mt19937 rng(13);
  for (int trial = 0; trial < 10; ++trial) {
    const State s = RandomState(robot_, rng);
    const Eigen::VectorXd odd = 0.5 * (dynamics_.Compute(s.q, s.qd, s.qdd) - dynamics_.Compute(s.q, -s.qd, s.qdd));
    for (int i = 0; i < robot_.num_joints(); ++i) {
      ASSERT_GT(robot_.joints()[i].kd, 0.0) << "the model's joints carry the servo D gain as damping";
      EXPECT_NEAR(odd[i], 0.0, kLinearityTolerance) << robot_.joints()[i].name;
    }
  }
}

// The replay's step h: MuJoCo's implicit damping makes a servoed joint
// accelerate as (M + kd h) q̈, so the torque its servo must give gains
// kd h q̈ per joint, and nothing else changes.
TEST_F(InverseDynamicsTest, TheReplaysStepAddsTheServoDampingAsInertia) {
  constexpr double kStep = 0.001;
  MujocoInverseDynamics replay_dynamics(robot_, kStep);
  std::mt19937 rng(17);
  for (int trial = 0; trial < 10; ++trial) {
    const State s = RandomState(robot_, rng);
    const Eigen::VectorXd plain = dynamics_.Compute(s.q, s.qd, s.qdd);
    const Eigen::VectorXd stepped = replay_dynamics.Compute(s.q, s.qd, s.qdd);
    for (int i = 0; i < robot_.num_joints(); ++i)
      EXPECT_NEAR(stepped[i] - plain[i], robot_.joints()[i].kd * kStep * s.qdd[i], 1e-9) << robot_.joints()[i].name;
  }
  EXPECT_THROW(MujocoInverseDynamics(robot_, -1e-3), std::invalid_argument);
}

TEST_F(InverseDynamicsTest, ClonesAgreeAndRunOnTwoThreads) {
  std::mt19937 rng(21);
  std::vector<State> states;
  std::vector<Eigen::VectorXd> serial;
  for (int i = 0; i < kRandomStates; ++i) {
    states.push_back(RandomState(robot_, rng));
    serial.push_back(dynamics_.Compute(states.back().q, states.back().qd, states.back().qdd));
  }
  std::unique_ptr<InverseDynamics> clones[2] = {dynamics_.Clone(), dynamics_.Clone()};
  ASSERT_EQ(clones[0]->num_joints(), robot_.num_joints());
  std::vector<Eigen::VectorXd> parallel(kRandomStates);
  auto work = [&](int start) {
    for (int i = start; i < kRandomStates; i += 2) {
      parallel[i] = clones[start]->Compute(states[i].q, states[i].qd, states[i].qdd);
    }
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  for (int i = 0; i < kRandomStates; ++i) EXPECT_EQ(parallel[i], serial[i]) << "state " << i;
}

TEST_F(InverseDynamicsTest, ContactsAndJointLimitsDoNotEnterTheTorque) {
  // a pose where the right forearm is inside the chest (see collision_test)
  Eigen::VectorXd q = Zero();
  q[robot_.JointIndex("RARM_JOINT1")] = 0.17;
  q[robot_.JointIndex("RARM_JOINT2")] = 1.6;
  q[robot_.JointIndex("RARM_JOINT3")] = -2.3;
  const Eigen::VectorXd tau = dynamics_.Compute(q, Zero(), Zero());
  // free-space gravity torque = qfrc_bias of the full model at rest
  mjData* d = mj_makeData(robot_.model());
  for (int i = 0; i < robot_.num_joints(); ++i) d->qpos[robot_.joints()[i].qpos_adr] = q[i];
  mj_forward(robot_.model(), d);
  EXPECT_GT(d->ncon, 0);
  for (int i = 0; i < robot_.num_joints(); ++i) {
    EXPECT_NEAR(tau[i], d->qfrc_bias[robot_.joints()[i].dof_adr], kLinearityTolerance) << robot_.joints()[i].name;
  }
  mj_deleteData(d);
}

// Compute runs only the MuJoCo functions the torque reads (Torque): the
// same bits as mj_inverse on the free-space copy of the model, rebuilt here
// as mujoco_inverse_dynamics.cc describes it (constraints, contact, limits
// and sensors off; no damping on a servoed joint).
TEST_F(InverseDynamicsTest, ComputeIsMjInverseBitForBit) {
  mjModel* m = mj_copyModel(nullptr, robot_.model());
  m->opt.disableflags |= mjDSBL_CONSTRAINT | mjDSBL_CONTACT | mjDSBL_LIMIT | mjDSBL_SENSOR;
  for (const JointInfo& joint : robot_.joints())
    if (joint.actuator_id >= 0 && joint.kp > 0.0) m->dof_damping[joint.dof_adr] = 0.0;
  mjData* d = mj_makeData(m);
  std::mt19937 rng(31);
  for (int trial = 0; trial < 20; ++trial) {
    const State s = RandomState(robot_, rng);
    const Eigen::VectorXd tau = dynamics_.Compute(s.q, s.qd, s.qdd);
    mju_copy(d->qpos, m->qpos0, m->nq);
    mju_zero(d->qvel, m->nv);
    mju_zero(d->qacc, m->nv);
    for (int i = 0; i < robot_.num_joints(); ++i) {
      const JointInfo& joint = robot_.joints()[i];
      d->qpos[joint.qpos_adr] = s.q[i];
      d->qvel[joint.dof_adr] = s.qd[i];
      d->qacc[joint.dof_adr] = s.qdd[i];
    }
    mj_inverse(m, d);
    for (int i = 0; i < robot_.num_joints(); ++i)
      EXPECT_EQ(tau[i], d->qfrc_inverse[robot_.joints()[i].dof_adr]) << robot_.joints()[i].name << " trial " << trial;
    EXPECT_GT(tau.cwiseAbs().maxCoeff(), 0.0);
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}

// The override recomputes only what the torque reads (ShiftedTorque): the
// same MuJoCo functions on the same inputs as the generic default's full
// mj_inverse per shifted state, so the same differences bit for bit; and
// its mass matrix is MassMatrix(q)'s.
TEST_F(InverseDynamicsTest, FastDerivativesAreTheGenericOnesBitForBit) {
  std::mt19937 rng(29);
  for (int trial = 0; trial < 5; ++trial) {
    const State s = RandomState(robot_, rng);
    Eigen::VectorXd tau, tau_generic;
    Eigen::MatrixXd dq, dqd, mass, dq_generic, dqd_generic, mass_generic;
    dynamics_.ComputeWithDerivatives(s.q, s.qd, s.qdd, &tau, &dq, &dqd, InverseDynamics::kDefaultDerivativeStep,
                                     &mass);
    dynamics_.InverseDynamics::ComputeWithDerivatives(s.q, s.qd, s.qdd, &tau_generic, &dq_generic, &dqd_generic,
                                                      InverseDynamics::kDefaultDerivativeStep, &mass_generic);
    EXPECT_EQ(tau, tau_generic);
    EXPECT_EQ(dq, dq_generic);
    EXPECT_EQ(dqd, dqd_generic);
    EXPECT_EQ(mass, dynamics_.MassMatrix(s.q));
    EXPECT_EQ(mass_generic, mass);
    EXPECT_GT(dq.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_GT(dqd.cwiseAbs().maxCoeff(), 0.0);
  }
}

// A subset of the columns, in any order: the same columns as the full
// derivatives (the same calls, bit for bit) and as the generic default.
TEST_F(InverseDynamicsTest, ColumnDerivativesAreTheFullOnesColumns) {
  std::mt19937 rng(23);
  const std::vector<int> columns = {robot_.JointIndex("LARM_JOINT3"), robot_.JointIndex("CHEST_JOINT0"),
                                    robot_.JointIndex("RARM_JOINT1")};
  for (int trial = 0; trial < 3; ++trial) {
    const State s = RandomState(robot_, rng);
    Eigen::VectorXd tau, tau_columns, tau_generic;
    Eigen::MatrixXd dq, dqd, dq_c, dqd_c, dq_generic, dqd_generic;
    dynamics_.ComputeWithDerivatives(s.q, s.qd, s.qdd, &tau, &dq, &dqd);
    dynamics_.ComputeWithColumnDerivatives(s.q, s.qd, s.qdd, columns, &tau_columns, &dq_c, &dqd_c);
    dynamics_.InverseDynamics::ComputeWithColumnDerivatives(s.q, s.qd, s.qdd, columns, &tau_generic, &dq_generic,
                                                            &dqd_generic);
    EXPECT_EQ(tau_columns, tau);
    EXPECT_EQ(tau_generic, tau);
    ASSERT_EQ(dq_c.cols(), 3);
    ASSERT_EQ(dqd_generic.cols(), 3);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(dq_c.col(c), dq.col(columns[c])) << c;
      EXPECT_EQ(dqd_c.col(c), dqd.col(columns[c])) << c;
      EXPECT_EQ(dq_generic.col(c), dq_c.col(c)) << c;
      EXPECT_EQ(dqd_generic.col(c), dqd_c.col(c)) << c;
    }
  }
}

TEST_F(InverseDynamicsTest, DerivativesMatchCentralDifferences) {
  std::mt19937 rng(19);
  const State s = RandomState(robot_, rng);
  Eigen::VectorXd tau;
  Eigen::MatrixXd dq, dqd;
  dynamics_.ComputeWithDerivatives(s.q, s.qd, s.qdd, &tau, &dq, &dqd);
  for (int i = 0; i < robot_.num_joints(); ++i) {
    Eigen::VectorXd plus = s.q, minus = s.q;
    plus[i] += kCentralStep;
    minus[i] -= kCentralStep;
    const Eigen::VectorXd central_q =
        (dynamics_.Compute(plus, s.qd, s.qdd) - dynamics_.Compute(minus, s.qd, s.qdd)) / (2 * kCentralStep);
    plus = s.qd;
    minus = s.qd;
    plus[i] += kCentralStep;
    minus[i] -= kCentralStep;
    const Eigen::VectorXd central_qd =
        (dynamics_.Compute(s.q, plus, s.qdd) - dynamics_.Compute(s.q, minus, s.qdd)) / (2 * kCentralStep);
    EXPECT_LT((dq.col(i) - central_q).cwiseAbs().maxCoeff(), kForwardDifferenceTolerance) << robot_.joints()[i].name;
    EXPECT_LT((dqd.col(i) - central_qd).cwiseAbs().maxCoeff(), kForwardDifferenceTolerance) << robot_.joints()[i].name;
  }
  // at rest the Coriolis terms (quadratic in qd) have zero slope, and the
  // servo D gains are no load: d tau / d qd vanishes
  dynamics_.ComputeWithDerivatives(s.q, Zero(), s.qdd, &tau, &dq, &dqd);
  EXPECT_LT(dqd.cwiseAbs().maxCoeff(), kForwardDifferenceTolerance);
}

TEST_F(InverseDynamicsTest, WrongSizesAreRejected) {
  try {
    dynamics_.Compute(Zero(), Eigen::VectorXd::Zero(2), Zero());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("qd has 2 and qdd 18 entries, the model has 18 joints"));
  }
  EXPECT_THROW(dynamics_.MassMatrix(Eigen::VectorXd::Zero(17)), std::invalid_argument);
}

}  // namespace
}  // namespace odori
