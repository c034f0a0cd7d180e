// The alm fit on a real clip (../shared/mocap): the configurations of the
// thesis experiments converge and are certified, and refinement helps.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fit/certificate.h"
#include "fit/fit.h"
#include "fit/refine.h"
#include "fit_test_util.h"
#include "motion/retarget.h"
#include "robot/mujoco_inverse_dynamics.h"

namespace odori {
namespace {

using fit_test::Hrp2;

constexpr double kLimitTolerance = 1e-9;  // relative, as the certificate

const JointTrajectory& SalsaLead() {
  static const JointTrajectory* ref = [] {
    RetargetOptions options;
    options.trim_start_s = 0.05;  // the CMU lead-in frames (mocap README)
    return new JointTrajectory(RetargetFile("../shared/mocap/cmu_60_12_salsa_lead.bvh", Hrp2(), options).trajectory);
  }();
  return *ref;
}

// Every limit the options enable holds on every optimized joint.
void ExpectConvergedAndCertified(const FitResult& fit, const FitOptions& options) {
  ASSERT_TRUE(fit.infeasible.empty()) << fit.infeasible.front();
  EXPECT_TRUE(fit.stats.converged) << fit.stats.message;
  const std::vector<std::string> optimized = OptimizedJoints(SalsaLead(), options);
  for (const JointCertificate& jc : fit.certificate.joints) {
    if (std::find(optimized.begin(), optimized.end(), jc.joint) == optimized.end()) continue;
    EXPECT_TRUE(jc.angle.met) << jc.joint;
    EXPECT_LE(jc.velocity.ratio, 1.0 + kLimitTolerance) << jc.joint;
    if (options.limits.acceleration_limit) {
      EXPECT_LE(jc.acceleration.ratio, 1.0 + kLimitTolerance) << jc.joint;
    }
    if (options.limits.torque_scale) {
      EXPECT_LE(jc.torque.ratio, 1.0 + kLimitTolerance) << jc.joint;
    }
  }
}

TEST(RealClipFitTest, VelocityWithAnActiveAccelerationLimitConverges) {
  // experiments/thesis/acceleration_v5_a50.yaml (thesis fig. 6.5): spans of
  // constant acceleration make the velocity parabola a line; the constraint
  // at its moving vertex jumped there and the fit ended 1.0009x over the
  // velocity limit after 30 rounds
  MujocoInverseDynamics dyn(Hrp2());
  FitOptions options;
  options.solver = SolverKind::kAlm;
  options.limits.angle_buffer_rad = 0.0;
  options.limits.velocity_scale = 1.0;
  options.limits.acceleration_limit = 50.0;
  options.limits.torque_scale.reset();
  const FitResult fit = FitTrajectory(SalsaLead(), nullptr, Hrp2(), dyn, options);
  ExpectConvergedAndCertified(fit, options);
  double acceleration = 0.0;
  for (const JointCertificate& jc : fit.certificate.joints) acceleration = std::max(acceleration, jc.acceleration.ratio);
  EXPECT_GT(acceleration, 0.99);  // the acceleration limit binds
}

TEST(RealClipFitTest, IpoptHoldsItsBestFeasibleIterateAtEveryThesisLimit) {
  // experiments/thesis/all_limits.yaml's fit (velocity 1.0, torque 1.0,
  // angle 5 deg, collision 1 cm): the torque pass's line search failed near
  // its optimum and the restoration phase ended at a worse point, with
  // neither limit binding (velocity 0.995, torque 0.984; objective 669.1
  // against 654.7). Handed back the best feasible iterate, the fit binds
  // both. (Not converged: the last pass fails the same way, and says so.)
  MujocoInverseDynamics dyn(Hrp2(), 0.001);  // as the pipeline: the replay's 1 ms step
  FitOptions options;
  options.solver = SolverKind::kIpopt;
  options.limits.torque_scale = 1.0;
  const FitResult fit = FitTrajectory(SalsaLead(), nullptr, Hrp2(), dyn, options);
  ASSERT_TRUE(fit.infeasible.empty()) << fit.infeasible.front();
  EXPECT_TRUE(fit.certificate.all_met) << ::testing::PrintToString(fit.certificate.violations);
  double velocity = 0.0, torque = 0.0;
  for (const JointCertificate& jc : fit.certificate.joints) {
    velocity = std::max(velocity, jc.velocity.ratio);
    torque = std::max(torque, jc.torque.ratio);
  }
  EXPECT_GT(velocity, 0.999);
  EXPECT_GT(torque, 0.999);
}

TEST(RealClipFitTest, ArmVelocityAndTorqueLimitsConverge) {
  // the fit benchmark's case (bench/fit_bench.cc): velocity 0.8, torque 1.0 on the arms
  MujocoInverseDynamics dyn(Hrp2());
  FitOptions options;
  options.solver = SolverKind::kAlm;
  options.joints = {"RARM_JOINT0", "RARM_JOINT1", "RARM_JOINT2", "RARM_JOINT3", "RARM_JOINT4", "RARM_JOINT5",
                    "LARM_JOINT0", "LARM_JOINT1", "LARM_JOINT2", "LARM_JOINT3", "LARM_JOINT4", "LARM_JOINT5"};
  options.limits.velocity_scale = 0.8;
  options.limits.torque_scale = 1.0;
  const FitResult fit = FitTrajectory(SalsaLead(), nullptr, Hrp2(), dyn, options);
  ExpectConvergedAndCertified(fit, options);
  EXPECT_LT(fit.stats.outer_iterations, options.max_outer_iterations);
}

}  // namespace
}  // namespace odori

