// The fit's problem statement (fit/problem.h): its constraint values and
// Jacobians against finite differences and against the exact span peak.
#include <array>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "fit/problem.h"
#include "fit_test_util.h"
#include "spline/basis.h"
#include "spline/spline_extrema.h"

namespace odori::fit_internal {
namespace {

using fit_test::Hrp2;
using fit_test::MakeReference;

constexpr double kPeriod = 0.2;
constexpr double kStep = 1e-6;  // central differences [rad]

SpanConstraint Interior(double target) {
  SpanConstraint c;
  c.order = 1;
  c.interior = true;
  c.limit = target;
  c.target = target;
  return c;
}

std::array<double, 4> RandomPoints(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng), u(rng)};
}

// the exact peak of |q̇| on the span, by its extrema
double SpanPeak(const std::array<double, 4>& p) {
  const SpanPolynomial poly = SpanCoefficients(p[0], p[1], p[2], p[3]);
  return std::abs(poly.DerivativeU(VelocityPeakU(poly))) / kPeriod;
}

TEST(ProblemTest, ConstraintGradientsMatchCentralDifferences) {
  std::mt19937 rng(7);
  SpanConstraint knot;
  knot.order = 1;
  knot.u = 0.0;
  knot.limit = knot.target = 2.0;
  SpanConstraint acc = knot;
  acc.order = 2;
  acc.u = 1.0;
  for (int trial = 0; trial < 200; ++trial) {
    const std::array<double, 4> p = RandomPoints(rng, 0.5);
    for (const SpanConstraint& c : {knot, acc, Interior(2.0)}) {
      std::array<double, 4> g{};
      ConstraintG(c, p, kPeriod, &g);
      for (int i = 0; i < 4; ++i) {
        std::array<double, 4> hi = p, lo = p;
        hi[i] += kStep;
        lo[i] -= kStep;
        const double fd = (ConstraintG(c, hi, kPeriod, nullptr) - ConstraintG(c, lo, kPeriod, nullptr)) / (2 * kStep);
        // kinks (|value| = 0, a or b = 0) are measure zero; skip a step across one
        if (std::abs(fd - g[i]) > 1e-5 * std::max(1.0, std::abs(g[i]))) {
          std::array<double, 4> g_hi{}, g_lo{};
          ConstraintG(c, hi, kPeriod, &g_hi);
          ConstraintG(c, lo, kPeriod, &g_lo);
          ASSERT_NE(g_hi[i], g_lo[i]) << "trial " << trial << " point " << i << ": gradient " << g[i] << ", fd " << fd;
        }
      }
    }
  }
}

TEST(ProblemTest, InteriorVelocityC1DerivativesMatchCentralDifferences) {
  std::mt19937 rng(11);
  const SpanConstraint c = Interior(1.5);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const std::array<double, 4> p = RandomPoints(rng, 0.4);
    for (double sign : {1.0, -1.0}) {
      std::array<double, 4> g{};
      std::array<std::array<double, 4>, 4> h{};
      InteriorVelocityC1(c, p, kPeriod, sign, &g, &h);
      for (int i = 0; i < 4; ++i) {
        std::array<double, 4> hi = p, lo = p;
        hi[i] += kStep;
        lo[i] -= kStep;
        std::array<double, 4> g_hi{}, g_lo{};
        const double fd =
            (InteriorVelocityC1(c, hi, kPeriod, sign, &g_hi) - InteriorVelocityC1(c, lo, kPeriod, sign, &g_lo)) /
            (2 * kStep);
        EXPECT_NEAR(g[i], fd, 1e-6 * std::max(1.0, std::abs(g[i]))) << "trial " << trial;
        for (int k = 0; k < 4; ++k) {
          const double fd2 = (g_hi[k] - g_lo[k]) / (2 * kStep);
          // C1, not C2: where max(0, B) switches the curvature jumps
          if (std::abs(fd2 - h[i][k]) > 1e-4 * std::max(1.0, std::abs(h[i][k]))) continue;
          ++checked;
        }
      }
    }
  }
  // nearly every entry away from the switch agrees
  EXPECT_GT(checked, 0.95 * 200 * 2 * 16);
}

