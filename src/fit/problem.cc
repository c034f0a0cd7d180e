#include "fit/problem.h"

#include <cstdio>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/Sparse>

#include "fit/torque_jacobian.h"
#include "spline/basis.h"
#include "spline/spline_extrema.h"

namespace odori::fit_internal {

std::string FormatValue(const char* fmt, double a) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, a);
  return buf;
}

DataBlock MakeDataBlock(SpanParams params, const std::vector<std::array<double, 4>>& weights,
                        const std::vector<double>& theta) {
  DataBlock block;
  block.params = std::move(params);
  Eigen::Matrix4d wtw = Eigen::Matrix4d::Zero();
  Eigen::Vector4d wtt = Eigen::Vector4d::Zero();
  for (size_t s = 0; s < theta.size(); ++s) {
    const Eigen::Map<const Eigen::Vector4d> w(weights[s].data());
    wtw += w * w.transpose();
    wtt += w * theta[s];
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(wtw);
  const double dmax = std::max(eig.eigenvalues().maxCoeff(), 0.0);
  for (int r = 0; r < 4; ++r) {
    const double d = eig.eigenvalues()[r];
    if (!(d > 1e-14 * dmax)) continue;
    const Eigen::Vector4d v = eig.eigenvectors().col(r);
    block.rows.push_back(std::sqrt(d) * v);
    block.rhs.push_back(v.dot(wtt) / std::sqrt(d));
  }
  return block;
}

// Basis coefficients of a point constraint: d^order q / dt^order (u) = k . p.
std::array<double, 4> PointCoefficients(const SpanConstraint& c, double knot_period_s) {
  const BasisWeights w = CubicBasis(c.u);
  const double scale = c.order == 1 ? 1.0 / knot_period_s : 1.0 / (knot_period_s * knot_period_s);
  std::array<double, 4> k{};
  for (int i = 0; i < 4; ++i) k[i] = (c.order == 1 ? w.db[i] : w.ddb[i]) * scale;
  return k;
}


// Normalized value g (<= 0 when met) of a constraint for control points p,
// and its gradient in p.
//
// A point constraint is |d^order q / dt^order (u)| <= target at a fixed u,
// g = (|B^(order)(u) p| - t) / t.
//
// The interior constraint makes the velocity limit exact between the knots.
// On a span, q̇(u) is a quadratic with Bernstein
// coefficients b0 = (p2 - p0) / 2T, b1 = (p2 - p1) / T, b2 = (p3 - p1) / 2T.
// With a = s (b1 - b0) and b = s (b1 - b2), s q̇ has an interior maximum
// exactly when a, b > 0, and it is h = s b1 - a b / (a + b) there; elsewhere
// h = s b1 <= max(s b0, s b2), the ends the knot constraints bound. Only the
// sign s of b1 can be near its limit (the other has h <= 0), so one
// constraint per span takes s = sign(b1). So
// h <= t together with the knots is the exact limit, h is continuous with a
// gradient bounded by the basis (a b / (a + b) has partials in [0, 1]), and
// it fades to the knots as the vertex reaches an end. Evaluating q̇ at the
// parabola's vertex instead jumped where the third difference changes sign
// and had a gradient like 1 / c3^2 on spans of near constant velocity (the
// saturated ones), and the trust region stalled on both.
double ConstraintG(const SpanConstraint& c, const std::array<double, 4>& p, double knot_period_s,
                   std::array<double, 4>* gradient) {
  const double t = c.target;
  if (c.interior) {
    const double h = 1.0 / knot_period_s;
    const double b0 = 0.5 * h * (p[2] - p[0]), b1 = h * (p[2] - p[1]), b2 = 0.5 * h * (p[3] - p[1]);
    const double s = b1 >= 0.0 ? 1.0 : -1.0;  // the other sign is far from its limit (h <= 0)
    const double a = s * (b1 - b0), b = s * (b1 - b2);
    double bump = 0.0, da = 0.0, db = 0.0;  // a b / (a + b) and its partials
    if (a > 0.0 && b > 0.0) {
      const double sum = a + b;
      bump = a * b / sum;
      da = b * b / (sum * sum);
      db = a * a / (sum * sum);
    }
    if (gradient) {
      // dh/db0 = s da, dh/db1 = s (1 - da - db), dh/db2 = s db; chained with db/dp
      const double g0 = s * da / t, g1 = s * (1.0 - da - db) / t, g2 = s * db / t;
      *gradient = {-0.5 * h * g0, -h * g1 - 0.5 * h * g2, 0.5 * h * g0 + h * g1, 0.5 * h * g2};
    }
    return (s * b1 - bump - t) / t;
  }
  const std::array<double, 4> k = PointCoefficients(c, knot_period_s);
  const double value = k[0] * p[0] + k[1] * p[1] + k[2] * p[2] + k[3] * p[3];
  if (gradient)
    for (int i = 0; i < 4; ++i) (*gradient)[i] = (value >= 0.0 ? 1.0 : -1.0) * k[i] / t;
  return (std::abs(value) - t) / t;
}


std::array<double, 4> SplitVelocityRow(double u, double knot_period_s, int half) {
  const double h = 1.0 / knot_period_s;
  const std::array<double, 4> b0 = {-0.5 * h, 0.0, 0.5 * h, 0.0}, b1 = {0.0, -h, h, 0.0},
                              b2 = {0.0, -0.5 * h, 0.0, 0.5 * h};
  std::array<double, 4> d{};
  for (int i = 0; i < 4; ++i) d[i] = half == 0 ? (1.0 - u) * b0[i] + u * b1[i] : (1.0 - u) * b1[i] + u * b2[i];
  return d;
}

double VelocityVertexU(const std::array<double, 4>& p) {
  // Bernstein coefficients of T q̇; q̇' = 0 at u = (b0 - b1) / (b0 - 2 b1 + b2)
  const double b0 = 0.5 * (p[2] - p[0]), b1 = p[2] - p[1], b2 = 0.5 * (p[3] - p[1]);
  const double d = b0 - 2.0 * b1 + b2;
  const double u = d == 0.0 ? 0.5 : (b0 - b1) / d;
  return u > 0.0 && u < 1.0 ? u : 0.5;
}

double InteriorVelocityC1(const SpanConstraint& c, const std::array<double, 4>& p, double knot_period_s,
                          double sign, std::array<double, 4>* gradient,
                          std::array<std::array<double, 4>, 4>* hessian) {
  const double h = 1.0 / knot_period_s, t = c.target;
  // Bernstein coefficients of sign x q̇ and their gradients in p
  const double b0 = sign * 0.5 * h * (p[2] - p[0]), b1 = sign * h * (p[2] - p[1]), b2 = sign * 0.5 * h * (p[3] - p[1]);
  const std::array<double, 4> db0 = {-0.5 * h * sign, 0.0, 0.5 * h * sign, 0.0};
  const std::array<double, 4> db1 = {0.0, -h * sign, h * sign, 0.0};
  const std::array<double, 4> db2 = {0.0, -0.5 * h * sign, 0.0, 0.5 * h * sign};
  const double a = t - b0, cc = t - b2, b = std::max(0.0, b1 - t);
  if (gradient)
    for (int i = 0; i < 4; ++i) (*gradient)[i] = (2.0 * b * db1[i] + cc * db0[i] + a * db2[i]) / (t * t);
  if (hessian)
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k < 4; ++k)
        (*hessian)[i][k] = ((b > 0.0 ? 2.0 * db1[i] * db1[k] : 0.0) - db0[i] * db2[k] - db2[i] * db0[k]) / (t * t);
  return (b * b - a * cc) / (t * t);
}

