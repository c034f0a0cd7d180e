#include "fit/alm_solver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <thread>

#include <Eigen/Eigenvalues>
#include <Eigen/Sparse>
#include <ceres/ceres.h>

#include "fit/collision_family.h"
#include "fit/span_params.h"
#include "fit/torque_jacobian.h"
#include "spline/basis.h"
#include "spline/sample_weights.h"
#include "spline/spline_extrema.h"

namespace odori::fit_internal {
namespace {

constexpr double kMuStart = 1000.0;    // first penalty weight (constraints are normalized)
constexpr double kMuGrowth = 10.0;     // when the violation did not fall by kMuProgress
constexpr double kMuProgress = 0.25;
constexpr double kMuMax = 1e12;
constexpr int kInnerIterations = 100;  // Ceres iterations per round (inexact inner solves stalled the loop)
// A refinement refit (warm start) at T/2 or T/4 needs more: at 100 its inner
// solves never converged, the penalty climbed to 1e12 and the salsa's level-2
// refits were rejected; at 300 both levels are kept on both CMU clips.
constexpr int kInnerIterationsWarm = 300;
// max min(lambda, -g) over the normalized constraints at the stop: a
// multiplier may remain on a constraint up to 1e-4 of its target inside it
// (IPOPT's default compl_inf_tol); 1e-6 cost rounds that moved nothing.
constexpr double kStopComplementarity = 1e-4;
// How far past the targets (in units of the margin) the stop allows: the
// targets sit the margin inside the limits, so half of it still leaves every
// peak below (1 - m/2) x limit; the stop also demands every peak <= limit.
// 0.05 cost two rounds that moved RMS in the sixth digit. A refinement refit
// (warm start) keeps 0.05: it is accepted only when its error does not rise
// above its start's, which the looser stop left to chance.
constexpr double kStopFraction = 0.5;
constexpr double kStopFractionWarm = 0.05;
constexpr double kStallRatio = 0.99;           // a round that kept this much of the violation made no progress
constexpr double kStallMuFactor = 1e-4;        // penalty relaxation after a stall
constexpr double kBoundTouch = 1e-12;  // |x - bound| counted as on the bound [rad]
// A round is undone when it leaves a pair deeper below the collision target
// than the round before by more than this (in units of kCollisionScale:
// 0.5 = 5 mm), and deeper than this below it.
constexpr double kCollisionRevert = 0.5;

std::string Format(const char* fmt, double a) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, a);
  return buf;
}

// Thesis eq. (5.1) on one span of one joint, compressed: the span's samples
// give sum_s (w_s . p - θ_s)^2 = |W p - θ|^2 = |L p - c|^2 + const with
// W^T W = V D V^T, L = D^(1/2) V^T, c = D^(-1/2) V^T W^T θ (rows with D = 0
// dropped). Same minimizer and gradient as the 40 raw residuals, 4 rows.
class SpanDataCost : public ceres::CostFunction {
 public:
  SpanDataCost(SpanParams params, const std::vector<std::array<double, 4>>& weights,
               const std::vector<double>& theta)
      : params_(std::move(params)) {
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
      rows_.push_back(std::sqrt(d) * v);
      rhs_.push_back(v.dot(wtt) / std::sqrt(d));
    }
    set_num_residuals(static_cast<int>(rows_.size()));
    for (size_t b = 0; b < params_.vars.size(); ++b) mutable_parameter_block_sizes()->push_back(1);
    jac_ = Eigen::MatrixXd::Zero(rows_.size(), params_.vars.size());
    for (size_t r = 0; r < rows_.size(); ++r)
      for (int c = 0; c < 4; ++c)
        if (params_.slot[0][c] >= 0) jac_(r, params_.slot[0][c]) += rows_[r][c];
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const std::array<double, 4> p = PointsFrom(params_, 0, parameters);
    for (size_t r = 0; r < rows_.size(); ++r) {
      const Eigen::Vector4d& l = rows_[r];
      residuals[r] = l[0] * p[0] + l[1] * p[1] + l[2] * p[2] + l[3] * p[3] - rhs_[r];
    }
    if (jacobians)
      for (size_t b = 0; b < params_.vars.size(); ++b)
        if (jacobians[b])
          for (size_t r = 0; r < rows_.size(); ++r) jacobians[b][r] = jac_(r, b);
    return true;
  }
  bool empty() const { return rows_.empty(); }

 private:
  SpanParams params_;
  std::vector<Eigen::Vector4d> rows_;
  std::vector<double> rhs_;
  Eigen::MatrixXd jac_;
};

// One velocity or acceleration constraint of a span: |d^order q / dt^order (u)| <= limit.
struct SpanConstraint {
  int joint = 0;
  int span = 0;
  int order = 1;        // 1 velocity, 2 acceleration
  double u = 0.0;         // local time of a point constraint
  bool interior = false;  // the interior (between-knot) velocity constraint (exact mode)
  double limit = 0.0;   // the limit itself
  double target = 0.0;  // (1 - margin) limit, what the loop aims at
};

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

// Augmented Lagrangian residuals sqrt(mu) max(0, g + lambda/mu) of the
// constraints of one span of one joint, g = (|value| - target) / target.
class SpanLimitCost : public ceres::CostFunction {
 public:
  SpanLimitCost(SpanParams params, std::vector<int> constraint_ids, const std::vector<SpanConstraint>* all,
                const std::vector<double>* lambda, const double* mu, double knot_period_s)
      : params_(std::move(params)),
        ids_(std::move(constraint_ids)),
        all_(all),
        lambda_(lambda),
        mu_(mu),
        knot_period_s_(knot_period_s) {
    set_num_residuals(static_cast<int>(ids_.size()));
    for (size_t b = 0; b < params_.vars.size(); ++b) mutable_parameter_block_sizes()->push_back(1);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const std::array<double, 4> p = PointsFrom(params_, 0, parameters);
    const double mu = *mu_;
    const double sqrt_mu = std::sqrt(mu);
    const int nb = static_cast<int>(params_.vars.size());
    for (size_t r = 0; r < ids_.size(); ++r) {
      const SpanConstraint& c = (*all_)[ids_[r]];
      std::array<double, 4> dg{};
      const double a = ConstraintG(c, p, knot_period_s_, &dg) + (*lambda_)[ids_[r]] / mu;
      residuals[r] = a > 0.0 ? sqrt_mu * a : 0.0;
      if (!jacobians) continue;
      for (int b = 0; b < nb; ++b)
        if (jacobians[b]) jacobians[b][r] = 0.0;
      if (a <= 0.0) continue;
      for (int i = 0; i < 4; ++i)
        if (params_.slot[0][i] >= 0 && jacobians[params_.slot[0][i]])
          jacobians[params_.slot[0][i]][r] += sqrt_mu * dg[i];
    }
    return true;
  }