TEST(ProblemTest, InteriorVelocityC1IsTheExactSpanLimit) {
  // with both knot velocities within the target, both signs' C1 values <= 0
  // exactly when the span's true peak is within the target
  std::mt19937 rng(3);
  const double target = 1.5;
  const SpanConstraint c = Interior(target);
  SpanConstraint knot0;
  knot0.order = 1;
  knot0.u = 0.0;
  knot0.limit = knot0.target = target;
  SpanConstraint knot1 = knot0;
  knot1.u = 1.0;
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const std::array<double, 4> p = RandomPoints(rng, 0.3);
    if (ConstraintG(knot0, p, kPeriod, nullptr) > 0.0 || ConstraintG(knot1, p, kPeriod, nullptr) > 0.0) continue;
    const double peak = SpanPeak(p);
    if (std::abs(peak - target) < 1e-9) continue;
    const bool met = InteriorVelocityC1(c, p, kPeriod, 1.0, nullptr) <= 0.0 &&
                     InteriorVelocityC1(c, p, kPeriod, -1.0, nullptr) <= 0.0;
    EXPECT_EQ(met, peak <= target) << "trial " << trial << ": peak " << peak;
    (peak <= target ? inside : outside) += 1;
  }
  // both sides of the limit were sampled
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 100);
}

TEST(ProblemTest, SplitVelocityRowsBoundTheSpanAtAnySplitAndAreExactAtTheVertex) {
  // a refit's interior rows: with the knot velocities, the two middle
  // coefficients of q̇ split at any u bound the span's peak from above
  // (convex hull); split at q̇'s vertex inside the span both are q̇ there,
  // so the larger is the peak itself; without a vertex inside, the split
  // at 0.5 lies between the knot values
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> any_u(0.0, 1.0);
  auto dot = [](const std::array<double, 4>& d, const std::array<double, 4>& p) {
    return d[0] * p[0] + d[1] * p[1] + d[2] * p[2] + d[3] * p[3];
  };
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const std::array<double, 4> p = RandomPoints(rng, 0.3);
    const SpanPolynomial poly = SpanCoefficients(p[0], p[1], p[2], p[3]);
    const double v0 = poly.DerivativeU(0.0) / kPeriod, v1 = poly.DerivativeU(1.0) / kPeriod;
    const double peak = SpanPeak(p);
    auto row = [&](double u, int half) { return dot(SplitVelocityRow(u, kPeriod, half), p); };
    auto hull = [&](double u) {
      return std::max({std::abs(v0), std::abs(v1), std::abs(row(u, 0)), std::abs(row(u, 1))});
    };
    const double u = any_u(rng);
    ASSERT_GE(hull(u), peak * (1.0 - 1e-12)) << "trial " << trial << ", split at " << u;
    // q̇'s vertex, where q⃛ = 0 (independently of VelocityVertexU)
    const double vertex = -poly.c2 / (3.0 * poly.c3);
    const double split = VelocityVertexU(p);
    if (vertex > 1e-6 && vertex < 1.0 - 1e-6) {
      ++inside;
      ASSERT_NEAR(split, vertex, 1e-9) << "trial " << trial;
      const double at_vertex = poly.DerivativeU(vertex) / kPeriod, tol = 1e-9 * std::max(1.0, std::abs(at_vertex));
      EXPECT_NEAR(row(split, 0), at_vertex, tol) << "trial " << trial;
      EXPECT_NEAR(row(split, 1), at_vertex, tol) << "trial " << trial;
      EXPECT_NEAR(hull(split), peak, 1e-9 * std::max(1.0, peak)) << "trial " << trial;
    } else if (vertex < -1e-6 || vertex > 1.0 + 1e-6) {
      ++outside;
      ASSERT_EQ(split, 0.5) << "trial " << trial;
      for (int half = 0; half < 2; ++half) {
        EXPECT_GE(row(split, half), std::min(v0, v1) - 1e-12) << "trial " << trial;
        EXPECT_LE(row(split, half), std::max(v0, v1) + 1e-12) << "trial " << trial;
      }
    }
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 1000);
}

