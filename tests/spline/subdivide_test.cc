#include "spline/subdivide.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "spline/random_spline.h"

namespace odori {
namespace {

constexpr int kNumRandomTimes = 10000;
constexpr double kTolerance = 1e-12;  // q [rad], q̇ [rad/s], q̈ [rad/s^2]

TEST(SubdivideTest, SameCurveAtRandomTimes) {
  std::mt19937 rng(31);
  const CubicSpline coarse = testing::RandomSpline(&rng, 20, 3, 0.2, 0.35);
  const CubicSpline fine = Subdivide(coarse);
  const CubicSpline finer = Subdivide(fine);
  EXPECT_EQ(fine.num_control_points(), 2 * 20 - 3);
  EXPECT_EQ(fine.knot_period_s(), 0.1);
  EXPECT_EQ(fine.t0_s(), coarse.t0_s());
  EXPECT_NEAR(fine.end_time_s(), coarse.end_time_s(), kTolerance);
  EXPECT_EQ(fine.joint_names(), coarse.joint_names());
  std::uniform_real_distribution<double> time(coarse.t0_s(), coarse.end_time_s());
  double worst_q = 0.0, worst_v = 0.0, worst_a = 0.0;
  for (int n = 0; n < kNumRandomTimes; ++n) {
    const double t = time(rng);
    for (int j = 0; j < 3; ++j) {
      worst_q = std::max(worst_q, std::abs(fine.Value(j, t) - coarse.Value(j, t)));
      worst_v = std::max(worst_v, std::abs(fine.Velocity(j, t) - coarse.Velocity(j, t)));
      worst_a = std::max(worst_a, std::abs(fine.Acceleration(j, t) - coarse.Acceleration(j, t)));
      worst_q = std::max(worst_q, std::abs(finer.Value(j, t) - coarse.Value(j, t)));
      worst_v = std::max(worst_v, std::abs(finer.Velocity(j, t) - coarse.Velocity(j, t)));
      worst_a = std::max(worst_a, std::abs(finer.Acceleration(j, t) - coarse.Acceleration(j, t)));
    }
  }
  EXPECT_LE(worst_q, kTolerance);
  EXPECT_LE(worst_v, kTolerance);
  EXPECT_LE(worst_a, kTolerance);
}

TEST(SubdivideTest, MaskRules) {
  // thesis eq. (5.27): the two-point and the three-point rule
  const CubicSpline s(0.0, 0.2, {"J"}, (Eigen::MatrixXd(5, 1) << 1, 2, 4, 8, 16).finished());
  const Eigen::MatrixXd hp = Subdivide(s).control_points();
  ASSERT_EQ(hp.rows(), 7);
  EXPECT_NEAR(hp(0, 0), (1 + 2) / 2.0, kTolerance);
  EXPECT_NEAR(hp(1, 0), (1 + 6 * 2 + 4) / 8.0, kTolerance);
  EXPECT_NEAR(hp(2, 0), (2 + 4) / 2.0, kTolerance);
  EXPECT_NEAR(hp(3, 0), (2 + 6 * 4 + 8) / 8.0, kTolerance);
  EXPECT_NEAR(hp(6, 0), (8 + 16) / 2.0, kTolerance);
}

TEST(SubdivideTest, TiedEndsStayTiedAndOnlyThen) {
  std::mt19937 rng(32);
  const CubicSpline tied = testing::RandomSpline(&rng, 9, 2, 0.2, 0.0, 1.0, /*tie_ends=*/true);
  const Eigen::MatrixXd hp = Subdivide(tied).control_points();
  const int m = static_cast<int>(hp.rows());
  for (int j = 0; j < 2; ++j) {
    EXPECT_EQ(hp(0, j), tied.control_points()(0, j));
    EXPECT_EQ(hp(1, j), hp(0, j));
    EXPECT_EQ(hp(2, j), hp(0, j));
    EXPECT_EQ(hp(m - 2, j), hp(m - 1, j));
    EXPECT_EQ(hp(m - 3, j), hp(m - 1, j));
  }
  const CubicSpline loose = testing::RandomSpline(&rng, 9, 1, 0.2);
  const Eigen::MatrixXd lp = Subdivide(loose).control_points();
  EXPECT_FALSE(lp(0, 0) == lp(1, 0) && lp(1, 0) == lp(2, 0));
}

TEST(SubdivideTest, DependentsMatchTheMask) {
  // perturb one original point: exactly its dependents change
  std::mt19937 rng(33);
  const int m = 10;
  const CubicSpline base = testing::RandomSpline(&rng, m, 1, 0.2);
  const Eigen::MatrixXd hp = Subdivide(base).control_points();
  for (int i = 0; i < m; ++i) {
    Eigen::MatrixXd p = base.control_points();
    p(i, 0) += 1.0;
    const Eigen::MatrixXd hq = Subdivide(CubicSpline(0.0, 0.2, base.joint_names(), p)).control_points();
    const IndexRange dep = SubdividedDependents(i, m);
    for (int l = 0; l < hp.rows(); ++l) {
      const bool changed = hq(l, 0) != hp(l, 0);
      EXPECT_EQ(changed, l >= dep.first && l <= dep.last) << "i=" << i << " l=" << l;
    }
  }
}

}  // namespace
}  // namespace odori