 private:
  SpanParams params_;
  std::vector<int> ids_;
  const std::vector<SpanConstraint>* all_;
  const std::vector<double>* lambda_;
  const double* mu_;
  double knot_period_s_;
};

// A joint with a torque limit: row of the torque constraint.
struct TorqueRow {
  int robot_index = 0;
  int spline_joint = 0;
  double limit = 0.0;
  double target = 0.0;
};

// One torque sample: its span, the unknowns it depends on, and the cache
// the evaluation callback fills.
struct TorqueSampleData {
  int grid_index = 0;
  SampleWeight weight;
  SpanParams params;         // joints with unknowns in the span
  std::vector<int> columns;  // robot index of params.joints
  Eigen::VectorXd tau;       // exact τ at the current point, robot order [N m] (callback)
  // Jacobian at the outer iterate x0 (frozen during an inner solve)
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

// Torque limits of some rows of one sample: τ and its chain-rule Jacobian
// exact at every evaluation (computed by the evaluation callback on both
// threads). Rows are grouped by the unknowns they really depend on (an arm's
// torque does not see the other arm), which keeps the normal equations sparse.
class TorqueCost : public ceres::CostFunction {
 public:
  TorqueCost(const TorqueSampleData* data, std::vector<int> rows, std::vector<int> robot_rows, std::vector<int> cols,
             std::vector<double> target, std::vector<const double*> lambda, const double* mu)
      : data_(data),
        rows_(std::move(rows)),
        robot_rows_(std::move(robot_rows)),
        cols_(std::move(cols)),
        target_(std::move(target)),
        lambda_(std::move(lambda)),
        mu_(mu) {
    for (int c : cols_) vars_.push_back(data_->params.vars[c]);
    set_num_residuals(static_cast<int>(target_.size()));
    for (size_t b = 0; b < vars_.size(); ++b) mutable_parameter_block_sizes()->push_back(1);
  }
  const std::vector<int>& vars() const { return vars_; }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double mu = *mu_;
    const double sqrt_mu = std::sqrt(mu);
    const int nb = static_cast<int>(vars_.size());
    const int nr = static_cast<int>(target_.size());
    for (int r = 0; r < nr; ++r) {
      const double tau = data_->tau[robot_rows_[r]];
      const double a = (std::abs(tau) - target_[r]) / target_[r] + *lambda_[r] / mu;
      residuals[r] = a > 0.0 ? sqrt_mu * a : 0.0;
      if (!jacobians) continue;
      const double f = a > 0.0 ? sqrt_mu * (tau >= 0.0 ? 1.0 : -1.0) / target_[r] : 0.0;
      for (int b = 0; b < nb; ++b)
        if (jacobians[b]) jacobians[b][r] = f * data_->jac(rows_[r], cols_[b]);
    }
    return true;
  }

 private:
  const TorqueSampleData* data_;
  std::vector<int> rows_, robot_rows_, cols_;
  std::vector<int> vars_;
  std::vector<double> target_;
  std::vector<const double*> lambda_;
  const double* mu_;
};

class HandCost : public ceres::CostFunction {
 public:
  HandCost(const HandSampleData* data, double sqrt_weight) : data_(data), sqrt_weight_(sqrt_weight) {
    set_num_residuals(3);
    for (size_t b = 0; b < data_->params.vars.size(); ++b) mutable_parameter_block_sizes()->push_back(1);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    for (int i = 0; i < 3; ++i) residuals[i] = sqrt_weight_ * (data_->fk[i] - data_->target[i]);
    if (!jacobians) return true;
    if (!data_->jac_valid) return false;
    for (size_t b = 0; b < data_->params.vars.size(); ++b)
      if (jacobians[b])
        for (int i = 0; i < 3; ++i) jacobians[b][i] = sqrt_weight_ * data_->jac(i, b);
    return true;
  }

 private:
  const HandSampleData* data_;
  double sqrt_weight_;
};

// Angle limit of one unknown in the augmented Lagrangian: lower' <= x <= upper'
// where lower', upper' are the buffered bounds moved inside by the margin.
// Residuals sqrt(mu) max(0, g + lambda/mu) with g = (lower' - x) / range and
// (x - upper') / range, normalized by the joint's range like the other limits.
class BoundCost : public ceres::SizedCostFunction<2, 1> {
 public:
  BoundCost(double lower, double upper, double range, const double* lambda, const double* mu)
      : lower_(lower), upper_(upper), range_(range), lambda_(lambda), mu_(mu) {}
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double x = parameters[0][0], mu = *mu_, sqrt_mu = std::sqrt(mu);
    const double a_lo = (lower_ - x) / range_ + lambda_[0] / mu, a_hi = (x - upper_) / range_ + lambda_[1] / mu;
    residuals[0] = a_lo > 0.0 ? sqrt_mu * a_lo : 0.0;
    residuals[1] = a_hi > 0.0 ? sqrt_mu * a_hi : 0.0;
    if (jacobians && jacobians[0]) {
      jacobians[0][0] = a_lo > 0.0 ? -sqrt_mu / range_ : 0.0;
      jacobians[0][1] = a_hi > 0.0 ? sqrt_mu / range_ : 0.0;
    }
    return true;
  }

 private:
  double lower_, upper_, range_;
  const double* lambda_;  // [lower, upper]
  const double* mu_;
};

