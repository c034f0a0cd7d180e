#include "fit/interpolate.h"

#include <cmath>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace odori {
namespace {

constexpr double kInterpolationTolerance = 1e-12;  // [rad]

JointTrajectory RandomTrajectory(int samples, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.3);
  JointTrajectory t;
  t.joint_names = {"A", "B"};
  t.angles.resize(samples, 2);
  for (int n = 0; n < samples; ++n)
    for (int j = 0; j < 2; ++j) t.angles(n, j) = std::sin(0.05 * n + j) + noise(rng);
  return t;
}

TEST(InterpolateSamplesTest, PassesThroughEverySampleWithZeroEndVelocity) {
  const JointTrajectory ref = RandomTrajectory(301, 7);
  const CubicSpline s = InterpolateSamples(ref);
  EXPECT_EQ(s.num_control_points(), ref.num_samples() + 2);
  EXPECT_DOUBLE_EQ(s.knot_period_s(), 1.0 / ref.rate_hz);
  for (int n = 0; n < ref.num_samples(); ++n)
    for (int j = 0; j < 2; ++j) ASSERT_NEAR(s.Value(j, ref.time(n)), ref.angles(n, j), kInterpolationTolerance) << n;
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(s.Velocity(j, s.t0_s()), 0.0, kInterpolationTolerance);
    EXPECT_NEAR(s.Velocity(j, s.end_time_s()), 0.0, kInterpolationTolerance);
  }
}

TEST(InterpolateSamplesTest, RejectsASingleSample) {
  const JointTrajectory ref = RandomTrajectory(1, 1);
  EXPECT_THAT([&] { InterpolateSamples(ref); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("at least 2 reference samples")));
}

}  // namespace
}  // namespace odori