// The peak a constraint bounds, for the report: |value| at a point
// constraint, the exact peak of |q̇| over the span for an interior one;
// u: where.
double ConstraintPeak(const SpanConstraint& c, const std::array<double, 4>& p, double knot_period_s, double* u) {
  if (c.interior) {
    const SpanPolynomial poly = SpanCoefficients(p[0], p[1], p[2], p[3]);
    *u = VelocityPeakU(poly);
    return std::abs(poly.DerivativeU(*u)) / knot_period_s;
  }
  *u = c.u;
  const std::array<double, 4> k = PointCoefficients(c, knot_period_s);
  return std::abs(k[0] * p[0] + k[1] * p[1] + k[2] * p[2] + k[3] * p[3]);
}


FitProblem::FitProblem(const SolverInput& input, const ProblemLayout& problem_layout)
    : in(input), layout(problem_layout) {
  const CubicSpline& s = layout.start;
  const RobotModel& robot = *in.robot;
  knot_period_s = s.knot_period_s();
  // robot joints of the spline
  for (int j = 0; j < s.num_joints(); ++j) {
    const int r = robot.JointIndex(s.joint_names()[j]);
    if (r < 0)
      throw std::invalid_argument("fit: joint " + s.joint_names()[j] + " of the reference is not in the model " +
                                  robot.path());
    robot_index.push_back(r);
  }
  // dynamics: the caller's instance for thread 0, clones for the others
  const int threads = std::max(1, in.options->num_threads);
  dynamics.push_back(in.dynamics);
  for (int t = 1; t < threads; ++t) {
    clones_.push_back(in.dynamics->Clone());
    dynamics.push_back(clones_.back().get());
  }
  BuildData();
  BuildBounds();
  if (in.enforce_limits) {
    BuildSpanConstraints();
    BuildTorque();
  }
  BuildHands();
}