// The whole problem: data, constraints, multipliers and the callback state.
class AlmProblem : public ceres::EvaluationCallback {
 public:
  AlmProblem(const SolverInput& input, const ProblemLayout& layout) : in_(input), layout_(layout) {
    const CubicSpline& s = layout_.start;
    const RobotModel& robot = *in_.robot;
    const FitOptions& opt = *in_.options;
    const int nj = s.num_joints();
    knot_period_s_ = s.knot_period_s();
    // robot joints of the spline
    for (int j = 0; j < nj; ++j) {
      const int r = robot.JointIndex(s.joint_names()[j]);
      if (r < 0)
        throw std::invalid_argument("fit: joint " + s.joint_names()[j] + " of the reference is not in the model " +
                                    robot.path());
      robot_index_.push_back(r);
    }
    // dynamics: the caller's instance for thread 0, clones for the others
    const int threads = std::max(1, opt.num_threads);
    dynamics_.push_back(in_.dynamics);
    for (int t = 1; t < threads; ++t) {
      clones_.push_back(in_.dynamics->Clone());
      dynamics_.push_back(clones_.back().get());
    }
    BuildData();
    BuildBounds();
    if (in_.enforce_limits) {
      BuildSpanConstraints();
      BuildTorque();
      if (opt.limits.collision_margin_m)
        collision_ = std::make_unique<CollisionFamily>(layout_, robot_index_, robot, *opt.limits.collision_margin_m,
                                                       in_.reference->rate_hz, opt.limit_margin, threads, &mu_);
    }
    BuildHands();
  }

  int num_threads() const { return static_cast<int>(dynamics_.size()); }
  std::vector<std::string>& infeasible() { return infeasible_; }

  // thesis eq. (5.1) blocks, one per joint and span with unknowns
  void BuildData() {
    const JointTrajectory& ref = *in_.reference;
    const CubicSpline& s = layout_.start;
    const std::vector<SampleWeight> w =
        ComputeSampleWeights(s.t0_s(), s.knot_period_s(), s.num_spans(), ref.t0_s, ref.rate_hz, ref.num_samples());
    std::vector<std::vector<int>> by_span(s.num_spans());
    for (int n = 0; n < ref.num_samples(); ++n) by_span[w[n].span].push_back(n);
    for (int j = 0; j < s.num_joints(); ++j) {
      const int col = ref.JointIndex(s.joint_names()[j]);
      if (col < 0) continue;
      for (int k = 0; k < s.num_spans(); ++k) {
        if (by_span[k].empty() || !layout_.SpanHasVars(j, k)) continue;
        std::vector<std::array<double, 4>> weights;
        std::vector<double> theta;
        for (int n : by_span[k]) {
          weights.push_back(w[n].value);
          theta.push_back(ref.angles(n, col));
        }
        auto cost = std::make_unique<SpanDataCost>(MakeSpanParams(layout_, {j}, k, false), weights, theta);
        if (cost->empty()) continue;
        data_costs_.push_back(std::move(cost));
        data_vars_.push_back(MakeSpanParams(layout_, {j}, k, false).vars);
      }
    }
  }

  // angle limit: the unknowns bounded to [lower + buffer, upper - buffer]
  void BuildBounds() {
    const LimitOptions& lim = in_.options->limits;
    const CubicSpline& s = layout_.start;
    lower_.assign(layout_.num_vars, -std::numeric_limits<double>::infinity());
    upper_.assign(layout_.num_vars, std::numeric_limits<double>::infinity());
    if (!lim.angle_buffer_rad) return;
    const double buf = *lim.angle_buffer_rad;
    std::vector<bool> reported(s.num_joints(), false);
    for (int j = 0; j < s.num_joints(); ++j) {
      const JointInfo& info = in_.robot->joints()[robot_index_[j]];
      const double lo = info.range_lower + buf, hi = info.range_upper - buf;
      bool has_vars = false;
      for (int i = 0; i < s.num_control_points(); ++i) has_vars |= layout_.var(i, j) >= 0;
      if (!has_vars) continue;
      if (lo > hi) {
        infeasible_.push_back("infeasible: " + info.name + " at t=" + Format("%.3f", s.t0_s()) +
                              " s: buffered range [" + Format("%.4f", lo) + ", " + Format("%.4f", hi) +
                              "] rad is empty (angle_buffer_rad " + Format("%.4f", buf) + ")");
        continue;
      }
      // fixed control points of a joint being optimized must lie inside too
      for (int i = 0; i < s.num_control_points() && !reported[j]; ++i) {
        if (layout_.var(i, j) >= 0) continue;
        const double p = s.control_points()(i, j);
        if (p < lo - kBoundTouch || p > hi + kBoundTouch) {
          const double by = p < lo ? lo - p : p - hi;
          const double t = s.t0_s() + std::clamp(i - 1, 0, s.num_spans()) * s.knot_period_s();
          infeasible_.push_back("infeasible: " + info.name + " at t=" + Format("%.3f", t) +
                                " s: fixed control point p" + std::to_string(i) + " = " + Format("%.4f", p) +
                                " rad outside [" + Format("%.4f", lo) + ", " + Format("%.4f", hi) + "] by " +
                                Format("%.4g", by) + " rad");
          reported[j] = true;
        }
      }
      for (int v = 0; v < layout_.num_vars; ++v)
        if (layout_.var_joint[v] == j) {
          lower_[v] = lo;
          upper_[v] = hi;
        }
    }
    lambda_bound_.assign(2 * layout_.num_vars, 0.0);
    for (int v = 0; v < layout_.num_vars; ++v) {
      if (!std::isfinite(lower_[v])) continue;
      const double inset = 0.1 * in_.options->limit_margin * (upper_[v] - lower_[v]);
      bound_vars_.push_back(v);
      bound_costs_.push_back(std::make_unique<BoundCost>(lower_[v] + inset, upper_[v] - inset,
                                                         std::max(upper_[v] - lower_[v], 1e-9),
                                                         &lambda_bound_[2 * v], &mu_));
    }
  }

