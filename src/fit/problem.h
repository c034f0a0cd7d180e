// FitProblem: the fit's nonlinear program stated once (DESIGN.md §4), private
// to fit/. Every solver (alm, ipopt) consumes this statement; none re-derives
// a limit.
//
// Variables: the tied control points of ProblemLayout.
// Objective: thesis eq. (5.1) over every reference sample, as compressed
// per-span data blocks (DataBlock), plus on the configured intervals the hand
// term (5.2), w |FK(q) - Pos|^2 (HandSampleData).
// Constraints, each aimed at (1 - limit_margin) x its limit:
// - angle: bounds on the unknowns [lower + buffer, upper - buffer] (exact for
//   the curve by the convex hull property), moved inside by
//   0.1 limit_margin x range (AimLower/AimUpper);
// - velocity: the knot values and, in exact mode, the span's interior maximum
//   in Bernstein form (ConstraintG; ipopt: InteriorVelocityC1, in a refit
//   SplitVelocityRow); thesis mode: begin and middle;
// - acceleration: the knots (q̈ is linear in a span);
//   a cold ipopt fit screens out the velocity and acceleration constraints
//   peaking below kSpanScreenRatio x target;
// - torque: τ = ID(q, q̇, q̈) at every 200 Hz sample (or the knots), rows of
//   the optimized joints, with the chain-rule Jacobian of torque_jacobian.h;
//   samples below kTorqueScreenRatio x limit are screened out;
// - self-collision: fit/collision_family.h (MakeCollision).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fit/collision_family.h"
#include "fit/problem_layout.h"
#include "fit/solver_io.h"
#include "fit/span_params.h"
#include "robot/inverse_dynamics.h"
#include "spline/sample_weights.h"