std::unique_ptr<CollisionFamily> FitProblem::MakeCollision(const double* mu) const {
  if (!has_collision()) return nullptr;
  return std::make_unique<CollisionFamily>(layout, robot_index, *in.robot, *in.options->limits.collision_margin_m,
                                           in.reference->rate_hz, in.options->limit_margin, num_threads(), mu);
}

// thesis eq. (5.1) blocks, one per joint and span with unknowns
void FitProblem::BuildData() {
  const JointTrajectory& ref = *in.reference;
  const CubicSpline& s = layout.start;
  const std::vector<SampleWeight> w =
      ComputeSampleWeights(s.t0_s(), s.knot_period_s(), s.num_spans(), ref.t0_s, ref.rate_hz, ref.num_samples());
  std::vector<std::vector<int>> by_span(s.num_spans());
  for (int n = 0; n < ref.num_samples(); ++n) by_span[w[n].span].push_back(n);
  for (int j = 0; j < s.num_joints(); ++j) {
    const int col = ref.JointIndex(s.joint_names()[j]);
    if (col < 0) continue;
    for (int k = 0; k < s.num_spans(); ++k) {
      if (by_span[k].empty() || !layout.SpanHasVars(j, k)) continue;
      std::vector<std::array<double, 4>> weights;
      std::vector<double> theta;
      for (int n : by_span[k]) {
        weights.push_back(w[n].value);
        theta.push_back(ref.angles(n, col));
      }
      DataBlock block = MakeDataBlock(MakeSpanParams(layout, {j}, k, false), weights, theta);
      if (block.rows.empty()) continue;
      data.push_back(std::move(block));
    }
  }
}

