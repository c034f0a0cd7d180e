#include "spline/span_polynomial.h"

#include <random>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "spline/random_spline.h"

namespace odori {
namespace {

using ::testing::HasSubstr;

constexpr double kTolerance = 1e-12;

TEST(SpanPolynomialTest, MatchesSplineEvaluation) {
  std::mt19937 rng(11);
  const double period = 0.2;
  const CubicSpline s = testing::RandomSpline(&rng, 14, 2, period, -0.4);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int j = 0; j < s.num_joints(); ++j) {
    for (int k = 0; k < s.num_spans(); ++k) {
      const SpanPolynomial poly = SpanCoefficients(s, j, k);
      for (int n = 0; n < 20; ++n) {
        const double u = unit(rng);
        const double t = s.t0_s() + (k + u) * period;
        EXPECT_NEAR(poly.Value(u), s.Value(j, t), kTolerance);
        EXPECT_NEAR(poly.DerivativeU(u) / period, s.Velocity(j, t), kTolerance / period);
        EXPECT_NEAR(poly.SecondDerivativeU(u) / (period * period), s.Acceleration(j, t),
                    kTolerance / (period * period));
      }
    }
  }
}

TEST(SpanPolynomialTest, CoefficientsOfKnownPoints) {
  // a single unit control point p1 = 1: q(u) = (3u^3 - 6u^2 + 4) / 6
  const SpanPolynomial poly = SpanCoefficients(0.0, 1.0, 0.0, 0.0);
  EXPECT_NEAR(poly.c0, 4.0 / 6.0, kTolerance);
  EXPECT_NEAR(poly.c1, 0.0, kTolerance);
  EXPECT_NEAR(poly.c2, -1.0, kTolerance);
  EXPECT_NEAR(poly.c3, 0.5, kTolerance);
}

TEST(SpanPolynomialTest, RejectsBadIndices) {
  std::mt19937 rng(12);
  const CubicSpline s = testing::RandomSpline(&rng, 6, 1, 0.2);
  EXPECT_THROW(SpanCoefficients(s, 0, 3), std::out_of_range);
  try {
    SpanCoefficients(s, 1, 0);
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_THAT(e.what(), HasSubstr("joint index 1 outside [0, 1)"));
  }
  try {
    SpanCoefficients(s, 0, -1);
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_THAT(e.what(), HasSubstr("span -1 outside [0, 3)"));
  }
}

}  // namespace
}  // namespace odori