  // velocity (exact or thesis points) and acceleration (knots), per span with unknowns
  void BuildSpanConstraints() {
    const LimitOptions& lim = in_.options->limits;
    const CubicSpline& s = layout_.start;
    const int ns = s.num_spans();
    for (int j = 0; j < s.num_joints(); ++j) {
      const JointInfo& info = in_.robot->joints()[robot_index_[j]];
      const bool vel = lim.velocity_scale.has_value();
      const bool acc = lim.acceleration_limit.has_value();
      if (!vel && !acc) continue;
      bool any = false;
      for (int k = 0; k < ns; ++k) any |= layout_.SpanHasVars(j, k);
      if (!any) continue;
      for (int k = 0; k < ns; ++k) {
        if (!layout_.SpanHasVars(j, k)) continue;
        const bool last_edge = k == ns - 1 || !layout_.SpanHasVars(j, k + 1);
        std::vector<int> ids;
        auto add = [&](int order, double u, bool interior, double limit) {
          SpanConstraint c;
          c.joint = j;
          c.span = k;
          c.order = order;
          c.u = u;
          c.interior = interior;
          c.limit = limit;
          c.target = (1.0 - in_.options->limit_margin) * limit;
          ids.push_back(static_cast<int>(constraints_.size()));
          constraints_.push_back(c);
        };
        if (vel) {
          const double v = *lim.velocity_scale * info.velocity_limit;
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
        limit_costs_.push_back(std::make_unique<SpanLimitCost>(MakeSpanParams(layout_, {j}, k, false), ids,
                                                               &constraints_, &lambda_span_, &mu_, knot_period_s_));
        limit_vars_.push_back(MakeSpanParams(layout_, {j}, k, false).vars);
      }
    }
    lambda_span_.assign(constraints_.size(), 0.0);
  }

  // torque rows (optimized joints) and samples (every 200 Hz sample or knots)
  void BuildTorque() {
    const LimitOptions& lim = in_.options->limits;
    if (!lim.torque_scale) return;
    const CubicSpline& s = layout_.start;
    for (int j = 0; j < s.num_joints(); ++j) {
      bool has_vars = false;
      for (int i = 0; i < s.num_control_points(); ++i) has_vars |= layout_.var(i, j) >= 0;
      if (!has_vars) continue;
      TorqueRow row;
      row.robot_index = robot_index_[j];
      row.spline_joint = j;
      row.limit = TorqueLimit(lim, row.robot_index, in_.robot->joints()[row.robot_index].effort_limit);
      row.target = (1.0 - in_.options->limit_margin) * row.limit;
      torque_rows_.push_back(row);
    }
    if (torque_rows_.empty()) return;
    const double rate = in_.reference->rate_hz;
    if (lim.torque_samples == TorqueSamples::kAll) {
      const int n = static_cast<int>(std::floor((s.end_time_s() - s.t0_s()) * rate + 1e-9)) + 1;
      grid_ = ComputeSampleWeights(s.t0_s(), s.knot_period_s(), s.num_spans(), s.t0_s(), rate, n);
    } else {
      grid_ = ComputeSampleWeights(s.t0_s(), s.knot_period_s(), s.num_spans(), s.t0_s(), 1.0 / s.knot_period_s(),
                                   s.num_spans() + 1);
    }
    std::vector<int> all(s.num_joints());
    for (int j = 0; j < s.num_joints(); ++j) all[j] = j;
    torque_of_grid_.assign(grid_.size(), -1);
    for (size_t g = 0; g < grid_.size(); ++g) {
      if (!layout_.SpanHasAnyVars(grid_[g].span)) continue;
      auto d = std::make_unique<TorqueSampleData>();
      d->grid_index = static_cast<int>(g);
      d->weight = grid_[g];
      d->params = MakeSpanParams(layout_, all, grid_[g].span, true);
      for (int j : d->params.joints) d->columns.push_back(robot_index_[j]);
      torque_of_grid_[g] = static_cast<int>(torque_data_.size());
      torque_data_.push_back(std::move(d));
    }
    lambda_tau_.assign(grid_.size() * torque_rows_.size(), 0.0);
  }

  // thesis eq. (5.2): hand samples on the configured intervals
  void BuildHands() {
    const HandOptions& hand = in_.options->hand;
    if (!in_.hands || hand.intervals_s.empty() || hand.weight <= 0.0) return;
    const JointTrajectory& ref = *in_.reference;
    const CubicSpline& s = layout_.start;
    const std::vector<SampleWeight> w =
        ComputeSampleWeights(s.t0_s(), s.knot_period_s(), s.num_spans(), ref.t0_s, ref.rate_hz, ref.num_samples());
    for (int side = 0; side < 2; ++side) {
      const Eigen::MatrixXd& targets = side == 0 ? in_.hands->right : in_.hands->left;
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
        d->params = MakeSpanParams(layout_, chain, w[n].span, true);
        if (d->params.vars.empty()) continue;
        for (int j : d->params.joints) d->columns.push_back(robot_index_[j]);
        hand_data_.push_back(std::move(d));
      }
    }
    const double sqrt_w = std::sqrt(hand.weight);
    for (const auto& d : hand_data_) hand_costs_.push_back(std::make_unique<HandCost>(d.get(), sqrt_w));
  }

  // q, q̇, q̈ of every robot joint at a sample for unknowns x
  void SampleState(const std::vector<double>& x, const SampleWeight& w, Eigen::VectorXd* q, Eigen::VectorXd* qd,
                   Eigen::VectorXd* qdd) const {
    const int n = in_.robot->num_joints();
    q->setZero(n);
    qd->setZero(n);
    qdd->setZero(n);
    double p[4];
    for (int j = 0; j < layout_.start.num_joints(); ++j) {
      layout_.SpanPoints(x, j, w.span, p);
      const int r = robot_index_[j];
      for (int c = 0; c < 4; ++c) {
        (*q)[r] += w.value[c] * p[c];
        (*qd)[r] += w.velocity[c] * p[c];
        (*qdd)[r] += w.acceleration[c] * p[c];
      }
    }
  }