namespace odori::fit_internal {

inline constexpr double kTorqueScreenRatio = 0.7;  // torque samples below this x limit are screened out
// ipopt, cold fit: span constraints peaking below this x target are screened
// out. At 0.5 the five real clips at every default limit (level 0) ran
// 1.16-1.7x faster and bench/solver_bench's fits at every default limit
// 1.5-2.1x, its other fits as fast within the noise; at 0.3 and 0.6 the bench's
// lead_14s_defaults_ipopt took 27 s and 200 s, against 9-10 s unscreened and
// 4.2-4.5 s at 0.5: its collision passes took other paths.
inline constexpr double kSpanScreenRatio = 0.5;
inline constexpr double kBoundTouch = 1e-12;       // |x - bound| counted as on the bound [rad]

// Thesis eq. (5.1) on one span of one joint, compressed: the span's samples
// give sum_s (w_s . p - θ_s)^2 = |W p - θ|^2 = |L p - c|^2 + const with
// W^T W = V D V^T, L = D^(1/2) V^T, c = D^(-1/2) V^T W^T θ (rows with D = 0
// dropped). Same minimizer and gradient as the 40 raw residuals, <= 4 rows.
// Residual r = rows[r] . p - rhs[r], p the span's control points.
struct DataBlock {
  SpanParams params;  // one joint
  std::vector<Eigen::Vector4d> rows;
  std::vector<double> rhs;
};
DataBlock MakeDataBlock(SpanParams params, const std::vector<std::array<double, 4>>& weights,
                        const std::vector<double>& theta);

// One velocity or acceleration constraint of a span: |d^order q / dt^order (u)| <= limit.
struct SpanConstraint {
  int joint = 0;
  int span = 0;
  int order = 1;          // 1 velocity, 2 acceleration
  double u = 0.0;         // local time of a point constraint
  bool interior = false;  // the interior (between-knot) velocity constraint (exact mode)
  double limit = 0.0;     // the limit itself
  double target = 0.0;    // (1 - margin) limit, what the solvers aim at
};

// The constraints of one span of one joint and the span's parameters.
struct SpanConstraintGroup {
  SpanParams params;
  std::vector<int> ids;  // into FitProblem::constraints
};

// Basis coefficients of a point constraint: d^order q / dt^order (u) = k . p.
std::array<double, 4> PointCoefficients(const SpanConstraint& c, double knot_period_s);

// Normalized value g (<= 0 when met) of a constraint for control points p,
// and its gradient in p (see problem.cc for the interior maximum).
double ConstraintG(const SpanConstraint& c, const std::array<double, 4>& p, double knot_period_s,
                   std::array<double, 4>* gradient);

// The interior velocity constraint in a C1 form, for solvers that need
// continuous derivatives (ipopt: every inequality becomes g(x) - slack = 0,
// so ConstraintG's jump where b1 changes sign and its kinks at saturated
// spans, b0 = b1 = b2 = t, stalled IPOPT at dual infeasibility 1-10 for 3000
// iterations on the 14 s salsa). Same feasible set: with the Bernstein
// coefficients b_i of s q̇ and the knot limits b0, b2 <= t, write
// A = t - b0, C = t - b2, B = b1 - t; then s q̇(u) - t =
// -(A (1-u)^2 - 2 B u (1-u) + C u^2), which is <= 0 on [0, 1] iff B <= 0 or
// B^2 <= A C. So max(0, B)^2 - A C <= 0 (normalized by t^2) is the exact
// interior limit for sign s, one constraint per sign. @pre c.interior.
// `hessian` (optional): its second derivatives in p (constant but for the
// switch of max(0, B)).
double InteriorVelocityC1(const SpanConstraint& c, const std::array<double, 4>& p, double knot_period_s,
                          double sign, std::array<double, 4>* gradient,
                          std::array<std::array<double, 4>, 4>* hessian = nullptr);

// The interior velocity limit as two linear rows, for a refit (ipopt), whose
// start meets it. With InteriorVelocityC1's Bernstein coefficients b0, b1,
// b2 of q̇, split at u by de Casteljau, the halves' polygons are
// [b0, (1 - u) b0 + u b1, q̇(u)] and [q̇(u), (1 - u) b1 + u b2, b2]. With the
// knot limits, |middle coefficient| <= target for both halves bounds the
// span at any u (convex hull property), and at the vertex of q̇ both equal
// its peak, so there the rows are exact. Returns d with d . p the middle
// coefficient of half 0 (left) or 1 (right).
std::array<double, 4> SplitVelocityRow(double u, double knot_period_s, int half);
// The vertex of q̇ on a span with control points p, where it lies inside
// the span; else 0.5 (q̇ is monotone there, so b1 lies between b0 and b2
// and both split rows between the knot values: a start that meets its
// knots meets them, and neither repeats a knot's row, as a split at 0 or 1
// would).
double VelocityVertexU(const std::array<double, 4>& p);

// The peak a constraint bounds, for the report: |value| at a point
// constraint, the exact peak of |q̇| over the span for an interior one; u: where.
double ConstraintPeak(const SpanConstraint& c, const std::array<double, 4>& p, double knot_period_s, double* u);

// A joint with a torque limit: row of the torque constraint.
struct TorqueRow {
  int robot_index = 0;
  int spline_joint = 0;
  double limit = 0.0;
  double target = 0.0;
};

// One torque sample: its span, the unknowns it depends on, and the cache
// the solver's evaluation fills.
struct TorqueSampleData {
  int grid_index = 0;
  SampleWeight weight;
  SpanParams params;         // joints with unknowns in the span
  std::vector<int> columns;  // robot index of params.joints
  Eigen::VectorXd tau;       // exact τ at the current point, robot order [N m]
  // at the last linearization point x0
  Eigen::VectorXd tau0;      // rows [N m]
  Eigen::MatrixXd jac;       // rows x vars, dτ/dx
  Eigen::VectorXd x0;        // vars
};

// One hand sample of thesis eq. (5.2).
struct HandSampleData {
  Side side = Side::kRight;
  SampleWeight weight;
  Eigen::Vector3d target;
  SpanParams params;         // arm joints with unknowns in the span
  std::vector<int> columns;  // robot index of params.joints
  Eigen::Vector3d fk;
  Eigen::MatrixXd jac;       // 3 x vars
  bool jac_valid = false;
};

std::string FormatValue(const char* fmt, double a);

// Control points of joint jj of a SpanParams for unknowns x.
std::array<double, 4> PointsAt(const SpanParams& sp, int jj, const std::vector<double>& x);

class FitProblem {
 public:
  // @pre as SolveAlm. Builds every family the input enforces.
  FitProblem(const SolverInput& input, const ProblemLayout& layout);