// angle limit: the unknowns bounded to [lower + buffer, upper - buffer]
void FitProblem::BuildBounds() {
  const LimitOptions& lim = in.options->limits;
  const CubicSpline& s = layout.start;
  lower.assign(layout.num_vars, -std::numeric_limits<double>::infinity());
  upper.assign(layout.num_vars, std::numeric_limits<double>::infinity());
  if (!lim.angle_buffer_rad) return;
  const double buf = *lim.angle_buffer_rad;
  std::vector<bool> reported(s.num_joints(), false);
  for (int j = 0; j < s.num_joints(); ++j) {
    const JointInfo& info = in.robot->joints()[robot_index[j]];
    const BufferedAngleRange buffered = BufferedRange(lim, info.range_lower, info.range_upper);
    const double lo = buffered.lower, hi = buffered.upper;
    bool has_vars = false;
    for (int i = 0; i < s.num_control_points(); ++i) has_vars |= layout.var(i, j) >= 0;
    if (!has_vars) continue;
    if (lo > hi) {
      infeasible.push_back("infeasible: " + info.name + " at t=" + FormatValue("%.3f", s.t0_s()) +
                            " s: buffered range [" + FormatValue("%.4f", lo) + ", " + FormatValue("%.4f", hi) +
                            "] rad is empty (angle_buffer_rad " + FormatValue("%.4f", buf) + ")");
      continue;
    }
    // fixed control points of a joint being optimized must lie inside too
    for (int i = 0; i < s.num_control_points() && !reported[j]; ++i) {
      if (layout.var(i, j) >= 0) continue;
      const double p = s.control_points()(i, j);
      if (p < lo - kBoundTouch || p > hi + kBoundTouch) {
        const double by = p < lo ? lo - p : p - hi;
        const double t = s.t0_s() + std::clamp(i - 1, 0, s.num_spans()) * s.knot_period_s();
        infeasible.push_back("infeasible: " + info.name + " at t=" + FormatValue("%.3f", t) +
                              " s: fixed control point p" + std::to_string(i) + " = " + FormatValue("%.4f", p) +
                              " rad outside [" + FormatValue("%.4f", lo) + ", " + FormatValue("%.4f", hi) + "] by " +
                              FormatValue("%.4g", by) + " rad");
        reported[j] = true;
      }
    }
    for (int v = 0; v < layout.num_vars; ++v)
      if (layout.var_joint[v] == j) {
        lower[v] = lo;
        upper[v] = hi;
      }
  }
  for (int v = 0; v < layout.num_vars; ++v)
    if (std::isfinite(lower[v])) bound_vars.push_back(v);
}

// velocity (exact or thesis points) and acceleration (knots), per span with unknowns
void FitProblem::BuildSpanConstraints() {
  const LimitOptions& lim = in.options->limits;
  const CubicSpline& s = layout.start;
  const int ns = s.num_spans();
  for (int j = 0; j < s.num_joints(); ++j) {
    const JointInfo& info = in.robot->joints()[robot_index[j]];
    const bool vel = lim.velocity_scale.has_value();
    const bool acc = lim.acceleration_limit.has_value();
    if (!vel && !acc) continue;
    bool any = false;
    for (int k = 0; k < ns; ++k) any |= layout.SpanHasVars(j, k);
    if (!any) continue;
    for (int k = 0; k < ns; ++k) {
      if (!layout.SpanHasVars(j, k)) continue;
      const bool last_edge = k == ns - 1 || !layout.SpanHasVars(j, k + 1);
      std::vector<int> ids;
      auto add = [&](int order, double u, bool interior, double limit) {
        SpanConstraint c;
        c.joint = j;
        c.span = k;
        c.order = order;
        c.u = u;
        c.interior = interior;
        c.limit = limit;
        c.target = (1.0 - in.options->limit_margin) * limit;
        ids.push_back(static_cast<int>(constraints.size()));
        constraints.push_back(c);
      };
      if (vel) {
        const double v = VelocityLimit(lim, info.velocity_limit);
        if (lim.velocity_mode == VelocityMode::kExact) {
          add(1, 0.0, false, v);  // knot k
          if (last_edge) add(1, 1.0, false, v);
          add(1, 0.0, true, v);  // between the knots
        } else {
          add(1, 0.0, false, v);  // thesis eq. (5.6), begin
          add(1, 0.5, false, v);  // thesis eq. (5.7), middle
        }
      }
      if (acc) {
        add(2, 0.0, false, *lim.acceleration_limit);  // thesis eq. (5.16)
        if (last_edge) add(2, 1.0, false, *lim.acceleration_limit);
      }
      span_groups.push_back({MakeSpanParams(layout, {j}, k, false), std::move(ids)});
    }
  }
}