  // dτ/dx for one torque sample: the chain rule mapped onto its unknowns
  void TorqueJacobian(InverseDynamics& dyn, TorqueSampleData& d, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const {
    Eigen::MatrixXd dq, dqd, mass;
    Eigen::VectorXd tau;
    TorqueAndPartials(dyn, q, qd, qdd, d.columns, &tau, &dq, &dqd, &mass);
    std::vector<int> rows;
    for (const TorqueRow& r : torque_rows_) rows.push_back(r.robot_index);
    d.tau = tau;
    d.tau0.resize(rows.size());
    for (size_t r = 0; r < rows.size(); ++r) d.tau0[r] = tau[rows[r]];
    d.x0.resize(d.params.vars.size());
    for (size_t b = 0; b < d.params.vars.size(); ++b) d.x0[b] = (*x_)[d.params.vars[b]];
    const Eigen::MatrixXd jp = ChainRuleJacobian(dq, dqd, mass, d.weight, rows);
    d.jac = Eigen::MatrixXd::Zero(rows.size(), d.params.vars.size());
    for (size_t jj = 0; jj < d.params.joints.size(); ++jj)
      for (int c = 0; c < 4; ++c)
        if (d.params.slot[jj][c] >= 0) d.jac.col(d.params.slot[jj][c]) += jp.col(4 * jj + c);
  }

  bool AnyTorqueRowActive(const TorqueSampleData& d) const {
    const size_t base = static_cast<size_t>(d.grid_index) * torque_rows_.size();
    for (size_t r = 0; r < torque_rows_.size(); ++r) {
      const TorqueRow& row = torque_rows_[r];
      const double a = (std::abs(d.tau[row.robot_index]) - row.target) / row.target + lambda_tau_[base + r] / mu_;
      if (a > 0.0) return true;
    }
    return false;
  }

  // Linearizes the torque of every active sample at x (both threads) and
  // builds the cost blocks of its rows near their limit.
  void LinearizeTorque(std::vector<double>* x) {
    x_ = x;
    ParallelFor(static_cast<int>(active_.size()), num_threads(), [&](int t, int i) {
      TorqueSampleData& d = *torque_data_[active_[i]];
      Eigen::VectorXd q, qd, qdd;
      SampleState(*x, d.weight, &q, &qd, &qdd);
      TorqueJacobian(*dynamics_[t], d, q, qd, qdd);
    });
    torque_costs_.clear();
    const size_t nr = torque_rows_.size();
    for (int i : active_) {
      const TorqueSampleData& d = *torque_data_[i];
      const size_t base = static_cast<size_t>(d.grid_index) * nr;
      // rows near their limit, grouped by the unknowns they depend on
      std::map<std::vector<int>, std::vector<int>> groups;
      for (size_t r = 0; r < nr; ++r) {
        const TorqueRow& row = torque_rows_[r];
        if (!(forced_[i] || lambda_tau_[base + r] > 0.0 || std::abs(d.tau0[r]) >= kTorqueScreenRatio * row.limit))
          continue;
        std::vector<int> cols;
        for (int b = 0; b < d.jac.cols(); ++b)
          if (d.jac(r, b) != 0.0) cols.push_back(b);
        groups[cols].push_back(static_cast<int>(r));
      }
      for (const auto& [cols, rows] : groups) {
        if (cols.empty()) continue;
        std::vector<int> robot_rows;
        std::vector<double> target;
        std::vector<const double*> lambda;
        for (int r : rows) {
          robot_rows.push_back(torque_rows_[r].robot_index);
          target.push_back(torque_rows_[r].target);
          lambda.push_back(&lambda_tau_[base + r]);
        }
        torque_costs_.push_back(
            std::make_unique<TorqueCost>(&d, rows, std::move(robot_rows), cols, std::move(target), std::move(lambda), &mu_));
      }
    }
  }

  void HandEvaluate(HandSampleData& d, bool jacobian) const {
    Eigen::VectorXd q, qd, qdd;
    SampleState(*x_, d.weight, &q, &qd, &qdd);
    d.fk = in_.robot->HandPosition(d.side, q);
    d.jac_valid = false;
    if (!jacobian) return;
    // forward kinematics Jacobian by forward differences, chained with B0
    d.jac = Eigen::MatrixXd::Zero(3, d.params.vars.size());
    for (size_t jj = 0; jj < d.params.joints.size(); ++jj) {
      const int r = d.columns[jj];
      const double h = kTorqueFdStep * std::max(1.0, std::abs(q[r]));
      Eigen::VectorXd qh = q;
      qh[r] += h;
      const Eigen::Vector3d dfk = (in_.robot->HandPosition(d.side, qh) - d.fk) / h;
      for (int c = 0; c < 4; ++c)
        if (d.params.slot[jj][c] >= 0) d.jac.col(d.params.slot[jj][c]) += dfk * d.weight.value[c];
    }
    d.jac_valid = true;
  }

  // ceres::EvaluationCallback: the hand term (forward kinematics) for the
  // current point, both threads, fixed partition (deterministic)
  void PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) override {
    if (new_evaluation_point || evaluate_jacobians) {
      ParallelFor(static_cast<int>(active_.size()), num_threads(), [&](int t, int i) {
        TorqueSampleData& d = *torque_data_[active_[i]];
        Eigen::VectorXd q, qd, qdd;
        SampleState(*x_, d.weight, &q, &qd, &qdd);
        d.tau = dynamics_[t]->Compute(q, qd, qdd);
        // the Jacobian only where some torque residual is active (else it is zero)
        if (evaluate_jacobians && AnyTorqueRowActive(d)) TorqueJacobian(*dynamics_[t], d, q, qd, qdd);
      });
    }
    // distances at every new point, their gradients only when Ceres asks for Jacobians
    if (collision_ && (new_evaluation_point || evaluate_jacobians)) collision_->Prepare(*x_, evaluate_jacobians);
    if (new_evaluation_point || evaluate_jacobians) {
      ParallelFor(static_cast<int>(hand_data_.size()), num_threads(), [&](int, int i) {
        HandSampleData& d = *hand_data_[i];
        if (!new_evaluation_point && d.jac_valid) return;
        HandEvaluate(d, evaluate_jacobians);
      });
    }
  }

  // τ at every grid sample for x (both threads)
  Eigen::MatrixXd AllTorques(const std::vector<double>& x) {
    Eigen::MatrixXd tau(grid_.size(), in_.robot->num_joints());
    ParallelFor(static_cast<int>(grid_.size()), num_threads(), [&](int t, int g) {
      Eigen::VectorXd q, qd, qdd;
      SampleState(x, grid_[g], &q, &qd, &qdd);
      tau.row(g) = dynamics_[t]->Compute(q, qd, qdd).transpose();
    });
    return tau;
  }

  // Worst violation of one kind of limit on one joint, for the report.
  struct Worst {
    double ratio = 0.0, peak = 0.0, limit = 0.0, time_s = 0.0;
  };