  const SolverInput& in;
  const ProblemLayout& layout;
  double knot_period_s = 0.2;
  std::vector<int> robot_index;  // robot joint of each spline joint
  std::vector<InverseDynamics*> dynamics;  // one per thread (thread 0: the caller's)
  std::vector<std::string> infeasible;     // found while stating the problem (empty range, fixed points outside)

  // angle: buffered bounds per unknown (+-inf: none); bound_vars: the bounded unknowns
  std::vector<double> lower, upper;
  std::vector<int> bound_vars;
  double BoundInset(int v) const { return 0.1 * in.options->limit_margin * (upper[v] - lower[v]); }
  double AimLower(int v) const { return lower[v] + BoundInset(v); }
  double AimUpper(int v) const { return upper[v] - BoundInset(v); }
  double BoundRange(int v) const { return std::max(upper[v] - lower[v], 1e-9); }

  std::vector<DataBlock> data;

  std::vector<SpanConstraint> constraints;
  std::vector<SpanConstraintGroup> span_groups;

  std::vector<TorqueRow> torque_rows;
  std::vector<SampleWeight> grid;           // torque sample grid
  std::vector<int> torque_of_grid;          // index into torque_data, -1: no unknowns
  std::vector<std::unique_ptr<TorqueSampleData>> torque_data;

  std::vector<std::unique_ptr<HandSampleData>> hand_data;

  int num_threads() const { return static_cast<int>(dynamics.size()); }
  bool has_collision() const { return in.enforce_limits && in.options->limits.collision_margin_m.has_value(); }
  // The collision family over this layout; `mu` is the ALM penalty its
  // residuals read (any positive value for other solvers).
  std::unique_ptr<CollisionFamily> MakeCollision(const double* mu) const;

  // q, q̇, q̈ of every robot joint at a sample for unknowns x.
  void SampleState(const std::vector<double>& x, const SampleWeight& w, Eigen::VectorXd* q, Eigen::VectorXd* qd,
                   Eigen::VectorXd* qdd) const;
  // τ and dτ/dx at x for one torque sample: fills d.tau, d.tau0, d.jac, d.x0.
  // `few_columns`: finite differences over the sample's joints only when
  // they are at most half the robot's (TorqueAndPartialsOfColumns).
  void TorqueJacobian(InverseDynamics& dyn, TorqueSampleData& d, const std::vector<double>& x,
                      bool few_columns = false) const;
  // TorqueJacobian of the samples `ids` (into torque_data), both threads.
  void LinearizeTorque(const std::vector<double>& x, const std::vector<int>& ids, bool few_columns = false);
  // τ at every grid sample for x (grid x robot joints), both threads.
  Eigen::MatrixXd AllTorques(const std::vector<double>& x);
  // Hand position of a sample at x, and its Jacobian in the sample's unknowns
  // (forward differences chained with B0) when `jacobian`.
  void HandEvaluate(HandSampleData& d, const std::vector<double>& x, bool jacobian) const;
  // The screening rule: a torque row joins a problem at |τ| >= kTorqueScreenRatio x limit.
  static bool TorqueNearLimit(double tau, const TorqueRow& row) {
    return std::abs(tau) >= kTorqueScreenRatio * row.limit;
  }
  // The span screening rule: a span constraint joins at peak >= kSpanScreenRatio x target.
  static bool SpanNearLimit(double peak, const SpanConstraint& c) { return peak >= kSpanScreenRatio * c.target; }

 private:
  void BuildData();
  void BuildBounds();
  void BuildSpanConstraints();
  void BuildTorque();
  void BuildHands();

  std::vector<std::unique_ptr<InverseDynamics>> clones_;
};

// Unconstrained least squares of thesis eq. (5.1) for joint j alone (closed
// form, sparse normal equations): the unknowns of joint j in layout order.
// Joints without reference data keep their start values.
void FitJointLeastSquares(const JointTrajectory& reference, const ProblemLayout& layout, int joint,
                          std::vector<double>* x);

}  // namespace odori::fit_internal
