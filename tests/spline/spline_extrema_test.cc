#include "spline/spline_extrema.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "spline/random_spline.h"
#include "spline/span_polynomial.h"

namespace odori {
namespace {

constexpr double kDenseRateHz = 100e3;   // the reference sampling
constexpr double kPeakTolerance = 1e-9;  // exact peak vs 100 kHz sampling [rad/s]
constexpr double kTolerance = 1e-12;
// 100 kHz sampling misses a velocity peak by up to |jerk| dt^2 / 8, so the
// 1e-9 comparison needs |jerk| <= 80 rad/s^3: smooth splines whose control
// points step at most 0.08 rad per T = 0.2 s (|jerk| <= 60 rad/s^3).
constexpr double kSmoothStep = 0.08;   // [rad]
constexpr double kArmAmplitude = 0.5;  // [rad]

// Largest |d^3 q/dt^3| (constant per span) and |q̈| of joint 0.
double MaxJerk(const CubicSpline& s) {
  double jerk = 0.0;
  for (int k = 0; k < s.num_spans(); ++k) {
    const SpanPolynomial poly = SpanCoefficients(s, 0, k);
    jerk = std::max(jerk, std::abs(6.0 * poly.c3) / std::pow(s.knot_period_s(), 3));
  }
  return jerk;
}

// max |f| over a dense grid of every span (both ends included)
template <typename F>
double DenseMax(const CubicSpline& s, F f, double* at) {
  const int n = static_cast<int>(std::ceil((s.end_time_s() - s.t0_s()) * kDenseRateHz));
  double best = -1.0;
  for (int i = 0; i <= n; ++i) {
    const double t = std::min(s.t0_s() + i / kDenseRateHz, s.end_time_s());
    const double v = std::abs(f(t));
    if (v > best) {
      best = v;
      *at = t;
    }
  }
  return best;
}

TEST(SplineExtremaTest, ExactVelocityPeakMatchesDenseSampling) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 20; ++trial) {
    const CubicSpline s = testing::RandomWalkSpline(&rng, 12, 0.2, kSmoothStep, 0.1 * trial);
    ASSERT_LE(MaxJerk(s) * std::pow(1.0 / kDenseRateHz, 2) / 8.0, kPeakTolerance);
    const Peak exact = VelocityPeak(s, 0);
    double at = 0.0;
    const double dense = DenseMax(s, [&](double t) { return s.Velocity(0, t); }, &at);
    // the true maximum is never below a sample, and the samples come within 1e-9
    EXPECT_GE(exact.magnitude, dense - kTolerance);
    EXPECT_NEAR(exact.magnitude, dense, kPeakTolerance) << "trial " << trial;
    EXPECT_NEAR(exact.time_s, at, 2.0 / kDenseRateHz + 1e-3);
    EXPECT_NEAR(std::abs(s.Velocity(0, exact.time_s)), exact.magnitude, kTolerance * 10);
  }
}

// Wilder splines (+-2 rad per control point): the sampled maximum trails the
// exact one by at most the sampling error bound jerk dt^2 / 8, never exceeds it.
TEST(SplineExtremaTest, ExactVelocityPeakWithinSamplingBoundOfWildSplines) {
  std::mt19937 rng(24);
  const double dt = 1.0 / kDenseRateHz;
  for (int trial = 0; trial < 10; ++trial) {
    const CubicSpline s = testing::RandomSpline(&rng, 12, 1, 0.2, 0.0, 2.0);
    const Peak exact = VelocityPeak(s, 0);
    double at = 0.0;
    const double dense = DenseMax(s, [&](double t) { return s.Velocity(0, t); }, &at);
    EXPECT_GE(exact.magnitude, dense - kTolerance);
    EXPECT_LE(exact.magnitude - dense, MaxJerk(s) * dt * dt / 8.0 + kTolerance);
  }
}

TEST(SplineExtremaTest, VertexPeakAboveBeginAndMiddle) {
  // p = {0, 0, 1, 0}: q̇(u) = (-3u^2 + 2u + 1)/2 peaks at u = 1/3 with 2/3,
  // above begin (1/2) and middle (5/8): the thesis's overshoot mechanism
  const CubicSpline s(0.0, 1.0, {"J"}, (Eigen::MatrixXd(4, 1) << 0, 0, 1, 0).finished());
  const Peak peak = SpanVelocityPeak(s, 0, 0);
  EXPECT_NEAR(peak.u, 1.0 / 3.0, kTolerance);
  EXPECT_NEAR(peak.value, 2.0 / 3.0, kTolerance);
  EXPECT_NEAR(peak.time_s, 1.0 / 3.0, kTolerance);
}

TEST(SplineExtremaTest, AccelerationPeakAtKnotsMatchesDenseSampling) {
  std::mt19937 rng(22);
  for (int trial = 0; trial < 10; ++trial) {
    const CubicSpline s = testing::RandomSpline(&rng, 10, 1, 0.2);
    const Peak exact = AccelerationPeak(s, 0);
    double at = 0.0;
    const double dense = DenseMax(s, [&](double t) { return s.Acceleration(0, t); }, &at);
    // knots lie on the dense grid, so the two agree to rounding
    EXPECT_NEAR(exact.magnitude, dense, kPeakTolerance);
    EXPECT_TRUE(exact.u == 0.0 || exact.u == 1.0);
  }
}

TEST(SplineExtremaTest, ValueRangeMatchesDenseSampling) {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 10; ++trial) {
    const CubicSpline s = testing::RandomSpline(&rng, 10, 1, 0.2, 0.0, kArmAmplitude);
    const ValueRange range = SplineValueRange(s, 0);
    double lo = 1e300, hi = -1e300;
    const int n = static_cast<int>((s.end_time_s() - s.t0_s()) * kDenseRateHz);
    for (int i = 0; i <= n; ++i) {
      const double q = s.Value(0, s.t0_s() + i / kDenseRateHz);
      lo = std::min(lo, q);
      hi = std::max(hi, q);
    }
    EXPECT_LE(range.min, lo + kTolerance);
    EXPECT_GE(range.max, hi - kTolerance);
    EXPECT_NEAR(range.min, lo, kPeakTolerance);
    EXPECT_NEAR(range.max, hi, kPeakTolerance);
    EXPECT_NEAR(s.Value(0, range.min_time_s), range.min, kTolerance);
    EXPECT_NEAR(s.Value(0, range.max_time_s), range.max, kTolerance);
  }
}

TEST(SplineExtremaTest, ConstantSplineHasZeroPeaks) {
  const CubicSpline s(0.0, 0.2, {"J"}, Eigen::MatrixXd::Constant(6, 1, 0.3));
  EXPECT_EQ(VelocityPeak(s, 0).magnitude, 0.0);
  EXPECT_EQ(AccelerationPeak(s, 0).magnitude, 0.0);
  const ValueRange r = SplineValueRange(s, 0);
  EXPECT_NEAR(r.min, 0.3, kTolerance);
  EXPECT_NEAR(r.max, 0.3, kTolerance);
}

}  // namespace
}  // namespace odori