  // Evaluates every enforced constraint at x: updates the multipliers when
  // `update`, returns the largest normalized violation of the targets and
  // fills `worst` with peak/limit per (joint, kind) above 1. Complementarity
  // is measured with the updated multipliers, max min(lambda+, -g), as in
  // Birgin & Martinez's augmented Lagrangian: a multiplier that the update
  // drops to zero is no longer a violation.
  double Measure(const std::vector<double>& x, bool update, std::map<std::pair<int, int>, Worst>* worst) {
    double max_g = -std::numeric_limits<double>::infinity();
    family_g_.fill(-std::numeric_limits<double>::infinity());
    complementarity_ = 0.0;
    auto step = [&](double* lambda, double g) {
      if (update) *lambda = std::max(0.0, *lambda + mu_ * g);
      complementarity_ = std::max(complementarity_, std::min(*lambda, -g));
    };
    const CubicSpline& s = layout_.start;
    for (size_t i = 0; i < bound_vars_.size(); ++i) {
      const int v = bound_vars_[i];
      const double range = std::max(upper_[v] - lower_[v], 1e-9);
      const double inset = 0.1 * in_.options->limit_margin * (upper_[v] - lower_[v]);
      const double g_lo = (lower_[v] + inset - x[v]) / range, g_hi = (x[v] - upper_[v] + inset) / range;
      max_g = std::max({max_g, g_lo, g_hi});
      family_g_[0] = std::max({family_g_[0], g_lo, g_hi});
      step(&lambda_bound_[2 * v], g_lo);
      step(&lambda_bound_[2 * v + 1], g_hi);
      const double out = std::max(lower_[v] - x[v], x[v] - upper_[v]);
      if (worst && out > 0.0) {
        Worst& w = (*worst)[{layout_.var_joint[v], 0}];
        const int i0 = layout_.var_points[v].front();
        const double t = s.t0_s() + std::clamp(i0 - 1, 0, s.num_spans()) * knot_period_s_;
        if (out > w.ratio) w = {out, x[v], x[v] < lower_[v] ? lower_[v] : upper_[v], t};
      }
    }
    for (size_t i = 0; i < constraints_.size(); ++i) {
      const SpanConstraint& c = constraints_[i];
      double pp[4];
      layout_.SpanPoints(x, c.joint, c.span, pp);
      const std::array<double, 4> p = {pp[0], pp[1], pp[2], pp[3]};
      const double g = ConstraintG(c, p, knot_period_s_, nullptr);
      max_g = std::max(max_g, g);
      family_g_[c.order] = std::max(family_g_[c.order], g);
      step(&lambda_span_[i], g);
      double u = 0.0;
      const double peak = ConstraintPeak(c, p, knot_period_s_, &u);
      const double ratio = peak / c.limit;
      if (worst && ratio > 1.0) {
        Worst& w = (*worst)[{c.joint, c.order}];
        if (ratio > w.ratio) w = {ratio, peak, c.limit, s.t0_s() + (c.span + u) * knot_period_s_};
      }
    }
    if (!torque_rows_.empty()) {
      const size_t nr = torque_rows_.size();
      for (size_t g = 0; g < grid_.size(); ++g) {
        if (torque_of_grid_[g] < 0) continue;  // no unknowns: nothing to enforce
        for (size_t r = 0; r < nr; ++r) {
          const TorqueRow& row = torque_rows_[r];
          const double tau = std::abs(last_tau_(g, row.robot_index));
          const double gv = (tau - row.target) / row.target;
          max_g = std::max(max_g, gv);
          family_g_[3] = std::max(family_g_[3], gv);
          step(&lambda_tau_[g * nr + r], gv);
          const double ratio = tau / row.limit;
          if (worst && ratio > 1.0) {
            Worst& w = (*worst)[{row.spline_joint, 3}];
            const double t = s.t0_s() + (grid_[g].span + grid_[g].u) * knot_period_s_;
            if (ratio > w.ratio) w = {ratio, tau, row.limit, t};
          }
        }
      }
    }
    if (collision_) {
      if (worst) collision_worst_.clear();
      const double gc = collision_->Measure(update, &complementarity_, worst ? &collision_worst_ : nullptr);
      family_g_[4] = gc;
      max_g = std::max(max_g, gc);
    }
    return max_g;
  }

  // Torque samples that broke their target in last_tau_ without being in the
  // last problem: they join every later problem.
  void ForceUnscreened() {
    std::vector<bool> in_problem(torque_data_.size(), false);
    for (int i : active_) in_problem[i] = true;
    for (size_t i = 0; i < torque_data_.size(); ++i) {
      if (in_problem[i] || forced_[i]) continue;
      const int g = torque_data_[i]->grid_index;
      for (const TorqueRow& row : torque_rows_)
        if (std::abs(last_tau_(g, row.robot_index)) > row.target) {
          forced_[i] = true;
          break;
        }
    }
  }

  // Torque samples in the next Ceres problem: near their limit, with a
  // multiplier, or forced in by an earlier round.
  void Screen(bool none) {
    if (forced_.size() != torque_data_.size()) forced_.assign(torque_data_.size(), false);
    active_.clear();
    if (none) return;
    const size_t nr = torque_rows_.size();
    for (size_t i = 0; i < torque_data_.size(); ++i) {
      const int g = torque_data_[i]->grid_index;
      bool keep = false;
      for (size_t r = 0; r < nr && !keep; ++r) {
        const TorqueRow& row = torque_rows_[r];
        keep = forced_[i] || lambda_tau_[g * nr + r] > 0.0 ||
               std::abs(last_tau_(g, row.robot_index)) >= kTorqueScreenRatio * row.limit;
      }
      if (keep) active_.push_back(static_cast<int>(i));
    }
  }

