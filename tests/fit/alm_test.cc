// The augmented Lagrangian fit (solver alm) against independent solutions.
#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fit/alm_solver.h"
#include "fit/fit.h"
#include "fit/ipopt_solver.h"
#include "dense_qp.h"
#include "fit_test_util.h"
#include "robot/mujoco_inverse_dynamics.h"
#include "spline/basis.h"

namespace odori {
namespace {

using fit_test::Hrp2;
using fit_test::MakeReference;
using testing::HasSubstr;

using fit_test::FastElbow;

TEST(AlmFitTest, ThesisVelocityModeOvershootsWhileExactDoesNot) {
  MujocoInverseDynamics dyn(Hrp2());
  const JointTrajectory ref = FastElbow(2.0);
  FitOptions options;
  options.solver = SolverKind::kAlm;
  options.limits.torque_scale.reset();
  options.limits.velocity_scale = 0.8;
  options.limits.velocity_mode = VelocityMode::kThesis;
  const FitResult thesis = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  options.limits.velocity_mode = VelocityMode::kExact;
  const FitResult exact = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  const double thesis_ratio = thesis.certificate.joints[0].velocity.ratio;
  EXPECT_GT(thesis_ratio, 1.0 + 1e-3);
  EXPECT_LE(thesis_ratio, 1.25 + kLimitTolerance);  // thesis eq. (5.12)
  EXPECT_TRUE(thesis.infeasible.empty());          // the mode knowingly checks less
  EXPECT_LE(exact.certificate.joints[0].velocity.ratio, 1.0 + kLimitTolerance);
  EXPECT_TRUE(exact.certificate.all_met);
}

TEST(AlmFitTest, EmptyBufferedRangeIsInfeasibleWithJointAndTime) {
  // FitTrajectory refuses angle_buffer_rad > 0.5 (fit_options.h), and every
  // HRP-2 joint spans more than 1 rad, so the solver is called directly
  MujocoInverseDynamics dyn(Hrp2());
  FitOptions options;
  options.limits.torque_scale.reset();
  options.limits.angle_buffer_rad = 1.3;  // RARM_JOINT3 spans 2.43 rad
  const JointTrajectory ref = FastElbow(1.0);
  const int m = fit_internal::NumControlPoints(ref.duration_s(), 0.2);
  const CubicSpline start(0.0, 0.2, ref.joint_names, Eigen::MatrixXd::Zero(m, 1));
  const fit_internal::ProblemLayout layout = fit_internal::MakeLayout(
      start, {true}, Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(m, 1, true));
  fit_internal::SolverInput input;
  input.reference = &ref;
  input.robot = &Hrp2();
  input.dynamics = &dyn;
  input.options = &options;
  for (SolverKind solver : {SolverKind::kAlm, SolverKind::kIpopt}) {
    const fit_internal::SolverOutput out = solver == SolverKind::kAlm
                                               ? fit_internal::SolveAlm(input, layout, layout.StartValues())
                                               : fit_internal::SolveIpopt(input, layout, layout.StartValues());
    ASSERT_FALSE(out.infeasible.empty()) << SolverName(solver);
    EXPECT_THAT(out.infeasible[0], HasSubstr("infeasible: RARM_JOINT3 at t=0.000 s: buffered range"))
        << SolverName(solver);
    EXPECT_FALSE(out.converged) << SolverName(solver);
  }
}

TEST(AlmFitTest, UnreachableWindowIsInfeasibleWithJointTimeAndExcess) {
  // refinement-style start: only control points 10..12 may move, between two
  // fixed plateaus 2.1 rad apart, too far for the velocity limit
  MujocoInverseDynamics dyn(Hrp2());
  const JointTrajectory ref = MakeReference({"RARM_JOINT3"}, 4.0, [](int, double t) { return t < 2.0 ? -0.1 : -2.2; });
  Eigen::MatrixXd cp(23, 1);
  for (int i = 0; i < 23; ++i) cp(i, 0) = i <= 9 ? -0.1 : -2.2;
  FitStart start{CubicSpline(0.0, 0.2, {"RARM_JOINT3"}, cp), Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(23, 1, false)};
  for (int i = 10; i <= 12; ++i) start.free(i, 0) = true;
  FitOptions options;
  options.solver = SolverKind::kAlm;
  options.limits.torque_scale.reset();
  options.limits.velocity_scale = 0.8;
  options.max_outer_iterations = 8;
  const FitResult fit = FitTrajectory(ref, nullptr, Hrp2(), dyn, options, &start);
  ASSERT_FALSE(fit.infeasible.empty());
  EXPECT_THAT(fit.infeasible[0], HasSubstr("infeasible: RARM_JOINT3 at t="));
  EXPECT_THAT(fit.infeasible[0], HasSubstr("velocity"));
  EXPECT_THAT(fit.infeasible[0], HasSubstr("exceeds the limit"));
  EXPECT_FALSE(fit.stats.converged);
  EXPECT_FALSE(fit.certificate.all_met);
}

TEST(AlmFitTest, WarmStartMovesOnlyFreeControlPointsAndHoldsLimitsAcrossEdges) {
  MujocoInverseDynamics dyn(Hrp2());
  FitOptions options;
  options.solver = SolverKind::kAlm;
  options.limits.torque_scale.reset();
  options.limits.velocity_scale = 0.8;
  options.limits.acceleration_limit = 20.0;
  const FitResult base = FitTrajectory(FastElbow(3.0), nullptr, Hrp2(), dyn, options);
  ASSERT_TRUE(base.certificate.all_met);
  // a shifted reference, re-optimized only on control points 5..11
  const JointTrajectory moved =
      MakeReference({"RARM_JOINT3"}, 3.0, [](int, double t) { return -1.0 + 1.5 * std::sin(2.0 * M_PI * 0.9 * t); });
  const int m = base.spline.num_control_points();
  FitStart start{base.spline, Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(m, 1, false)};
  for (int i = 5; i <= 11; ++i) start.free(i, 0) = true;
  const FitResult fit = FitTrajectory(moved, nullptr, Hrp2(), dyn, options, &start);
  EXPECT_TRUE(fit.infeasible.empty()) << fit.infeasible.front();
  EXPECT_TRUE(fit.certificate.all_met) << fit.certificate.violations.front();
  bool moved_any = false;
  for (int i = 0; i < m; ++i) {
    if (start.free(i, 0)) {
      moved_any |= fit.spline.control_points()(i, 0) != base.spline.control_points()(i, 0);
    } else {
      EXPECT_EQ(fit.spline.control_points()(i, 0), base.spline.control_points()(i, 0)) << i;
    }
  }
  EXPECT_TRUE(moved_any);
}

TEST(FitTrajectoryTest, SolverNoneInterpolatesTheReference) {
  MujocoInverseDynamics dyn(Hrp2());
  FitOptions options;
  options.solver = SolverKind::kNone;
  const JointTrajectory ref = FastElbow(1.0);
  const FitResult fit = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  EXPECT_EQ(fit.stats.solver, "none");
  EXPECT_NEAR(fit.stats.max_error_rad, 0.0, 1e-12);
  // the raw swing breaks the velocity limit, and the certificate says so
  EXPECT_FALSE(fit.certificate.all_met);
  EXPECT_GT(fit.certificate.joints[0].velocity.ratio, 1.0);
}

TEST(FitTrajectoryTest, OptimizedJointsDefaultToAllButTheHands) {
  JointTrajectory ref;
  ref.joint_names = {"CHEST_JOINT0", "RARM_JOINT6", "LARM_JOINT5", "LARM_JOINT6"};
  EXPECT_THAT(OptimizedJoints(ref, FitOptions{}), testing::ElementsAre("CHEST_JOINT0", "LARM_JOINT5"));
  FitOptions options;
  options.joints = {"NOPE"};
  EXPECT_THAT([&] { OptimizedJoints(ref, options); },
              testing::ThrowsMessage<std::invalid_argument>(HasSubstr("fit.joints: NOPE is not a joint")));
}

TEST(FitTrajectoryTest, BadOptionsNameTheKey) {
  MujocoInverseDynamics dyn(Hrp2());
  FitOptions options;
  options.knot_period_s = -0.2;
  EXPECT_THAT([&] { FitTrajectory(FastElbow(1.0), nullptr, Hrp2(), dyn, options); },
              testing::ThrowsMessage<std::invalid_argument>(HasSubstr("fit.knot_period_s = -0.2")));
  options = FitOptions{};
  options.limits.velocity_scale = -0.8;
  EXPECT_THAT([&] { FitTrajectory(FastElbow(1.0), nullptr, Hrp2(), dyn, options); },
              testing::ThrowsMessage<std::invalid_argument>(HasSubstr("fit.limits.velocity.scale = -0.8")));
}

}  // namespace
}  // namespace odori