TEST(ProblemTest, DataBlockDiffersFromTheRawSumByAConstant) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::array<double, 4>> weights;
  std::vector<double> theta;
  for (int s = 0; s < 40; ++s) {
    const std::array<double, 4> b = CubicBasis(s / 40.0).b;
    weights.push_back(b);
    theta.push_back(u(rng));
  }
  SpanParams sp;
  sp.joints = {0};
  sp.vars = {0, 1, 2, 3};
  sp.slot = {{0, 1, 2, 3}};
  sp.fixed = {{0, 0, 0, 0}};
  const DataBlock block = MakeDataBlock(sp, weights, theta);
  ASSERT_EQ(block.rows.size(), 4u);
  auto difference = [&](const std::array<double, 4>& p) {
    double raw = 0.0, compressed = 0.0;
    for (size_t s = 0; s < theta.size(); ++s) {
      double v = 0.0;
      for (int c = 0; c < 4; ++c) v += weights[s][c] * p[c];
      raw += (v - theta[s]) * (v - theta[s]);
    }
    for (size_t r = 0; r < block.rows.size(); ++r) {
      const double e = block.rows[r].dot(Eigen::Vector4d(p[0], p[1], p[2], p[3])) - block.rhs[r];
      compressed += e * e;
    }
    return raw - compressed;
  };
  const double d0 = difference(RandomPoints(rng, 1.0));
  for (int trial = 0; trial < 20; ++trial) EXPECT_NEAR(difference(RandomPoints(rng, 1.0)), d0, 1e-10);
}

TEST(ProblemTest, TorqueJacobianMatchesCentralDifferencesOfTheTorque) {
  const std::vector<std::string> arm = {"RARM_JOINT0", "RARM_JOINT1", "RARM_JOINT2", "RARM_JOINT3"};
  const JointTrajectory ref = MakeReference(arm, 1.0, [](int j, double t) {
    return (j == 3 ? -0.8 : 0.2) + 0.4 * std::sin(2.0 * M_PI * (0.7 + 0.2 * j) * t + j);
  });
  const int m = NumControlPoints(ref.duration_s(), kPeriod);
  Eigen::MatrixXd cp(m, arm.size());
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < static_cast<int>(arm.size()); ++j)
      cp(i, j) = (j == 3 ? -0.8 : 0.2) + 0.3 * std::sin(0.9 * i + j);
  const CubicSpline start(0.0, kPeriod, arm, cp);
  const ProblemLayout layout = MakeLayout(start, std::vector<bool>(arm.size(), true),
                                          Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(m, arm.size(), true));
  FitOptions options;
  options.num_threads = 1;
  options.limits.collision_margin_m.reset();
  SolverInput input;
  input.reference = &ref;
  input.robot = &Hrp2();
  input.dynamics = &fit_test::Hrp2Dynamics();
  input.options = &options;
  FitProblem problem(input, layout);
  ASSERT_EQ(problem.torque_rows.size(), arm.size());
  const std::vector<double> x = layout.StartValues();
  for (int i : {0, 37, 100, 199}) {
    TorqueSampleData& d = *problem.torque_data[i];
    problem.TorqueJacobian(*problem.dynamics[0], d, x);
    const Eigen::MatrixXd jac = d.jac;
    for (size_t b = 0; b < d.params.vars.size(); ++b) {
      std::vector<double> hi = x, lo = x;
      hi[d.params.vars[b]] += kStep;
      lo[d.params.vars[b]] -= kStep;
      const Eigen::MatrixXd tau_hi = problem.AllTorques(hi), tau_lo = problem.AllTorques(lo);
      for (size_t r = 0; r < problem.torque_rows.size(); ++r) {
        const int col = problem.torque_rows[r].robot_index;
        const double fd = (tau_hi(d.grid_index, col) - tau_lo(d.grid_index, col)) / (2 * kStep);
        EXPECT_NEAR(jac(r, b), fd, 1e-3 * std::max(1.0, std::abs(fd))) << "sample " << i << " row " << r;
      }
    }
  }
}

}  // namespace
}  // namespace odori::fit_internal
