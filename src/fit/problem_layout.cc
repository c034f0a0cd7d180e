#include "fit/problem_layout.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace odori::fit_internal {

bool ProblemLayout::SpanHasVars(int joint, int span) const {
  for (int c = 0; c < 4; ++c)
    if (var(span + c, joint) >= 0) return true;
  return false;
}

bool ProblemLayout::SpanHasAnyVars(int span) const {
  for (int j = 0; j < var.cols(); ++j)
    if (SpanHasVars(j, span)) return true;
  return false;
}

void ProblemLayout::SpanPoints(const std::vector<double>& x, int joint, int span, double p[4]) const {
  for (int c = 0; c < 4; ++c) {
    const int v = var(span + c, joint);
    p[c] = v >= 0 ? x[v] : start.control_points()(span + c, joint);
  }
}

CubicSpline ProblemLayout::ToSpline(const std::vector<double>& x) const {
  CubicSpline out = start;
  Eigen::MatrixXd& cp = out.mutable_control_points();
  for (int v = 0; v < num_vars; ++v)
    for (int i : var_points[v]) cp(i, var_joint[v]) = x[v];
  return out;
}

std::vector<double> ProblemLayout::StartValues() const {
  std::vector<double> x(num_vars);
  for (int v = 0; v < num_vars; ++v) x[v] = start.control_points()(var_points[v].front(), var_joint[v]);
  return x;
}

ProblemLayout MakeLayout(const CubicSpline& start, const std::vector<bool>& optimized,
                         const Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>& free) {
  const int m = start.num_control_points();
  const int n = start.num_joints();
  if (m < 5) throw std::invalid_argument("fit: a spline of " + std::to_string(m) +
                                         " control points is too short (the end ties need >= 5)");
  if (free.rows() != m || free.cols() != n)
    throw std::invalid_argument("fit: FitStart.free is " + std::to_string(free.rows()) + "x" +
                                std::to_string(free.cols()) + ", expected " + std::to_string(m) + "x" +
                                std::to_string(n) + " (control points x joints)");
  ProblemLayout layout;
  layout.start = start;
  layout.var = Eigen::MatrixXi::Constant(m, n, -1);
  for (int j = 0; j < n; ++j) {
    if (!optimized[j]) continue;
    // groups: {0,1,2}, {3}, ..., {m-4}, {m-3,m-2,m-1}
    std::vector<std::vector<int>> groups;
    groups.push_back({0, 1, 2});
    for (int i = 3; i <= m - 4; ++i) groups.push_back({i});
    groups.push_back({m - 3, m - 2, m - 1});
    if (m == 5) groups = {{0, 1, 2, 3, 4}};  // both ties overlap at p2
    for (const std::vector<int>& g : groups) {
      const bool all_free = std::all_of(g.begin(), g.end(), [&](int i) { return free(i, j); });
      if (!all_free) continue;
      const int v = layout.num_vars++;
      layout.var_joint.push_back(j);
      layout.var_points.push_back(g);
      for (int i : g) layout.var(i, j) = v;
    }
  }
  return layout;
}

int NumControlPoints(double duration_s, double knot_period_s) {
  const int spans = static_cast<int>(std::ceil(duration_s / knot_period_s - 1e-9));
  return std::max(spans + 3, 5);
}

}  // namespace odori::fit_internal
