#include "signal/zero_crossings.h"

#include <gtest/gtest.h>

namespace odori {
namespace {

constexpr double kTolerance = 1e-12;

TEST(ZeroCrossingsTest, InterpolatesBetweenSamples) {
  // y = -(n - 2.5)^2: velocity -2 (n - 2.5) crosses zero at n = 2.5
  Eigen::VectorXd y(6);
  for (int n = 0; n < 6; ++n) y(n) = -(n - 2.5) * (n - 2.5);
  const std::vector<double> c = VelocityZeroCrossings(y, 10.0, 1.0);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0], 1.0 + 2.5 / 10.0, kTolerance);
}

TEST(ZeroCrossingsTest, PlateausCountOnce) {
  // up, flat, down: one maximum; up, flat, up: none
  Eigen::VectorXd peak(7), step(7);
  peak << 0, 1, 2, 2, 2, 1, 0;
  step << 0, 1, 2, 2, 2, 3, 4;
  EXPECT_EQ(VelocityZeroCrossings(peak, 200.0).size(), 1u);
  EXPECT_EQ(VelocityZeroCrossings(step, 200.0).size(), 0u);
  EXPECT_TRUE(VelocityZeroCrossings(Eigen::VectorXd::Zero(5), 200.0).empty());
  EXPECT_TRUE(VelocityZeroCrossings(Eigen::VectorXd(), 200.0).empty());
}

TEST(ZeroCrossingsTest, CentralDifference) {
  Eigen::VectorXd y(4);
  y << 0, 1, 4, 9;
  const Eigen::VectorXd v = CentralDifference(y, 2.0);
  EXPECT_NEAR(v(0), 2.0, kTolerance);
  EXPECT_NEAR(v(1), 4.0, kTolerance);
  EXPECT_NEAR(v(2), 8.0, kTolerance);
  EXPECT_NEAR(v(3), 10.0, kTolerance);
}

}  // namespace
}  // namespace odori
