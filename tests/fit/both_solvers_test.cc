// What both solvers (alm, ipopt) must do alike: the known optimum of small
// problems (one joint's fit as a dense QP solved independently, dense_qp.h),
// every limit met on seeded random problems, the same bytes on 1 or 2 threads,
// the hand term (5.2) pulling the wrist.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dense_qp.h"
#include "fit/fit.h"
#include "fit_test_util.h"
#include "robot/mujoco_inverse_dynamics.h"
#include "spline/basis.h"

namespace odori {
namespace {

using fit_test::DenseModel;
using fit_test::FastElbow;
using fit_test::FitCost;
using fit_test::Hrp2;
using fit_test::MakeReference;
using fit_test::kCostRelativeTolerance;
using fit_test::MakeDenseModel;
using fit_test::SolveDenseQp;
using fit_test::SpanRow;

class BothSolversTest : public ::testing::TestWithParam<SolverKind> {};

// Every joint of the model in the reference: the right arm swings (seeded),
// the rest holds a pose inside its range.
JointTrajectory RandomArmDance(unsigned seed, double duration_s) {
  const RobotModel& robot = Hrp2();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> mid, amp, f1, f2, ph;
  for (const JointInfo& j : robot.joints()) {
    mid.push_back(j.range_lower + (0.35 + 0.3 * unit(rng)) * j.range());
    amp.push_back(0.5 * j.range() * unit(rng));
    f1.push_back(0.3 + 1.2 * unit(rng));
    f2.push_back(0.8 + 2.0 * unit(rng));
    ph.push_back(6.28 * unit(rng));
  }
  return MakeReference(robot.JointNames(), duration_s, [&](int j, double t) {
    const std::string& name = robot.joints()[j].name;
    if (name.rfind("RARM_", 0) != 0 || name == "RARM_JOINT6") return mid[j];
    return mid[j] + amp[j] * (0.6 * std::sin(6.283 * f1[j] * t + ph[j]) + 0.4 * std::sin(6.283 * f2[j] * t));
  });
}

// The right arm at velocity 0.8, acceleration 30 and torque 1.0.
FitOptions ArmOptions(SolverKind solver) {
  FitOptions options;
  options.solver = solver;
  options.joints = {"RARM_JOINT0", "RARM_JOINT1", "RARM_JOINT2", "RARM_JOINT3", "RARM_JOINT4", "RARM_JOINT5"};
  options.limits.velocity_scale = 0.8;
  options.limits.acceleration_limit = 30.0;
  options.limits.torque_scale = 1.0;
  return options;
}

TEST_P(BothSolversTest, BoundedProblemMatchesTheKnownOptimum) {
  // angle bounds only: a bounded least-squares problem (the case Ceres 2.1
  // stopped short on with parameter bounds)
  const JointTrajectory ref = FastElbow(2.0);
  FitOptions options;
  options.solver = GetParam();
  options.limits.velocity_scale.reset();
  options.limits.torque_scale.reset();
  options.limit_margin = 1e-6;  // close to the real limits: costs comparable to 1e-6
  MujocoInverseDynamics dyn(Hrp2());
  const FitResult fit = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  ASSERT_TRUE(fit.infeasible.empty()) << fit.infeasible.front();
  EXPECT_TRUE(fit.certificate.all_met);

  const int m = fit.spline.num_control_points();
  DenseModel dm = MakeDenseModel(ref, 0.2, m);
  // the problem both solve (fit/problem.h): bounds moved inside by 0.1 limit_margin x range
  const JointInfo& info = Hrp2().Joint("RARM_JOINT3");
  const double lo0 = info.range_lower + *options.limits.angle_buffer_rad;
  const double hi0 = info.range_upper - *options.limits.angle_buffer_rad;
  const double inset = 0.1 * options.limit_margin * (hi0 - lo0);
  const double lo = lo0 + inset, hi = hi0 - inset;
  dm.AddBounds(lo, hi);
  const Eigen::VectorXd z = SolveDenseQp(dm.a, Eigen::Map<const Eigen::VectorXd>(ref.angles.data(), ref.num_samples()),
                                         dm.g, dm.h);
  const double qp_cost = (dm.a * z - Eigen::Map<const Eigen::VectorXd>(ref.angles.data(), ref.num_samples())).squaredNorm();
  // some bounds are active at the optimum, so this is a real bounded problem
  EXPECT_NEAR(z.maxCoeff(), hi, 1e-9);
  EXPECT_NEAR(z.minCoeff(), lo, 1e-9);
  EXPECT_NEAR(FitCost(ref, fit.spline), qp_cost, kCostRelativeTolerance * qp_cost);
  // and the fit's control points stay inside the real buffered bounds
  EXPECT_GE(fit.spline.control_points().minCoeff(), lo0);
  EXPECT_LE(fit.spline.control_points().maxCoeff(), hi0);
}


TEST_P(BothSolversTest, ConvexCaseMatchesADenseQp) {
  // thesis-mode velocity (begin and middle: linear), acceleration at the
  // knots and the angle bounds: a convex QP
  const JointTrajectory ref = FastElbow(2.0);
  FitOptions options;
  options.solver = GetParam();
  options.limits.velocity_scale = 0.8;
  options.limits.velocity_mode = VelocityMode::kThesis;
  options.limits.acceleration_limit = 20.0;
  options.limits.torque_scale.reset();
  options.limit_margin = 1e-6;
  MujocoInverseDynamics dyn(Hrp2());
  const FitResult fit = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  ASSERT_TRUE(fit.infeasible.empty()) << fit.infeasible.front();

  const double period = 0.2;
  const int m = fit.spline.num_control_points(), spans = m - 3;
  DenseModel dm = MakeDenseModel(ref, period, m);
  // the problem both solve (fit/problem.h): every limit scaled by (1 - limit_margin), the
  // bounds moved inside by 0.1 limit_margin x range
  const JointInfo& info = Hrp2().Joint("RARM_JOINT3");
  const double aim = 1.0 - options.limit_margin;
  const double vlim = aim * 0.8 * info.velocity_limit;
  for (int k = 0; k < spans; ++k) {
    for (double u : {0.0, 0.5}) {
      const BasisWeights w = CubicBasis(u);
      dm.AddTwoSided(SpanRow(dm, k, {w.db[0] / period, w.db[1] / period, w.db[2] / period, w.db[3] / period}), vlim);
    }
    for (double u : {0.0, 1.0}) {
      if (u == 1.0 && k != spans - 1) continue;
      const BasisWeights w = CubicBasis(u);
      const double t2 = period * period;
      dm.AddTwoSided(SpanRow(dm, k, {w.ddb[0] / t2, w.ddb[1] / t2, w.ddb[2] / t2, w.ddb[3] / t2}), aim * 20.0);
    }
  }
  const double lo0 = info.range_lower + *options.limits.angle_buffer_rad;
  const double hi0 = info.range_upper - *options.limits.angle_buffer_rad;
  const double inset = 0.1 * options.limit_margin * (hi0 - lo0);
  const double lo = lo0 + inset, hi = hi0 - inset;
  dm.AddBounds(lo, hi);
  const Eigen::Map<const Eigen::VectorXd> theta(ref.angles.data(), ref.num_samples());
  const Eigen::VectorXd z = SolveDenseQp(dm.a, theta, dm.g, dm.h);
  const double qp_cost = (dm.a * z - theta).squaredNorm();
  // the QP solution is feasible and the limits bind
  EXPECT_LE((dm.g * z - dm.h).maxCoeff(), 1e-9);
  EXPECT_GT((dm.g * z - dm.h).maxCoeff(), -1e-6);
  EXPECT_NEAR(FitCost(ref, fit.spline), qp_cost, kCostRelativeTolerance * qp_cost);
}


TEST_P(BothSolversTest, MeetsEveryLimitOnSeededRandomFeasibleProblems) {
  MujocoInverseDynamics dyn(Hrp2());
  for (unsigned seed : {1u, 2u, 3u}) {
    const JointTrajectory ref = RandomArmDance(seed, 1.5);
    const FitResult fit = FitTrajectory(ref, nullptr, Hrp2(), dyn, ArmOptions(GetParam()));
    EXPECT_TRUE(fit.infeasible.empty()) << "seed " << seed << ": " << fit.infeasible.front();
    EXPECT_TRUE(fit.certificate.all_met) << "seed " << seed << ": " << fit.certificate.violations.front();
    EXPECT_TRUE(fit.stats.converged) << fit.stats.message;
    for (const JointCertificate& jc : fit.certificate.joints) {
      EXPECT_LE(jc.velocity.ratio, 1.0 + kLimitTolerance) << jc.joint;
      EXPECT_LE(jc.acceleration.ratio, 1.0 + kLimitTolerance) << jc.joint;
      EXPECT_LE(jc.torque.ratio, 1.0 + kLimitTolerance) << jc.joint;
      EXPECT_LE(jc.angle.ratio, 1.0 + kLimitTolerance) << jc.joint;
    }
    // some limit was binding, so the constraints did something
    double worst = 0.0;
    for (const JointCertificate& jc : fit.certificate.joints)
      worst = std::max({worst, jc.velocity.ratio, jc.acceleration.ratio, jc.torque.ratio});
    EXPECT_GT(worst, 0.99) << "seed " << seed;
  }
}

TEST_P(BothSolversTest, SameInputSameBytesWithOneOrTwoThreads) {
  MujocoInverseDynamics dyn(Hrp2());
  const JointTrajectory ref = RandomArmDance(5, 1.0);
  FitOptions options = ArmOptions(GetParam());
  options.num_threads = 2;
  const FitResult a = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  const FitResult b = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  options.num_threads = 1;
  const FitResult c = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  ASSERT_EQ(a.spline.control_points().size(), b.spline.control_points().size());
  EXPECT_TRUE((a.spline.control_points().array() == b.spline.control_points().array()).all());
  EXPECT_TRUE((a.spline.control_points().array() == c.spline.control_points().array()).all());
}

// Thesis eq. (5.2): the hand term, w |FK(q) - Pos|^2 on its intervals.
TEST_P(BothSolversTest, HandTermPullsTheWristTowardsItsTargetOnTheInterval) {
  const RobotModel& robot = Hrp2();
  MujocoInverseDynamics dyn(robot);
  // the arm holds a pose; the human wrist is elsewhere during [0.5, 1.0] s
  Eigen::VectorXd pose = Eigen::VectorXd::Zero(robot.num_joints());
  pose[robot.JointIndex("RARM_JOINT0")] = -0.8;
  pose[robot.JointIndex("RARM_JOINT3")] = -1.0;
  Eigen::VectorXd other = pose;
  other[robot.JointIndex("RARM_JOINT0")] = -1.1;
  other[robot.JointIndex("RARM_JOINT3")] = -0.7;
  const JointTrajectory ref = MakeReference(robot.JointNames(), 1.5, [&](int j, double) { return pose[j]; });
  HandTargets hands;
  hands.right.resize(ref.num_samples(), 3);
  hands.left.resize(ref.num_samples(), 3);
  const Eigen::Vector3d target = robot.HandPosition(Side::kRight, other);
  for (int n = 0; n < ref.num_samples(); ++n) {
    hands.right.row(n) = target.transpose();
    hands.left.row(n) = robot.HandPosition(Side::kLeft, pose).transpose();
  }
  FitOptions options;
  options.solver = GetParam();
  options.limits.torque_scale.reset();
  options.hand.weight = 5.0;  // thesis eq. (5.2)
  const FitResult plain = FitTrajectory(ref, &hands, robot, dyn, options);  // no intervals: term off
  options.hand.intervals_s = {{0.5, 1.0}};
  const FitResult with_hand = FitTrajectory(ref, &hands, robot, dyn, options);
  ASSERT_TRUE(with_hand.infeasible.empty()) << with_hand.infeasible.front();
  EXPECT_TRUE(with_hand.certificate.all_met);
  auto wrist_error = [&](const CubicSpline& s, double t) {
    Eigen::VectorXd q(robot.num_joints());
    for (int j = 0; j < robot.num_joints(); ++j) q[j] = s.Value(s.JointIndex(robot.joints()[j].name), t);
    return (robot.HandPosition(Side::kRight, q) - target).norm();
  };
  const double before = wrist_error(plain.spline, 0.75), after = wrist_error(with_hand.spline, 0.75);
  EXPECT_GT(before, 0.05);          // the poses differ by centimetres
  EXPECT_LT(after, 0.7 * before);   // the hand term moves the wrist towards the target
  EXPECT_GT(with_hand.stats.rms_error_rad, plain.stats.rms_error_rad);  // at some joint-angle cost
}

INSTANTIATE_TEST_SUITE_P(BothSolvers, BothSolversTest, ::testing::Values(SolverKind::kAlm, SolverKind::kIpopt),
                         [](const ::testing::TestParamInfo<SolverKind>& p) { return SolverName(p.param); });

}  // namespace
}  // namespace odori