// torque rows (optimized joints) and samples (every 200 Hz sample or knots)
void FitProblem::BuildTorque() {
  const LimitOptions& lim = in.options->limits;
  if (!lim.torque_scale) return;
  const CubicSpline& s = layout.start;
  for (int j = 0; j < s.num_joints(); ++j) {
    bool has_vars = false;
    for (int i = 0; i < s.num_control_points(); ++i) has_vars |= layout.var(i, j) >= 0;
    if (!has_vars) continue;
    TorqueRow row;
    row.robot_index = robot_index[j];
    row.spline_joint = j;
    row.limit = TorqueLimit(lim, row.robot_index, in.robot->joints()[row.robot_index].effort_limit);
    row.target = (1.0 - in.options->limit_margin) * row.limit;
    torque_rows.push_back(row);
  }
  if (torque_rows.empty()) return;
  const double rate = in.reference->rate_hz;
  if (lim.torque_samples == TorqueSamples::kAll) {
    const int n = static_cast<int>(std::floor((s.end_time_s() - s.t0_s()) * rate + 1e-9)) + 1;
    grid = ComputeSampleWeights(s.t0_s(), s.knot_period_s(), s.num_spans(), s.t0_s(), rate, n);
  } else {
    grid = ComputeSampleWeights(s.t0_s(), s.knot_period_s(), s.num_spans(), s.t0_s(), 1.0 / s.knot_period_s(),
                                 s.num_spans() + 1);
  }
  std::vector<int> all(s.num_joints());
  for (int j = 0; j < s.num_joints(); ++j) all[j] = j;
  torque_of_grid.assign(grid.size(), -1);
  for (size_t g = 0; g < grid.size(); ++g) {
    if (!layout.SpanHasAnyVars(grid[g].span)) continue;
    auto d = std::make_unique<TorqueSampleData>();
    d->grid_index = static_cast<int>(g);
    d->weight = grid[g];
    d->params = MakeSpanParams(layout, all, grid[g].span, true);
    for (int j : d->params.joints) d->columns.push_back(robot_index[j]);
    torque_of_grid[g] = static_cast<int>(torque_data.size());
    torque_data.push_back(std::move(d));
  }
}

// thesis eq. (5.2): hand samples on the configured intervals
void FitProblem::BuildHands() {
  const HandOptions& hand = in.options->hand;
  if (!in.hands || hand.intervals_s.empty() || hand.weight <= 0.0) return;
  const JointTrajectory& ref = *in.reference;
  const CubicSpline& s = layout.start;
  const std::vector<SampleWeight> w =
      ComputeSampleWeights(s.t0_s(), s.knot_period_s(), s.num_spans(), ref.t0_s, ref.rate_hz, ref.num_samples());
  for (int side = 0; side < 2; ++side) {
    const Eigen::MatrixXd& targets = side == 0 ? in.hands->right : in.hands->left;
    if (targets.rows() != ref.num_samples() || targets.cols() != 3) continue;
    // the hand's chain in the chest frame: that arm's joints
    const std::string prefix = side == 0 ? "RARM_" : "LARM_";
    std::vector<int> chain;
    for (int j = 0; j < s.num_joints(); ++j)
      if (s.joint_names()[j].rfind(prefix, 0) == 0) chain.push_back(j);
    for (int n = 0; n < ref.num_samples(); ++n) {
      const double t = ref.time(n);
      const bool inside = std::any_of(hand.intervals_s.begin(), hand.intervals_s.end(),
                                      [t](const std::pair<double, double>& iv) {
                                        return t >= iv.first - 1e-12 && t <= iv.second + 1e-12;
                                      });
      if (!inside) continue;
      auto d = std::make_unique<HandSampleData>();
      d->side = side == 0 ? Side::kRight : Side::kLeft;
      d->weight = w[n];
      d->target = targets.row(n).transpose();
      d->params = MakeSpanParams(layout, chain, w[n].span, true);
      if (d->params.vars.empty()) continue;
      for (int j : d->params.joints) d->columns.push_back(robot_index[j]);
      hand_data.push_back(std::move(d));
    }
  }
}