namespace odori {
namespace {

TEST(RealClipFitTest, BothRefinementLevelsLowerTheDemoErrorWithTorqueLimits) {
  // builtin:demo with the default limits (velocity 1.0, torque 1.0) and two
  // levels: the refit pushes torque over (3x at level 2) and the piecewise
  // blend holds it
  MujocoInverseDynamics dyn(Hrp2());
  const RetargetResult demo = MakeDemoDance(Hrp2(), RetargetOptions());
  FitOptions options;
  options.solver = SolverKind::kAlm;
  const FitResult base = FitTrajectory(demo.trajectory, &demo.hands, Hrp2(), dyn, options);
  ASSERT_TRUE(base.certificate.all_met);
  const RefineResult refined = Refine(demo.trajectory, &demo.hands, Hrp2(), dyn, options, RefineOptions(), base);
  ASSERT_EQ(refined.levels.size(), 2u);
  double rms = base.stats.rms_error_rad;
  for (const RefineLevel& level : refined.levels) {
    EXPECT_TRUE(level.accepted) << "level " << level.level << ": " << level.note;
    EXPECT_LT(level.rms_error_after_rad, 0.95 * rms) << "level " << level.level;  // clearly lower
    rms = level.rms_error_after_rad;
  }
  EXPECT_TRUE(refined.fit.certificate.all_met);
  EXPECT_TRUE(refined.fit.infeasible.empty());
}

TEST(RealClipFitTest, BothRefinementLevelsLowerTheSalsaErrorWithTorqueLimits) {
  // the case: velocity 0.8 and torque 1.0 on every joint but the
  // hands. With torque in the refit's augmented Lagrangian, level 2 ran
  // 300 s and was rejected 1.33x over CHEST_JOINT0's torque limit.
  MujocoInverseDynamics dyn(Hrp2());
  FitOptions options;
  options.solver = SolverKind::kAlm;
  options.limits.velocity_scale = 0.8;
  // the torque blend alone (collision_fit_test covers refinement with the
  // collision limit; with it, level 2 lowers this clip's RMS by 1%, not 3%)
  options.limits.collision_margin_m.reset();
  const FitResult base = FitTrajectory(SalsaLead(), nullptr, Hrp2(), dyn, options);
  ExpectConvergedAndCertified(base, options);
  const RefineResult refined = Refine(SalsaLead(), nullptr, Hrp2(), dyn, options, RefineOptions(), base);
  ASSERT_EQ(refined.levels.size(), 2u);
  double rms = base.stats.rms_error_rad;
  for (const RefineLevel& level : refined.levels) {
    EXPECT_TRUE(level.accepted) << "level " << level.level << ": " << level.note;
    EXPECT_LT(level.rms_error_after_rad, 0.97 * rms) << "level " << level.level;  // clearly lower
    // the kinematic refit broke torque: the blend held it
    EXPECT_THAT(level.note, ::testing::HasSubstr("torque")) << "level " << level.level;
    EXPECT_THAT(level.note, ::testing::HasSubstr("blended back piece by piece")) << "level " << level.level;
    rms = level.rms_error_after_rad;
  }
  EXPECT_TRUE(refined.fit.certificate.all_met) << ::testing::PrintToString(refined.fit.certificate.violations);
  EXPECT_TRUE(refined.fit.infeasible.empty());
}

TEST(RealClipFitTest, IpoptRefitsOptimizeTorqueBesideTheCollisionRows) {
  // every default limit (torque 0.9, collision 1 cm) on the first 3 s of the
  // salsa lead, CI's --quick window: the auto refits are ipopt's, both
  // levels are kept with torque held by the refit itself (nothing blended
  // back), and every limit is certified, collision included
  JointTrajectory clip = SalsaLead();
  clip.angles = SalsaLead().angles.topRows(static_cast<int>(std::lround(3.0 * clip.rate_hz)) + 1);
  MujocoInverseDynamics dyn(Hrp2());
  const FitOptions options;  // ipopt, every default limit
  ASSERT_EQ(options.solver, SolverKind::kIpopt);
  ASSERT_TRUE(options.limits.collision_margin_m.has_value());
  const FitResult base = FitTrajectory(clip, nullptr, Hrp2(), dyn, options);
  ASSERT_TRUE(base.certificate.all_met) << ::testing::PrintToString(base.certificate.violations);
  RefineOptions refine;  // two levels, auto refits
  ASSERT_EQ(RefitSolverFor(options, refine.refit_solver), SolverKind::kIpopt);
  // the refits' own ending, not the budget's: level 2 took 956 iterations
  // in three passes (2026-12-21), next to the default budget of 1000
  refine.refit_iterations = 100000;
  const RefineResult refined = Refine(clip, nullptr, Hrp2(), dyn, options, refine, base);
  ASSERT_EQ(refined.levels.size(), 2u);
  double rms = base.stats.rms_error_rad;
  for (const RefineLevel& level : refined.levels) {
    EXPECT_TRUE(level.accepted) << "level " << level.level << ": " << level.note;
    EXPECT_EQ(level.note, "") << "level " << level.level;  // no limit broken, so no blend
    EXPECT_LT(level.rms_error_after_rad, rms) << "level " << level.level;
    rms = level.rms_error_after_rad;
  }
  EXPECT_THAT(refined.fit.stats.message, ::testing::Not(::testing::HasSubstr("Infeasible")));
  EXPECT_TRUE(refined.fit.certificate.all_met) << ::testing::PrintToString(refined.fit.certificate.violations);
  EXPECT_TRUE(refined.fit.certificate.collision.enabled);
  EXPECT_TRUE(refined.fit.certificate.collision.met) << refined.fit.certificate.collision.pair;
  EXPECT_TRUE(refined.fit.infeasible.empty());
}

}  // namespace
}  // namespace odori
