#include "spline/cubic_spline.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "spline/basis.h"
#include "spline/random_spline.h"

namespace odori {
namespace {

using ::testing::HasSubstr;

constexpr double kTolerance = 1e-12;        // pure arithmetic on O(1) numbers
constexpr double kDerivTolerance = 1e-10;   // q̈ carries 1/T^2 = 25
constexpr double kFiniteDiffStep = 1e-6;    // [s]
constexpr double kFiniteDiffTolerance = 1e-6;

std::string ConstructorError(double t0, double period, int rows, int cols, int names) {
  try {
    std::vector<std::string> n;
    for (int i = 0; i < names; ++i) n.push_back("J" + std::to_string(i));
    CubicSpline s(t0, period, n, Eigen::MatrixXd::Zero(rows, cols));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(CubicSplineTest, ConstructorRejectsBadInput) {
  EXPECT_THAT(ConstructorError(0.0, 0.0, 5, 1, 1), HasSubstr("knot_period_s = 0 must be finite and > 0"));
  EXPECT_THAT(ConstructorError(0.0, -0.2, 5, 1, 1), HasSubstr("knot_period_s = -0.2"));
  EXPECT_THAT(ConstructorError(NAN, 0.2, 5, 1, 1), HasSubstr("t0_s = nan must be finite"));
  EXPECT_THAT(ConstructorError(0.0, 0.2, 3, 1, 1), HasSubstr("3 control points; a cubic spline needs at least 4"));
  EXPECT_THAT(ConstructorError(0.0, 0.2, 5, 2, 1), HasSubstr("2 control point columns but 1 joint names"));
  EXPECT_EQ(ConstructorError(0.0, 0.2, 4, 2, 2), "");
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(5, 1);
  p(3, 0) = INFINITY;
  try {
    CubicSpline s(0.0, 0.2, {"RARM_JOINT0"}, p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("control point 3 of joint RARM_JOINT0 = inf must be finite"));
  }
}

TEST(CubicSplineTest, AccessorsAndJointIndex) {
  std::mt19937 rng(1);
  const CubicSpline s = testing::RandomSpline(&rng, 9, 3, 0.2, 1.5);
  EXPECT_EQ(s.num_control_points(), 9);
  EXPECT_EQ(s.num_spans(), 6);
  EXPECT_EQ(s.num_joints(), 3);
  EXPECT_NEAR(s.end_time_s(), 1.5 + 6 * 0.2, kTolerance);
  EXPECT_EQ(s.JointIndex("J2"), 2);
  EXPECT_EQ(s.JointIndex("NOPE"), -1);
}

// thesis eqs. (3.12)-(3.19) at the begin and middle of every span
TEST(CubicSplineTest, BeginAndMiddleFormulasHold) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    const double period = std::uniform_real_distribution<double>(0.05, 0.5)(rng);
    const CubicSpline s = testing::RandomSpline(&rng, 12, 2, period, 0.3);
    const Eigen::MatrixXd& p = s.control_points();
    for (int j = 0; j < 2; ++j) {
      for (int k = 0; k < s.num_spans(); ++k) {
        const double p0 = p(k, j), p1 = p(k + 1, j), p2 = p(k + 2, j), p3 = p(k + 3, j);
        const double t_begin = s.t0_s() + k * period;
        const double t_middle = t_begin + 0.5 * period;
        const double scale = 1.0 / (period * period);
        // (3.16), (3.17): begin of the span
        EXPECT_NEAR(s.Velocity(j, t_begin), (p2 - p0) / (2 * period), kDerivTolerance / period);
        EXPECT_NEAR(s.Acceleration(j, t_begin), (p2 - 2 * p1 + p0) * scale, kDerivTolerance * scale);
        // (3.18), (3.19): middle of the span
        EXPECT_NEAR(s.Velocity(j, t_middle), (p3 + 5 * p2 - 5 * p1 - p0) / (8 * period), kDerivTolerance / period);
        EXPECT_NEAR(s.Acceleration(j, t_middle), (p3 - p2 - p1 + p0) / (2 * period * period),
                    kDerivTolerance * scale);
        // (3.12)-(3.15) are the same with T = 1: basis derivatives in u
        const BasisWeights w0 = CubicBasis(0.0), wm = CubicBasis(0.5);
        const double v0 = w0.db[0] * p0 + w0.db[1] * p1 + w0.db[2] * p2 + w0.db[3] * p3;
        const double a0 = w0.ddb[0] * p0 + w0.ddb[1] * p1 + w0.ddb[2] * p2 + w0.ddb[3] * p3;
        const double vm = wm.db[0] * p0 + wm.db[1] * p1 + wm.db[2] * p2 + wm.db[3] * p3;
        const double am = wm.ddb[0] * p0 + wm.ddb[1] * p1 + wm.ddb[2] * p2 + wm.ddb[3] * p3;
        EXPECT_NEAR(v0, (p2 - p0) / 2, kTolerance);
        EXPECT_NEAR(a0, p2 - 2 * p1 + p0, kTolerance);
        EXPECT_NEAR(vm, (p3 + 5 * p2 - 5 * p1 - p0) / 8, kTolerance);
        EXPECT_NEAR(am, (p3 - p2 - p1 + p0) / 2, kTolerance);
      }
    }
  }
}

TEST(CubicSplineTest, BasisIsPartitionOfUnity) {
  for (int n = 0; n <= 100; ++n) {
    const BasisWeights w = CubicBasis(n / 100.0);
    EXPECT_NEAR(w.b[0] + w.b[1] + w.b[2] + w.b[3], 1.0, kTolerance);
    EXPECT_NEAR(w.db[0] + w.db[1] + w.db[2] + w.db[3], 0.0, kTolerance);
    EXPECT_NEAR(w.ddb[0] + w.ddb[1] + w.ddb[2] + w.ddb[3], 0.0, kTolerance);
    for (double b : w.b) EXPECT_GE(b, 0.0);
  }
}

TEST(CubicSplineTest, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(3);
  const CubicSpline s = testing::RandomSpline(&rng, 15, 1, 0.2);
  std::uniform_real_distribution<double> time(0.01, s.end_time_s() - 0.01);
  for (int n = 0; n < 200; ++n) {
    const double t = time(rng);
    const double h = kFiniteDiffStep;
    const double fd_v = (s.Value(0, t + h) - s.Value(0, t - h)) / (2 * h);
    const double fd_a = (s.Velocity(0, t + h) - s.Velocity(0, t - h)) / (2 * h);
    EXPECT_NEAR(s.Velocity(0, t), fd_v, kFiniteDiffTolerance * 10);
    EXPECT_NEAR(s.Acceleration(0, t), fd_a, kFiniteDiffTolerance * 1e3);
  }
}

TEST(CubicSplineTest, ContinuousAcrossKnots) {
  std::mt19937 rng(4);
  const CubicSpline s = testing::RandomSpline(&rng, 10, 1, 0.2);
  const Eigen::MatrixXd& p = s.control_points();
  for (int k = 1; k < s.num_spans(); ++k) {
    // the value at knot k from span k-1 at u = 1 equals (p_k + 4 p_{k+1} + p_{k+2}) / 6 from span k at u = 0
    const BasisWeights w1 = CubicBasis(1.0);
    const double left = w1.b[0] * p(k - 1, 0) + w1.b[1] * p(k, 0) + w1.b[2] * p(k + 1, 0) + w1.b[3] * p(k + 2, 0);
    EXPECT_NEAR(left, s.Value(0, s.t0_s() + k * 0.2), kTolerance);
    const double left_v =
        (w1.db[0] * p(k - 1, 0) + w1.db[1] * p(k, 0) + w1.db[2] * p(k + 1, 0) + w1.db[3] * p(k + 2, 0)) / 0.2;
    EXPECT_NEAR(left_v, s.Velocity(0, s.t0_s() + k * 0.2), kDerivTolerance);
    const double left_a =
        (w1.ddb[0] * p(k - 1, 0) + w1.ddb[1] * p(k, 0) + w1.ddb[2] * p(k + 1, 0) + w1.ddb[3] * p(k + 2, 0)) / 0.04;
    EXPECT_NEAR(left_a, s.Acceleration(0, s.t0_s() + k * 0.2), kDerivTolerance * 25);
  }
}

TEST(CubicSplineTest, TiedEndsHaveZeroVelocityAndAccelerationAndClamp) {
  std::mt19937 rng(5);
  const CubicSpline s = testing::RandomSpline(&rng, 10, 1, 0.2, 0.0, 1.0, /*tie_ends=*/true);
  const double p0 = s.control_points()(0, 0), pm = s.control_points()(9, 0);
  EXPECT_NEAR(s.Value(0, 0.0), p0, kTolerance);
  EXPECT_NEAR(s.Value(0, s.end_time_s()), pm, kTolerance);
  EXPECT_NEAR(s.Velocity(0, 0.0), 0.0, kTolerance);
  EXPECT_NEAR(s.Acceleration(0, 0.0), 0.0, kTolerance);
  EXPECT_NEAR(s.Velocity(0, s.end_time_s()), 0.0, kTolerance);
  EXPECT_NEAR(s.Acceleration(0, s.end_time_s()), 0.0, kTolerance);
  // outside the spline, time clamps to the ends
  EXPECT_EQ(s.Value(0, -5.0), s.Value(0, 0.0));
  EXPECT_EQ(s.Value(0, s.end_time_s() + 5.0), s.Value(0, s.end_time_s()));
}

TEST(CubicSplineTest, LocateSpanConventions) {
  // interior knots belong to the span that starts there; the end to the last
  SpanLocation loc = LocateSpan(1.0, 0.25, 4, 1.5);
  EXPECT_EQ(loc.span, 2);
  EXPECT_NEAR(loc.u, 0.0, kTolerance);
  loc = LocateSpan(1.0, 0.25, 4, 2.0);
  EXPECT_EQ(loc.span, 3);
  EXPECT_EQ(loc.u, 1.0);
  loc = LocateSpan(1.0, 0.25, 4, 0.0);
  EXPECT_EQ(loc.span, 0);
  EXPECT_EQ(loc.u, 0.0);
  loc = LocateSpan(1.0, 0.25, 4, 1.6);
  EXPECT_EQ(loc.span, 2);
  EXPECT_NEAR(loc.u, 0.4, kTolerance);
}

}  // namespace
}  // namespace odori