// q, q̇, q̈ of every robot joint at a sample for unknowns x
void FitProblem::SampleState(const std::vector<double>& x, const SampleWeight& w, Eigen::VectorXd* q, Eigen::VectorXd* qd,
                 Eigen::VectorXd* qdd) const {
  const int n = in.robot->num_joints();
  q->setZero(n);
  qd->setZero(n);
  qdd->setZero(n);
  double p[4];
  for (int j = 0; j < layout.start.num_joints(); ++j) {
    layout.SpanPoints(x, j, w.span, p);
    const int r = robot_index[j];
    for (int c = 0; c < 4; ++c) {
      (*q)[r] += w.value[c] * p[c];
      (*qd)[r] += w.velocity[c] * p[c];
      (*qdd)[r] += w.acceleration[c] * p[c];
    }
  }
}

// dτ/dx for one torque sample: the chain rule mapped onto its unknowns
void FitProblem::TorqueJacobian(InverseDynamics& dyn, TorqueSampleData& d, const std::vector<double>& x,
                              bool few_columns) const {
  Eigen::VectorXd q, qd, qdd;
  SampleState(x, d.weight, &q, &qd, &qdd);
  Eigen::MatrixXd dq, dqd, mass;
  Eigen::VectorXd tau;
  if (few_columns && 2 * static_cast<int>(d.columns.size()) <= in.robot->num_joints())
    TorqueAndPartialsOfColumns(dyn, q, qd, qdd, d.columns, &tau, &dq, &dqd, &mass);
  else
    TorqueAndPartials(dyn, q, qd, qdd, d.columns, &tau, &dq, &dqd, &mass);
  std::vector<int> rows;
  for (const TorqueRow& r : torque_rows) rows.push_back(r.robot_index);
  d.tau = tau;
  d.tau0.resize(rows.size());
  for (size_t r = 0; r < rows.size(); ++r) d.tau0[r] = tau[rows[r]];
  d.x0.resize(d.params.vars.size());
  for (size_t b = 0; b < d.params.vars.size(); ++b) d.x0[b] = x[d.params.vars[b]];
  const Eigen::MatrixXd jp = ChainRuleJacobian(dq, dqd, mass, d.weight, rows);
  d.jac = Eigen::MatrixXd::Zero(rows.size(), d.params.vars.size());
  for (size_t jj = 0; jj < d.params.joints.size(); ++jj)
    for (int c = 0; c < 4; ++c)
      if (d.params.slot[jj][c] >= 0) d.jac.col(d.params.slot[jj][c]) += jp.col(4 * jj + c);
}


void FitProblem::HandEvaluate(HandSampleData& d, const std::vector<double>& x, bool jacobian) const {
  Eigen::VectorXd q, qd, qdd;
  SampleState(x, d.weight, &q, &qd, &qdd);
  d.fk = in.robot->HandPosition(d.side, q);
  d.jac_valid = false;
  if (!jacobian) return;
  // forward kinematics Jacobian by forward differences, chained with B0
  d.jac = Eigen::MatrixXd::Zero(3, d.params.vars.size());
  for (size_t jj = 0; jj < d.params.joints.size(); ++jj) {
    const int r = d.columns[jj];
    const double h = kTorqueFdStep * std::max(1.0, std::abs(q[r]));
    Eigen::VectorXd qh = q;
    qh[r] += h;
    const Eigen::Vector3d dfk = (in.robot->HandPosition(d.side, qh) - d.fk) / h;
    for (int c = 0; c < 4; ++c)
      if (d.params.slot[jj][c] >= 0) d.jac.col(d.params.slot[jj][c]) += dfk * d.weight.value[c];
  }
  d.jac_valid = true;
}


