#include "fit/alm_multipliers.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace odori::fit_internal {

AlmMultipliers::AlmMultipliers(const FitProblem& problem, const double* mu)
    : p_(problem),
      mu_(mu),
      bound_(2 * problem.layout.num_vars, 0.0),
      span_(problem.constraints.size(), 0.0),
      tau_(problem.grid.size() * problem.torque_rows.size(), 0.0) {}

// Complementarity is measured with the updated multipliers, max min(lambda+,
// -g), as in Birgin & Martinez's augmented Lagrangian: a multiplier that the
// update drops to zero is no longer a violation.
double AlmMultipliers::Measure(const std::vector<double>& x, const Eigen::MatrixXd& tau, CollisionFamily* collision) {
  const ProblemLayout& layout = p_.layout;
  const std::vector<double>& lower = p_.lower;
  const std::vector<double>& upper = p_.upper;
  const double knot_period_s = p_.knot_period_s;
  double max_g = -std::numeric_limits<double>::infinity();
  family_g_.fill(-std::numeric_limits<double>::infinity());
  complementarity_ = 0.0;
  worst_.clear();
  auto step = [&](double* lambda, double g) {
    *lambda = std::max(0.0, *lambda + *mu_ * g);
    complementarity_ = std::max(complementarity_, std::min(*lambda, -g));
  };
  const CubicSpline& s = layout.start;
  for (size_t i = 0; i < p_.bound_vars.size(); ++i) {
    const int v = p_.bound_vars[i];
    const double range = p_.BoundRange(v);
    const double inset = p_.BoundInset(v);
    const double g_lo = (lower[v] + inset - x[v]) / range, g_hi = (x[v] - upper[v] + inset) / range;
    max_g = std::max({max_g, g_lo, g_hi});
    family_g_[0] = std::max({family_g_[0], g_lo, g_hi});
    step(&bound_[2 * v], g_lo);
    step(&bound_[2 * v + 1], g_hi);
    const double out = std::max(lower[v] - x[v], x[v] - upper[v]);
    if (out > 0.0) {
      LimitWorst& w = worst_[{layout.var_joint[v], 0}];
      const int i0 = layout.var_points[v].front();
      const double t = s.t0_s() + std::clamp(i0 - 1, 0, s.num_spans()) * knot_period_s;
      if (out > w.ratio) w = {out, x[v], x[v] < lower[v] ? lower[v] : upper[v], t};
    }
  }
  for (size_t i = 0; i < p_.constraints.size(); ++i) {
    const SpanConstraint& c = p_.constraints[i];
    double pp[4];
    layout.SpanPoints(x, c.joint, c.span, pp);
    const std::array<double, 4> p = {pp[0], pp[1], pp[2], pp[3]};
    const double g = ConstraintG(c, p, knot_period_s, nullptr);
    max_g = std::max(max_g, g);
    family_g_[c.order] = std::max(family_g_[c.order], g);
    step(&span_[i], g);
    double u = 0.0;
    const double peak = ConstraintPeak(c, p, knot_period_s, &u);
    const double ratio = peak / c.limit;
    if (ratio > 1.0) {
      LimitWorst& w = worst_[{c.joint, c.order}];
      if (ratio > w.ratio) w = {ratio, peak, c.limit, s.t0_s() + (c.span + u) * knot_period_s};
    }
  }
  if (!p_.torque_rows.empty()) {
    const size_t nr = p_.torque_rows.size();
    for (size_t g = 0; g < p_.grid.size(); ++g) {
      if (p_.torque_of_grid[g] < 0) continue;  // no unknowns: nothing to enforce
      for (size_t r = 0; r < nr; ++r) {
        const TorqueRow& row = p_.torque_rows[r];
        const double t_abs = std::abs(tau(g, row.robot_index));
        const double gv = (t_abs - row.target) / row.target;
        max_g = std::max(max_g, gv);
        family_g_[3] = std::max(family_g_[3], gv);
        step(&tau_[g * nr + r], gv);
        const double ratio = t_abs / row.limit;
        if (ratio > 1.0) {
          LimitWorst& w = worst_[{row.spline_joint, 3}];
          const double t = s.t0_s() + (p_.grid[g].span + p_.grid[g].u) * knot_period_s;
          if (ratio > w.ratio) w = {ratio, t_abs, row.limit, t};
        }
      }
    }
  }
  if (collision) {
    collision_worst_.clear();
    const double gc = collision->Measure(true, &complementarity_, &collision_worst_);
    family_g_[4] = gc;
    max_g = std::max(max_g, gc);
  }
  return max_g;
}

}  // namespace odori::fit_internal
