#include "fit/certificate.h"

#include <algorithm>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fit/fit.h"
#include "fit_test_util.h"
#include "motion/retarget.h"
#include "robot/mujoco_inverse_dynamics.h"

namespace odori {
namespace {

using fit_test::Hrp2;
using testing::HasSubstr;

constexpr double kRatioTolerance = 1e-9;

// A spline of one joint: constant `base` with control point i set to `bump`.
CubicSpline OneJoint(const std::string& name, double base, int i, double bump, int m = 12) {
  Eigen::MatrixXd cp = Eigen::MatrixXd::Constant(m, 1, base);
  cp(i, 0) = bump;
  return CubicSpline(0.0, 0.2, {name}, cp);
}

TEST(CertifySplineTest, ConstantPoseInsideEverythingPasses) {
  MujocoInverseDynamics dyn(Hrp2());
  const Certificate cert = CertifySpline(OneJoint("RARM_JOINT3", -1.0, 5, -1.0), Hrp2(), dyn, LimitOptions{});
  ASSERT_EQ(cert.joints.size(), 1u);
  EXPECT_TRUE(cert.all_met);
  EXPECT_TRUE(cert.violations.empty());
  EXPECT_NEAR(cert.joints[0].velocity.peak, 0.0, kRatioTolerance);
  EXPECT_GT(cert.joints[0].angle_margin_rad, 1.0);
}

TEST(CertifySplineTest, VelocityViolationNamesJointTimeAndRatio) {
  MujocoInverseDynamics dyn(Hrp2());
  // control point 5 moved by d: on span 3 it is the third control point, so
  // q̇ = d/T (-3u^2 + 2u + 1)/2 with its vertex at u = 1/3: peak 2|d|/(3T) at
  // t = (3 + 1/3) T (span 4 has the mirror peak later; the first one wins)
  const double d = -1.0, period = 0.2;
  const CubicSpline s = OneJoint("RARM_JOINT3", -1.0, 5, -1.0 + d);
  LimitOptions limits;
  limits.velocity_scale = 0.5;
  limits.torque_scale.reset();
  const Certificate cert = CertifySpline(s, Hrp2(), dyn, limits);
  const JointCertificate& jc = cert.joints[0];
  const double limit = 0.5 * Hrp2().Joint("RARM_JOINT3").velocity_limit;
  EXPECT_NEAR(jc.velocity.peak, 2.0 * std::abs(d) / (3.0 * period), 1e-12);
  EXPECT_NEAR(jc.velocity.limit, limit, 1e-12);
  EXPECT_NEAR(jc.velocity.ratio, 2.0 * std::abs(d) / (3.0 * period) / limit, 1e-12);
  EXPECT_NEAR(jc.velocity.time_s, (3.0 + 1.0 / 3.0) * period, 1e-12);
  EXPECT_FALSE(jc.velocity.met);
  EXPECT_FALSE(cert.all_met);
  ASSERT_EQ(cert.violations.size(), 1u);
  // the finding is typed: its fields are the check's, nothing is parsed
  const Violation& v = cert.violations[0];
  EXPECT_EQ(v.subject, "RARM_JOINT3");
  EXPECT_EQ(v.kind, LimitKind::kVelocity);
  EXPECT_EQ(v.peak, jc.velocity.peak);
  EXPECT_EQ(v.limit, jc.velocity.limit);
  EXPECT_EQ(v.ratio, jc.velocity.ratio);
  EXPECT_EQ(v.time_s, jc.velocity.time_s);
  EXPECT_THAT(ViolationText(v), HasSubstr("RARM_JOINT3 velocity"));
  EXPECT_THAT(ViolationText(v), HasSubstr("at t=0.667 s"));
}

TEST(CertifySplineTest, AngleOutsideTheBufferedRangeIsReported) {
  MujocoInverseDynamics dyn(Hrp2());
  const JointInfo& info = Hrp2().Joint("RARM_JOINT3");
  // all control points at the model's upper limit: inside the range, outside the buffer
  const CubicSpline s = OneJoint("RARM_JOINT3", info.range_upper, 5, info.range_upper);
  LimitOptions limits;
  const Certificate cert = CertifySpline(s, Hrp2(), dyn, limits);
  const JointCertificate& jc = cert.joints[0];
  EXPECT_FALSE(jc.angle.met);
  EXPECT_NEAR(jc.angle_margin_rad, 0.0, 1e-12);
  const double half = 0.5 * (info.range() - 2 * *limits.angle_buffer_rad);
  EXPECT_NEAR(jc.angle.ratio, (half + *limits.angle_buffer_rad) / half, 1e-12);
  ASSERT_EQ(cert.violations.size(), 1u);
  EXPECT_EQ(cert.violations[0].subject, "RARM_JOINT3");
  EXPECT_EQ(cert.violations[0].kind, LimitKind::kAngle);
  EXPECT_EQ(cert.violations[0].ratio, jc.angle.ratio);
}

TEST(CertifySplineTest, TorqueIsInverseDynamicsAtEverySample) {
  MujocoInverseDynamics dyn(Hrp2());
  // the shoulder held forward: gravity torque on RARM_JOINT0, above a tiny limit
  const CubicSpline s = OneJoint("RARM_JOINT0", -1.5, 5, -1.5);
  LimitOptions limits;
  limits.torque_scale = 0.001;
  const Certificate cert = CertifySpline(s, Hrp2(), dyn, limits);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(Hrp2().num_joints());
  q[Hrp2().JointIndex("RARM_JOINT0")] = -1.5;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  const double expected = std::abs(dyn.Compute(q, zero, zero)[Hrp2().JointIndex("RARM_JOINT0")]);
  EXPECT_NEAR(cert.joints[0].torque.peak, expected, 1e-9);
  EXPECT_NEAR(cert.joints[0].torque.limit, 0.001 * Hrp2().Joint("RARM_JOINT0").effort_limit, 1e-12);
  EXPECT_FALSE(cert.joints[0].torque.met);
  ASSERT_FALSE(cert.violations.empty());
  EXPECT_EQ(cert.violations.back().subject, "RARM_JOINT0");
  EXPECT_EQ(cert.violations.back().kind, LimitKind::kTorque);
  EXPECT_EQ(cert.violations.back().peak, cert.joints[0].torque.peak);
}

// The salsa lead's least-squares spline over its first 2 s, hands on the
// hips inside the waist: the pairs in contact at their samples are contacts
// (not bisected between them: their bound is the Lipschitz one, below the
// sampled minimum), and the pairs that stay clear are proven so between the
// samples.
TEST(CertifySplineTest, APairInContactAtItsSamplesIsAContact) {
  RetargetOptions retarget;
  retarget.trim_start_s = 0.05;  // the CMU lead-in frames (mocap README)
  JointTrajectory ref = RetargetFile("../shared/mocap/cmu_60_12_salsa_lead.bvh", Hrp2(), retarget).trajectory;
  ref.angles = Eigen::MatrixXd(ref.angles.topRows(static_cast<int>(2.0 * ref.rate_hz) + 1));
  FitOptions options;
  options.solver = SolverKind::kNone;
  MujocoInverseDynamics dyn(Hrp2());
  const FitResult fit = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  const Certificate cert = CertifySpline(fit.spline, Hrp2(), dyn, options.limits, ref.rate_hz);
  ASSERT_TRUE(cert.collision.enabled);
  EXPECT_FALSE(cert.collision.met);
  int contacts = 0, clear = 0;
  for (const PairCheck& pc : cert.collision.pairs) {
    EXPECT_LE(pc.between_samples_bound_m, pc.min_distance_m) << pc.pair;
    if (pc.min_distance_m < 0.0) {
      ++contacts;
      EXPECT_FALSE(pc.met) << pc.pair;
      EXPECT_LT(pc.between_samples_bound_m, pc.min_distance_m) << pc.pair;
      const bool reported = std::any_of(cert.violations.begin(), cert.violations.end(), [&](const Violation& v) {
        return v.subject == pc.pair && v.kind == LimitKind::kCollision && v.peak == pc.min_distance_m;
      });
      EXPECT_TRUE(reported) << pc.pair;
    } else if (pc.met) {
      ++clear;
      EXPECT_GE(pc.between_samples_bound_m, 0.0) << pc.pair;
    }
  }
  EXPECT_GT(contacts, 0);
  EXPECT_GT(clear, 0);
}

TEST(CertifySplineTest, UnknownJointIsAnError) {
  MujocoInverseDynamics dyn(Hrp2());
  EXPECT_THAT([&] { CertifySpline(OneJoint("NOT_A_JOINT", 0.0, 5, 0.0), Hrp2(), dyn, LimitOptions{}); },
              testing::ThrowsMessage<std::invalid_argument>(HasSubstr("NOT_A_JOINT")));
}

}  // namespace
}  // namespace odori