// τ at every grid sample for x (both threads)
Eigen::MatrixXd FitProblem::AllTorques(const std::vector<double>& x) {
  Eigen::MatrixXd tau(grid.size(), in.robot->num_joints());
  ParallelFor(static_cast<int>(grid.size()), num_threads(), [&](int t, int g) {
    Eigen::VectorXd q, qd, qdd;
    SampleState(x, grid[g], &q, &qd, &qdd);
    tau.row(g) = dynamics[t]->Compute(q, qd, qdd).transpose();
  });
  return tau;
}


void FitProblem::LinearizeTorque(const std::vector<double>& x, const std::vector<int>& ids, bool few_columns) {
  ParallelFor(static_cast<int>(ids.size()), num_threads(),
              [&](int t, int i) { TorqueJacobian(*dynamics[t], *torque_data[ids[i]], x, few_columns); });
}

std::array<double, 4> PointsAt(const SpanParams& sp, int jj, const std::vector<double>& x) {
  std::array<double, 4> p{};
  for (int c = 0; c < 4; ++c) p[c] = sp.slot[jj][c] >= 0 ? x[sp.vars[sp.slot[jj][c]]] : sp.fixed[jj][c];
  return p;
}

void FitJointLeastSquares(const JointTrajectory& reference, const ProblemLayout& layout, int joint,
                          std::vector<double>* x) {
  const CubicSpline& s = layout.start;
  const int col = reference.JointIndex(s.joint_names()[joint]);
  if (col < 0) return;
  std::vector<int> vars;
  for (int v = 0; v < layout.num_vars; ++v)
    if (layout.var_joint[v] == joint) vars.push_back(v);
  if (vars.empty()) return;
  const int first = vars.front();
  const int nv = static_cast<int>(vars.size());
  const std::vector<SampleWeight> w = ComputeSampleWeights(s.t0_s(), s.knot_period_s(), s.num_spans(), reference.t0_s,
                                                           reference.rate_hz, reference.num_samples());
  // normal equations of thesis eq. (5.1) for this joint
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nv);
  Eigen::VectorXd diag = Eigen::VectorXd::Zero(nv);
  for (int n = 0; n < reference.num_samples(); ++n) {
    int idx[4];
    double a[4] = {0, 0, 0, 0};
    double fixed = 0.0;
    for (int c = 0; c < 4; ++c) {
      const int v = layout.var(w[n].span + c, joint);
      idx[c] = v >= 0 ? v - first : -1;
      if (v < 0) fixed += w[n].value[c] * s.control_points()(w[n].span + c, joint);
    }
    // merge tied control points onto their unknown
    for (int c = 0; c < 4; ++c) {
      if (idx[c] < 0) continue;
      a[c] = w[n].value[c];
      for (int e = 0; e < c; ++e)
        if (idx[e] == idx[c]) {
          a[e] += a[c];
          a[c] = 0.0;
          idx[c] = -1;
          break;
        }
    }
    const double b = reference.angles(n, col) - fixed;
    for (int c = 0; c < 4; ++c) {
      if (idx[c] < 0) continue;
      rhs[idx[c]] += a[c] * b;
      for (int e = 0; e < 4; ++e)
        if (idx[e] >= 0) triplets.emplace_back(idx[c], idx[e], a[c] * a[e]);
      diag[idx[c]] += a[c] * a[c];
    }
  }
  // unknowns no sample sees keep their value (tiny Tikhonov term towards it)
  for (int i = 0; i < nv; ++i) {
    const double reg = diag[i] > 0.0 ? 1e-14 : 1.0;
    triplets.emplace_back(i, i, reg);
    rhs[i] += reg * (*x)[first + i];
  }
  Eigen::SparseMatrix<double> normal(nv, nv);
  normal.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(normal);
  if (ldlt.info() != Eigen::Success) return;
  const Eigen::VectorXd z = ldlt.solve(rhs);
  for (int i = 0; i < nv; ++i) (*x)[first + i] = z[i];
}

}  // namespace odori::fit_internal