  // One Ceres solve of the current augmented Lagrangian (every limit is in
  // the residuals; with collision rows the angle bounds are also its box), then the
  // first-order optimality check: the gradient must vanish, but for the
  // components that push an unknown on its bound outwards.
  int SolveInner(std::vector<double>* x, std::string* message) {
    x_ = x;
    ceres::Problem::Options po;
    po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    po.evaluation_callback = this;
    ceres::Problem problem(po);
    std::vector<double*> blocks;
    for (int v = 0; v < layout_.num_vars; ++v) {
      problem.AddParameterBlock(&(*x)[v], 1);
      blocks.push_back(&(*x)[v]);
    }
    // With self-collision rows, the angle bounds are also the solve's box
    // (the residuals then only hold the inset): as penalties alone, the
    // collision rows pushed the chest 3% of its range past a bound on the
    // 14 s salsa, and 30 rounds stalled there (certified in 8 with the box).
    // Without such rows, penalties only: Ceres 2.1's projected steps stop
    // 9e-5 short of a bounded least-squares optimum (AlmFitTest.BoundedProblem...).
    if (collision_ && !collision_->costs().empty())
      for (int v : bound_vars_) {
        problem.SetParameterLowerBound(&(*x)[v], 0, lower_[v]);
        problem.SetParameterUpperBound(&(*x)[v], 0, upper_[v]);
      }
    auto add = [&](ceres::CostFunction* cost, const std::vector<int>& vars) {
      std::vector<double*> pb;
      for (int v : vars) pb.push_back(&(*x)[v]);
      problem.AddResidualBlock(cost, nullptr, pb);
    };
    for (size_t i = 0; i < data_costs_.size(); ++i) add(data_costs_[i].get(), data_vars_[i]);
    for (size_t i = 0; i < bound_costs_.size(); ++i) add(bound_costs_[i].get(), {bound_vars_[i]});
    for (size_t i = 0; i < limit_costs_.size(); ++i) add(limit_costs_[i].get(), limit_vars_[i]);
    for (const auto& cost : torque_costs_) add(cost.get(), cost->vars());
    if (collision_)
      for (size_t i = 0; i < collision_->costs().size(); ++i) add(collision_->costs()[i].get(), collision_->cost_vars()[i]);
    for (size_t i = 0; i < hand_costs_.size(); ++i) add(hand_costs_[i].get(), hand_data_[i]->params.vars);

    ceres::Solver::Options so;
    so.minimizer_type = ceres::TRUST_REGION;
    so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    so.use_nonmonotonic_steps = nonmonotonic_;
    so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    so.num_threads = 1;  // the callback parallelizes the expensive terms deterministically
    so.max_num_iterations = in_.warm_start ? kInnerIterationsWarm : kInnerIterations;
    // tight: the constraint terms are tiny next to the data term near the end
    so.function_tolerance = 1e-16;
    so.gradient_tolerance = 1e-10;
    so.parameter_tolerance = 1e-14;
    so.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    *message = summary.message;
    // first-order optimality of the inner problem
    double cost = 0.0;
    std::vector<double> grad;
    ceres::Problem::EvaluateOptions eo;
    eo.parameter_blocks = blocks;
    problem.Evaluate(eo, &cost, nullptr, &grad, nullptr);
    last_kkt_ = 0.0;
    for (int v = 0; v < layout_.num_vars; ++v) {
      const double g = grad[v];
      const bool held = (g > 0.0 && (*x)[v] <= lower_[v] + kBoundTouch) || (g < 0.0 && (*x)[v] >= upper_[v] - kBoundTouch);
      if (!held) last_kkt_ = std::max(last_kkt_, std::abs(g));
    }
    return static_cast<int>(summary.iterations.size()) - 1;
  }

  SolverOutput Run(std::vector<double> x) {
    SolverOutput out;
    // start inside the bounds
    for (int v = 0; v < layout_.num_vars; ++v) x[v] = std::clamp(x[v], lower_[v], upper_[v]);
    const bool has_limits = !bound_vars_.empty() || !constraints_.empty() || !torque_rows_.empty() || collision_;

    mu_ = kMuStart;
    std::string message;
    if (!torque_rows_.empty()) last_tau_ = AllTorques(x);
    if (collision_) collision_->MeasureAll(x);
    double previous = std::numeric_limits<double>::infinity();
    std::map<std::pair<int, int>, Worst> worst;
    const int max_outer = std::max(1, in_.options->max_outer_iterations);
    double collision_violation = collision_ ? collision_->MaxViolation() : 0.0;
    for (int outer = 1; outer <= max_outer; ++outer) {
      const std::vector<double> x_before = x;
      // from a cold start, round 1 without torque when kinematic limits
      // exist: they decide most of it (the start's torque comes from
      // velocities they remove), and a torque block costs a dozen inverse
      // dynamics per evaluation
      Screen(/*none=*/outer == 1 && !in_.warm_start && !constraints_.empty());
      LinearizeTorque(&x);
      // self-collision from the first round: the raw motion often starts in
      // penetration, and only this family pushes the arms out
      if (collision_) collision_->Screen(x);
      out.inner_iterations += SolveInner(&x, &message);
      out.outer_iterations = outer;
      // samples that broke their torque target outside the problem join every later one
      if (!torque_rows_.empty()) {
        last_tau_ = AllTorques(x);
        ForceUnscreened();
      }
      if (collision_) {
        collision_->MeasureAll(x);
        // a round that pushed links deep into each other, where no row was
        // screened in (the salsa: a relaxed penalty put a palm 18 cm into
        // the waist in one round), is undone under a stronger penalty
        const double violation = collision_->MaxViolation();
        if (violation > std::max(collision_violation + kCollisionRevert, kCollisionRevert)) {
          if (trace_) std::fprintf(stderr, "alm round %d: mu %.3g reverted (collision violation %.3g)\n", outer, mu_, violation);
          // the pairs it stepped into become rows; only a round that broke
          // no new pair gets a stronger penalty
          const int added = collision_->ForceNear();
          x = x_before;
          collision_->MeasureAll(x);
          if (!torque_rows_.empty()) last_tau_ = AllTorques(x);
          if (added == 0) mu_ = std::min(kMuMax, mu_ * kMuGrowth);
          stalled_ = 0;
          continue;
        }
        collision_violation = violation;
      }
      worst.clear();
      const double max_g = has_limits ? Measure(x, true, &worst) : -1.0;
      if (trace_) {
        double closest = std::numeric_limits<double>::infinity();
        for (const auto& [pair, w] : collision_worst_) closest = std::min(closest, w.distance_m);
        std::fprintf(stderr, "alm round %d: mu %.3g max_g %.4g compl %.3g worst %zu collision rows %zu below margin %zu (min %.4g m) kkt %.3g g[bound vel acc tau coll] %.3g %.3g %.3g %.3g %.3g\n",
                     outer, mu_, max_g, complementarity_, worst.size(), collision_ ? collision_->costs().size() : 0,
                     collision_worst_.size(), closest, last_kkt_, family_g_[0], family_g_[1], family_g_[2],
                     family_g_[3], family_g_[4]);
      }
      // done: every enforced peak within its limit, the targets (inside by the
      // margin) met to kStopFraction of the margin, and the multipliers
      // complementary (first-order optimal)
      const double close = (in_.warm_start ? kStopFractionWarm : kStopFraction) * in_.options->limit_margin;
      // The collision target sits limit_margin x kCollisionScale (1 µm)
      // above the margin, so its stop is the margin itself: asking for half
      // of that micrometre cost rounds at growing penalty on the 14 s salsa
      // that moved a distance by 0.2 µm.
      const double kinematic_g = *std::max_element(family_g_.begin(), family_g_.begin() + 4);
      const bool collision_met = !collision_ || family_g_[4] <= in_.options->limit_margin;
      if (worst.empty() && collision_worst_.empty() && kinematic_g <= close && collision_met &&
          complementarity_ <= kStopComplementarity) {
        out.converged = true;
        break;
      }
      // stalled (no progress twice): the trust region is stuck at a kink of
      // the penalty; switch the step acceptance and relax the penalty
      stalled_ = max_g > close && max_g >= kStallRatio * previous ? stalled_ + 1 : 0;
      if (stalled_ >= 2) {
        nonmonotonic_ = !nonmonotonic_;
        mu_ = std::max(kMuStart, mu_ * kStallMuFactor);
        stalled_ = 0;
        previous = std::numeric_limits<double>::infinity();
        continue;
      }
      // a stronger penalty only while the targets are not yet met closely
      if (max_g > close && max_g > kMuProgress * previous) mu_ = std::min(kMuMax, mu_ * kMuGrowth);
      previous = max_g;
    }
    out.message = message + (last_kkt_ > kKktTolerance ? " (gradient " + Format("%.3g", last_kkt_) + ")" : "");
    // what is left: one line per joint and kind
    static const char* kKinds[] = {"angle", "velocity", "acceleration", "torque"};
    static const char* kUnits[] = {"rad", "rad/s", "rad/s^2", "N m"};
    for (const auto& [key, w] : worst) {
      const std::string& name = layout_.start.joint_names()[key.first];
      if (key.second == 0) {
        infeasible_.push_back("infeasible: " + name + " at t=" + Format("%.3f", w.time_s) + " s: angle control point " +
                              Format("%.6g", w.peak) + " rad outside the buffered bound " + Format("%.6g", w.limit) +
                              " by " + Format("%.3g", w.ratio) + " rad after " + std::to_string(out.outer_iterations) +
                              " augmented Lagrangian rounds");
        continue;
      }
      infeasible_.push_back("infeasible: " + name + " at t=" + Format("%.3f", w.time_s) + " s: " + kKinds[key.second] +
                            " " + Format("%.6g", w.peak) + " " + kUnits[key.second] + " exceeds the limit " +
                            Format("%.6g", w.limit) + " by " + Format("%.3g", w.peak - w.limit) + " (" +
                            Format("%.9g", w.ratio) + "x) after " + std::to_string(out.outer_iterations) +
                            " augmented Lagrangian rounds");
    }
    for (const auto& [pair, w] : collision_worst_)
      infeasible_.push_back("infeasible: self-collision " + collision_->PairName(pair) + " at t=" +
                            Format("%.3f", w.time_s) + " s: distance " + Format("%.6g", w.distance_m) +
                            " m below the margin " + Format("%.6g", collision_->margin_m()) + " m after " +
                            std::to_string(out.outer_iterations) + " augmented Lagrangian rounds");
    out.infeasible = infeasible_;
    if (!out.infeasible.empty()) out.converged = false;
    out.x = std::move(x);
    return out;
  }

