// The interior-point fit (solver ipopt) against independent solutions, and
// against alm on the same problems.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <random>

#include <Eigen/Dense>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fit/fit.h"
#include "dense_qp.h"
#include "fit_test_util.h"
#include "motion/retarget.h"
#include "robot/mujoco_inverse_dynamics.h"
#include "spline/basis.h"
#include "spline/subdivide.h"

namespace odori {
namespace {

using fit_test::Hrp2;
using fit_test::MakeReference;

using fit_test::FastElbow;
using fit_test::FitCost;
using ::testing::HasSubstr;
using ::testing::Not;

TEST(IpoptFitTest, ExactVelocityHoldsBetweenTheKnotsAndMatchesAlm) {
  // exact mode: the interior maximum (Bernstein form) is a nonlinear
  // constraint; both solvers solve the same problem, so their optima agree
  const JointTrajectory ref = FastElbow(2.0);
  FitOptions options;
  options.limits.velocity_scale = 0.8;
  options.limits.torque_scale.reset();
  options.limits.collision_margin_m.reset();
  MujocoInverseDynamics dyn(Hrp2());
  options.solver = SolverKind::kIpopt;
  const FitResult ipopt = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  options.solver = SolverKind::kAlm;
  const FitResult alm = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  ASSERT_TRUE(ipopt.infeasible.empty()) << ipopt.infeasible.front();
  EXPECT_TRUE(ipopt.stats.converged) << ipopt.stats.message;
  EXPECT_TRUE(ipopt.certificate.all_met);
  const JointCertificate& jc = ipopt.certificate.joints.front();
  EXPECT_LE(jc.velocity.ratio, 1.0 + 1e-9);
  EXPECT_GT(jc.velocity.ratio, 0.999);  // the limit binds
  const double cost_ipopt = FitCost(ref, ipopt.spline), cost_alm = FitCost(ref, alm.spline);
  EXPECT_NEAR(cost_ipopt, cost_alm, 1e-4 * cost_alm);
}

TEST(IpoptFitTest, UnreachableWindowIsInfeasibleWithJointTimeAndExcess) {
  // as alm's: only control points 10..12 may move, between two fixed
  // plateaus 2.1 rad apart, too far for the velocity limit
  MujocoInverseDynamics dyn(Hrp2());
  const JointTrajectory ref = MakeReference({"RARM_JOINT3"}, 4.0, [](int, double t) { return t < 2.0 ? -0.1 : -2.2; });
  Eigen::MatrixXd cp(23, 1);
  for (int i = 0; i < 23; ++i) cp(i, 0) = i <= 9 ? -0.1 : -2.2;
  FitStart start{CubicSpline(0.0, 0.2, {"RARM_JOINT3"}, cp),
                 Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(23, 1, false)};
  for (int i = 10; i <= 12; ++i) start.free(i, 0) = true;
  FitOptions options;
  options.solver = SolverKind::kIpopt;
  options.limits.torque_scale.reset();
  options.limits.velocity_scale = 0.8;
  const FitResult fit = FitTrajectory(ref, nullptr, Hrp2(), dyn, options, &start);
  ASSERT_FALSE(fit.infeasible.empty());
  EXPECT_THAT(fit.infeasible[0], testing::HasSubstr("infeasible: RARM_JOINT3 at t="));
  EXPECT_THAT(fit.infeasible[0], testing::HasSubstr("velocity"));
  EXPECT_THAT(fit.infeasible[0], testing::HasSubstr("exceeds the limit"));
  EXPECT_FALSE(fit.stats.converged);
  EXPECT_FALSE(fit.certificate.all_met);
}

const JointTrajectory& SalsaLeadWindow() {
  static const JointTrajectory* ref = [] {
    RetargetOptions options;
    options.trim_start_s = 0.05;  // the CMU lead-in frames (mocap README)
    JointTrajectory full = RetargetFile("../shared/mocap/cmu_60_12_salsa_lead.bvh", Hrp2(), options).trajectory;
    const int n = 3 * static_cast<int>(full.rate_hz) + 1;  // the first 3 s
    full.angles = Eigen::MatrixXd(full.angles.topRows(n));
    return new JointTrajectory(full);
  }();
  return *ref;
}

double Objective(const JointTrajectory& ref, const FitResult& fit, const FitOptions& options) {
  double sum = 0.0;
  for (const std::string& name : OptimizedJoints(ref, options)) {
    const int col = ref.JointIndex(name), j = fit.spline.JointIndex(name);
    for (int n = 0; n < ref.num_samples(); ++n) {
      const double e = fit.spline.Value(j, ref.time(n)) - ref.angles(n, col);
      sum += e * e;
    }
  }
  return sum;
}

// ipopt on the salsa lead window at velocity 0.8 and torque `torque`
// (none: off), the collision limit on or off
FitOptions WindowOptions(std::optional<double> torque, bool collision) {
  FitOptions options;
  options.solver = SolverKind::kIpopt;
  options.limits.velocity_scale = 0.8;
  options.limits.torque_scale = torque;
  if (!collision) options.limits.collision_margin_m.reset();
  return options;
}

TEST(IpoptFitTest, SolvesTheJointsOfAnUncoupledPassApartAtTheirOwnOptima) {
  // velocity alone ties no joint to another: the pass is solved one joint
  // at a time, each joint ends where a fit of that joint alone ends, and
  // the pass counts the iterations of its longest part
  const JointTrajectory& ref = SalsaLeadWindow();
  const FitOptions options = WindowOptions(std::nullopt, false);
  MujocoInverseDynamics dyn(Hrp2());
  const FitResult all = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  ASSERT_TRUE(all.infeasible.empty()) << all.infeasible.front();
  EXPECT_TRUE(all.stats.converged) << all.stats.message;
  // one part per optimized joint: all 16 but the two hands
  EXPECT_THAT(all.stats.message, HasSubstr("16 parts: 16 Solve_Succeeded"));
  double binding = 0.0;  // the limit must bind somewhere, or equal optima show little
  int longest = 0, total = 0, fitted = 0;
  for (const std::string& joint : all.spline.joint_names()) {
    if (joint == "RARM_JOINT6" || joint == "LARM_JOINT6") continue;  // the hands
    FitOptions alone = options;
    alone.joints = {joint};
    const FitResult one = FitTrajectory(ref, nullptr, Hrp2(), dyn, alone);
    ASSERT_TRUE(one.stats.converged) << joint << ": " << one.stats.message;
    ++fitted;
    longest = std::max(longest, one.stats.inner_iterations);
    total += one.stats.inner_iterations;
    for (const JointCertificate& jc : one.certificate.joints)
      if (jc.joint == joint) binding = std::max(binding, jc.velocity.ratio);
    const auto column = [&](const CubicSpline& s) {
      const auto& names = s.joint_names();
      return s.control_points().col(std::find(names.begin(), names.end(), joint) - names.begin());
    };
    EXPECT_LE((column(all.spline) - column(one.spline)).lpNorm<Eigen::Infinity>(), 1e-12) << joint;
  }
  EXPECT_EQ(fitted, 16);
  EXPECT_GT(binding, 0.999);
  // each pass counts its longest part, not their sum
  EXPECT_GE(all.stats.inner_iterations, longest);
  EXPECT_LT(all.stats.inner_iterations, total);
}

TEST(IpoptFitTest, ScreenedOutSpanRowsJoinWhenTheFitBreaksThem) {
  // a cold fit leaves out the velocity and acceleration rows far from their
  // limits at the start; the first pass breaks some of them, so a second
  // pass solves with them in, and ends at alm's optimum, which screens none
  const JointTrajectory& ref = SalsaLeadWindow();
  FitOptions options = WindowOptions(std::nullopt, false);
  MujocoInverseDynamics dyn(Hrp2());
  const FitResult ipopt = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  options.solver = SolverKind::kAlm;
  const FitResult alm = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  ASSERT_TRUE(ipopt.infeasible.empty()) << ipopt.infeasible.front();
  EXPECT_TRUE(ipopt.stats.converged) << ipopt.stats.message;
  EXPECT_EQ(ipopt.stats.outer_iterations, 2) << ipopt.stats.message;
  EXPECT_TRUE(ipopt.certificate.all_met);
  const double cost_ipopt = Objective(ref, ipopt, options), cost_alm = Objective(ref, alm, options);
  EXPECT_NEAR(cost_ipopt, cost_alm, 1e-4 * cost_alm);
}

// A refit's start at `spline` with every control point free, and `options`
// at its knot period
FitStart EveryPointFree(const CubicSpline& spline, FitOptions* options) {
  FitStart start;
  start.spline = spline;
  start.free = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(spline.num_control_points(),
                                                                          spline.num_joints(), true);
  options->knot_period_s = spline.knot_period_s();
  return start;
}

TEST(IpoptFitTest, ARefitsSplitRowsEndNearAlmsExactOptimum) {
  // a refit states the interior velocity limits as rows split at the
  // spans' vertices (linear, met by its start): on the subdivided salsa
  // lead window with every control point free it ends certified, below
  // its start, and near the objective of alm, whose interior rows are exact
  const JointTrajectory& ref = SalsaLeadWindow();
  FitOptions options = WindowOptions(std::nullopt, false);
  MujocoInverseDynamics dyn(Hrp2());
  const FitResult base = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  ASSERT_TRUE(base.certificate.all_met);
  const FitStart start = EveryPointFree(Subdivide(base.spline), &options);
  const FitResult ipopt = FitTrajectory(ref, nullptr, Hrp2(), dyn, options, &start);
  options.solver = SolverKind::kAlm;
  const FitResult alm = FitTrajectory(ref, nullptr, Hrp2(), dyn, options, &start);
  ASSERT_TRUE(ipopt.infeasible.empty()) << ipopt.infeasible.front();
  EXPECT_TRUE(ipopt.stats.converged) << ipopt.stats.message;
  EXPECT_TRUE(ipopt.certificate.all_met);
  EXPECT_TRUE(alm.certificate.all_met);
  double velocity = 0.0;  // the limit binds
  for (const JointCertificate& jc : ipopt.certificate.joints) velocity = std::max(velocity, jc.velocity.ratio);
  EXPECT_GT(velocity, 0.999);
  const double a = Objective(ref, alm, options), b = Objective(ref, ipopt, options);
  EXPECT_LT(b, Objective(ref, base, options));
  // at or above the exact optimum, within the 0.5% (2026-12-21:
  // 184.886 against 184.468, 0.23%: the splits' fixed point lies above it)
  EXPECT_GE(b, a * (1.0 - 1e-6));
  EXPECT_LT(b, 1.005 * a);
}

TEST(IpoptFitTest, ARefitStopsWhereItsObjectiveSettles) {
  // a refit with torque and collision rows stops at IPOPT's acceptable
  // point: certified, and as close to the objective as a refit that runs
  // on to IPOPT's tol or StallWatch (acceptable_iter 0 through
  // ODORI_IPOPT_OPTIONS turns the rule off). What it saves is measured on
  // whole clips, where passes do not reach tol (README, solver bench); on
  // this window both end near 192.6 in 143-149 iterations.
  const JointTrajectory& ref = SalsaLeadWindow();
  FitOptions options = WindowOptions(0.6, true);
  MujocoInverseDynamics dyn(Hrp2());
  const FitResult base = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  ASSERT_TRUE(base.certificate.all_met);
  const FitStart start = EveryPointFree(Subdivide(base.spline), &options);
  const FitResult acceptable = FitTrajectory(ref, nullptr, Hrp2(), dyn, options, &start);
  const std::string file = ::testing::TempDir() + "/no_acceptable_point.opt";
  std::FILE* f = std::fopen(file.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("acceptable_iter 0\n", f);
  std::fclose(f);
  ::setenv("ODORI_IPOPT_OPTIONS", file.c_str(), 1);
  const FitResult stalled = FitTrajectory(ref, nullptr, Hrp2(), dyn, options, &start);
  ::unsetenv("ODORI_IPOPT_OPTIONS");
  ASSERT_TRUE(acceptable.infeasible.empty()) << acceptable.infeasible.front();
  EXPECT_TRUE(acceptable.certificate.all_met);
  EXPECT_TRUE(stalled.certificate.all_met);
  EXPECT_THAT(acceptable.stats.message, HasSubstr("Solved_To_Acceptable_Level"));
  EXPECT_THAT(stalled.stats.message, Not(HasSubstr("Solved_To_Acceptable_Level")));
  const double a = Objective(ref, acceptable, options), b = Objective(ref, stalled, options);
  EXPECT_NEAR(a, b, 1e-4 * b);
  EXPECT_LT(a, Objective(ref, base, options));
}

TEST(IpoptFitTest, SolvesAPassWithTorqueRowsAsOne) {
  // a torque row reads every joint of its chain: the torque pass is one NLP
  const JointTrajectory& ref = SalsaLeadWindow();
  const FitOptions options = WindowOptions(0.6, false);
  MujocoInverseDynamics dyn(Hrp2());
  const FitResult fit = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  EXPECT_TRUE(fit.stats.converged) << fit.stats.message;
  EXPECT_GE(fit.stats.outer_iterations, 2);  // the velocity pass, then the torque pass
  EXPECT_THAT(fit.stats.message, Not(HasSubstr("parts"))) << fit.stats.message;
}

TEST(IpoptFitTest, SolvesAPassWithCollisionRowsAsOne) {
  // every part would evaluate the whole collision family: a pass with
  // collision rows stays one NLP, even where no pair ties two joints
  const JointTrajectory& ref = SalsaLeadWindow();
  const FitOptions options = WindowOptions(std::nullopt, true);
  ASSERT_TRUE(options.limits.collision_margin_m.has_value());
  MujocoInverseDynamics dyn(Hrp2());
  const FitResult fit = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  EXPECT_TRUE(fit.stats.converged) << fit.stats.message;
  ASSERT_FALSE(fit.certificate.collision.pairs.empty());  // pairs were checked
  EXPECT_THAT(fit.stats.message, Not(HasSubstr("parts"))) << fit.stats.message;
}

TEST(IpoptFitTest, ReachesAlmsObjectiveOnTheSalsaLead) {
  // 3 s of the salsa lead, velocity 0.8 and torque 0.6 (so that torque
  // binds), no collision limit: the collision distances make the problem
  // nonconvex, and there the two solvers end in different local optima
  // (14 s salsa: ipopt 3.7% lower on the lead, 2.1% higher on the follow).
  // Both certified, objectives within 0.5%.
  const JointTrajectory& ref = SalsaLeadWindow();
  FitOptions options;
  options.limits.velocity_scale = 0.8;
  options.limits.torque_scale = 0.6;
  options.limits.collision_margin_m.reset();
  MujocoInverseDynamics dyn(Hrp2());
  options.solver = SolverKind::kAlm;
  const FitResult alm = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  options.solver = SolverKind::kIpopt;
  const FitResult ipopt = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  ASSERT_TRUE(ipopt.infeasible.empty()) << ipopt.infeasible.front();
  EXPECT_TRUE(ipopt.stats.converged) << ipopt.stats.message;
  EXPECT_TRUE(ipopt.certificate.all_met);
  EXPECT_TRUE(alm.certificate.all_met);
  double torque = 0.0;
  for (const JointCertificate& jc : ipopt.certificate.joints) torque = std::max(torque, jc.torque.ratio);
  EXPECT_GT(torque, 0.999);  // the torque limit binds
  const double a = Objective(ref, alm, options), b = Objective(ref, ipopt, options);
  EXPECT_NEAR(b, a, 0.005 * a);
}

}  // namespace
}  // namespace odori
