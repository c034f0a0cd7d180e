#include "spline/sample_weights.h"

#include <random>

#include <gtest/gtest.h>

#include "spline/random_spline.h"

namespace odori {
namespace {

constexpr double kTolerance = 1e-12;
constexpr double kRateHz = 200.0;

TEST(SampleWeightsTest, MatchesPointwiseEvaluation) {
  std::mt19937 rng(41);
  const CubicSpline s = testing::RandomSpline(&rng, 25, 4, 0.2, 0.0);
  const int num_samples = static_cast<int>(s.end_time_s() * kRateHz) + 1;
  const std::vector<SampleWeight> w = ComputeSampleWeights(s, 0.0, kRateHz, num_samples);
  const Eigen::MatrixXd q = EvaluateSamples(s, w, Derivative::kValue);
  const Eigen::MatrixXd v = EvaluateSamples(s, w, Derivative::kVelocity);
  const Eigen::MatrixXd a = EvaluateSamples(s, w, Derivative::kAcceleration);
  ASSERT_EQ(q.rows(), num_samples);
  for (int n = 0; n < num_samples; ++n) {
    const double t = n / kRateHz;
    for (int j = 0; j < 4; ++j) {
      EXPECT_NEAR(q(n, j), s.Value(j, t), kTolerance);
      EXPECT_NEAR(v(n, j), s.Velocity(j, t), kTolerance * 10);
      EXPECT_NEAR(a(n, j), s.Acceleration(j, t), kTolerance * 100);
    }
  }
  // 40 frames per 0.2 s span; the last frame sits at the end of the last span
  EXPECT_EQ(w[40].span, 1);
  EXPECT_EQ(w.back().span, s.num_spans() - 1);
  EXPECT_EQ(w.back().u, 1.0);
}

}  // namespace
}  // namespace odori
