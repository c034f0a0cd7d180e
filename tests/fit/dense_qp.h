// Known optima for the solvers' tests (alm_test, ipopt_solver_test): one
// joint's fit as a tiny dense QP, solved by Hildreth's method independently
// of every solver of fit/.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>

#include "fit_test_util.h"
#include "motion/joint_trajectory.h"
#include "spline/basis.h"
#include "spline/cubic_spline.h"

namespace odori::fit_test {

inline constexpr double kCostRelativeTolerance = 1e-6;  // solver cost vs the dense QP optimum
inline constexpr double kKktTolerance = 1e-12;          // Hildreth: primal violation and complementarity

// min |A z - θ|^2 s.t. G z <= h by Hildreth's dual coordinate ascent: an
// independent dense solver for tiny strictly convex QPs.
inline Eigen::VectorXd SolveDenseQp(const Eigen::MatrixXd& a, const Eigen::VectorXd& theta, const Eigen::MatrixXd& g,
                             const Eigen::VectorXd& h) {
  const Eigen::MatrixXd hess = 2.0 * a.transpose() * a;
  const Eigen::VectorXd f = -2.0 * a.transpose() * theta;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(hess);
  const Eigen::MatrixXd hinv_gt = ldlt.solve(g.transpose());
  const Eigen::MatrixXd p = g * hinv_gt;
  const Eigen::VectorXd d = h + g * ldlt.solve(f);
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(g.rows());
  for (int sweep = 1; sweep <= 2000000; ++sweep) {
    for (int i = 0; i < g.rows(); ++i)
      lambda[i] = std::max(0.0, lambda[i] - (d[i] + p.row(i).dot(lambda)) / p(i, i));
    if (sweep % 50 != 0) continue;
    // stop at a KKT point: primal feasible and complementary
    const Eigen::VectorXd x = -ldlt.solve(f + g.transpose() * lambda);
    const Eigen::VectorXd slack = g * x - h;
    if (slack.maxCoeff() <= kKktTolerance && (lambda.array() * slack.array()).abs().maxCoeff() <= kKktTolerance)
      break;
  }
  return -ldlt.solve(f + g.transpose() * lambda);
}

// One joint, T = 0.2 s, tied ends: p_i = z_clamp(i-2, 0, m-5) (DESIGN.md §4).
struct DenseModel {
  Eigen::MatrixXd tie;  // m x (m-4)
  Eigen::MatrixXd a;    // samples x (m-4)
  Eigen::MatrixXd g;
  Eigen::VectorXd h;
  void AddTwoSided(const Eigen::RowVectorXd& row, double limit) {
    g.conservativeResize(g.rows() + 2, row.size());
    h.conservativeResize(h.rows() + 2);
    g.row(g.rows() - 2) = row;
    g.row(g.rows() - 1) = -row;
    h[h.rows() - 2] = limit;
    h[h.rows() - 1] = limit;
  }
  // lo <= z_v <= hi for every variable v
  void AddBounds(double lo, double hi) {
    const int nv = static_cast<int>(tie.cols());
    for (int v = 0; v < nv; ++v) {
      Eigen::RowVectorXd e = Eigen::RowVectorXd::Zero(nv);
      e[v] = 1.0;
      g.conservativeResize(g.rows() + 2, nv);
      h.conservativeResize(h.rows() + 2);
      g.row(g.rows() - 2) = e;
      h[h.rows() - 2] = hi;
      g.row(g.rows() - 1) = -e;
      h[h.rows() - 1] = -lo;
    }
  }
};

inline DenseModel MakeDenseModel(const JointTrajectory& ref, double period, int m) {
  DenseModel dm;
  const int nv = m - 4, spans = m - 3;
  dm.tie = Eigen::MatrixXd::Zero(m, nv);
  for (int i = 0; i < m; ++i) dm.tie(i, std::clamp(i - 2, 0, nv - 1)) = 1.0;
  dm.a.resize(ref.num_samples(), nv);
  for (int n = 0; n < ref.num_samples(); ++n) {
    const SpanLocation loc = LocateSpan(0.0, period, spans, ref.time(n));
    const BasisWeights w = CubicBasis(loc.u);
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(nv);
    for (int c = 0; c < 4; ++c) row += w.b[c] * dm.tie.row(loc.span + c);
    dm.a.row(n) = row;
  }
  dm.g.resize(0, nv);
  dm.h.resize(0);
  return dm;
}

inline Eigen::RowVectorXd SpanRow(const DenseModel& dm, int span, const std::array<double, 4>& k) {
  Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(dm.tie.cols());
  for (int c = 0; c < 4; ++c) row += k[c] * dm.tie.row(span + c);
  return row;
}

inline double FitCost(const JointTrajectory& ref, const CubicSpline& s) {
  double cost = 0.0;
  for (int n = 0; n < ref.num_samples(); ++n) {
    const double e = s.Value(0, ref.time(n)) - ref.angles(n, 0);
    cost += e * e;
  }
  return cost;
}

// An elbow swing faster than the limits and beyond the range on both sides.
inline JointTrajectory FastElbow(double duration_s) {
  return MakeReference({"RARM_JOINT3"}, duration_s,
                       [](int, double t) { return -1.2 + 1.5 * std::sin(2.0 * M_PI * 0.9 * t); });
}

}  // namespace odori::fit_test