 private:
  const SolverInput& in_;
  const ProblemLayout& layout_;
  double knot_period_s_ = 0.2;
  std::vector<int> robot_index_;
  std::vector<InverseDynamics*> dynamics_;
  std::vector<std::unique_ptr<InverseDynamics>> clones_;
  std::vector<std::string> infeasible_;
  std::vector<double> lower_, upper_;
  std::vector<double> lambda_bound_;  // [2 v] lower, [2 v + 1] upper
  std::vector<int> bound_vars_;
  std::vector<std::unique_ptr<BoundCost>> bound_costs_;

  std::vector<std::unique_ptr<SpanDataCost>> data_costs_;
  std::vector<std::vector<int>> data_vars_;
  std::vector<SpanConstraint> constraints_;
  std::vector<std::unique_ptr<SpanLimitCost>> limit_costs_;
  std::vector<std::vector<int>> limit_vars_;
  std::vector<double> lambda_span_;

  std::vector<TorqueRow> torque_rows_;
  std::vector<SampleWeight> grid_;
  std::vector<int> torque_of_grid_;
  std::vector<std::unique_ptr<TorqueSampleData>> torque_data_;
  std::vector<std::unique_ptr<TorqueCost>> torque_costs_;
  std::vector<double> lambda_tau_;
  std::vector<int> active_;
  std::vector<bool> forced_;
  Eigen::MatrixXd last_tau_;

  std::unique_ptr<CollisionFamily> collision_;  // null: no collision limit
  std::map<int, CollisionFamily::Worst> collision_worst_;

  std::vector<std::unique_ptr<HandSampleData>> hand_data_;
  std::vector<std::unique_ptr<HandCost>> hand_costs_;

  double mu_ = kMuStart;
  double complementarity_ = 0.0;  // max over constraints of min(lambda, -g)
  bool nonmonotonic_ = true;       // Ceres use_nonmonotonic_steps (fewer stalls on the CMU clips)
  int stalled_ = 0;
  std::vector<double>* x_ = nullptr;
  double last_kkt_ = 0.0;
  // max g per family at the last Measure: angle bound, velocity, acceleration, torque, collision
  std::array<double, 5> family_g_{};
  bool trace_ = std::getenv("ODORI_ALM_TRACE") != nullptr;  // one line per round on stderr (development)
};

}  // namespace

SolverOutput SolveAlm(const SolverInput& input, const ProblemLayout& layout, std::vector<double> x0) {
  if (static_cast<int>(x0.size()) != layout.num_vars)
    throw std::invalid_argument("fit: start has " + std::to_string(x0.size()) + " unknowns, layout " +
                                std::to_string(layout.num_vars));
  AlmProblem problem(input, layout);
  if (layout.num_vars == 0) {
    SolverOutput out;
    out.converged = problem.infeasible().empty();
    out.infeasible = problem.infeasible();
    out.message = "no unknowns";
    return out;
  }
  return problem.Run(std::move(x0));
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
