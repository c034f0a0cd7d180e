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

#include <ceres/ceres.h>

#include "fit/alm_costs.h"
#include "fit/collision_family.h"
#include "fit/problem.h"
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
// A round is undone when it leaves a pair deeper below the collision target
// than the round before by more than this (in units of kCollisionScale:
// 0.5 = 5 mm), and deeper than this below it.
constexpr double kCollisionRevert = 0.5;

std::string Format(const char* fmt, double a) { return FormatValue(fmt, a); }

// The whole problem: data, constraints, multipliers and the callback state.
class AlmProblem : public ceres::EvaluationCallback {
 public:
  AlmProblem(const SolverInput& input, const ProblemLayout& layout)
      : in_(input), layout_(layout), p_(input, layout) {
    for (const DataBlock& b : p_.data) {
      data_costs_.push_back(std::make_unique<SpanDataCost>(b));
      data_vars_.push_back(b.params.vars);
    }
    lambda_bound_.assign(2 * layout_.num_vars, 0.0);
    for (int v : bound_vars_)
      bound_costs_.push_back(std::make_unique<BoundCost>(p_.AimLower(v), p_.AimUpper(v), p_.BoundRange(v),
                                                         &lambda_bound_[2 * v], &mu_));
    for (const SpanConstraintGroup& g : p_.span_groups) {
      limit_costs_.push_back(
          std::make_unique<SpanLimitCost>(g.params, g.ids, &constraints_, &lambda_span_, &mu_, knot_period_s_));
      limit_vars_.push_back(g.params.vars);
    }
    lambda_span_.assign(constraints_.size(), 0.0);
    lambda_tau_.assign(grid_.size() * torque_rows_.size(), 0.0);
    if (in_.enforce_limits) collision_ = p_.MakeCollision(&mu_);
    const double sqrt_w = std::sqrt(in_.options->hand.weight);
    for (const auto& d : hand_data_) hand_costs_.push_back(std::make_unique<HandCost>(d.get(), sqrt_w));
  }

  int num_threads() const { return p_.num_threads(); }
  std::vector<std::string>& infeasible() { return infeasible_; }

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
    p_.LinearizeTorque(*x, active_);
    torque_costs_.clear();
    const size_t nr = torque_rows_.size();
    for (int i : active_) {
      const TorqueSampleData& d = *torque_data_[i];
      const size_t base = static_cast<size_t>(d.grid_index) * nr;
      // rows near their limit, grouped by the unknowns they depend on
      std::map<std::vector<int>, std::vector<int>> groups;
      for (size_t r = 0; r < nr; ++r) {
        const TorqueRow& row = torque_rows_[r];
        if (!(forced_[i] || lambda_tau_[base + r] > 0.0 || FitProblem::TorqueNearLimit(d.tau0[r], row)))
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

  // ceres::EvaluationCallback: the hand term (forward kinematics) for the
  // current point, both threads, fixed partition (deterministic)
  void PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) override {
    if (new_evaluation_point || evaluate_jacobians) {
      ParallelFor(static_cast<int>(active_.size()), num_threads(), [&](int t, int i) {
        TorqueSampleData& d = *torque_data_[active_[i]];
        Eigen::VectorXd q, qd, qdd;
        p_.SampleState(*x_, d.weight, &q, &qd, &qdd);
        d.tau = dynamics_[t]->Compute(q, qd, qdd);
        // the Jacobian only where some torque residual is active (else it is zero)
        if (evaluate_jacobians && AnyTorqueRowActive(d)) p_.TorqueJacobian(*dynamics_[t], d, *x_);
      });
    }
    // distances at every new point, their gradients only when Ceres asks for Jacobians
    if (collision_ && (new_evaluation_point || evaluate_jacobians)) collision_->Prepare(*x_, evaluate_jacobians);
    if (new_evaluation_point || evaluate_jacobians) {
      ParallelFor(static_cast<int>(hand_data_.size()), num_threads(), [&](int, int i) {
        HandSampleData& d = *hand_data_[i];
        if (!new_evaluation_point && d.jac_valid) return;
        p_.HandEvaluate(d, *x_, evaluate_jacobians);
      });
    }
  }

  Eigen::MatrixXd AllTorques(const std::vector<double>& x) { return p_.AllTorques(x); }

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
      const double range = p_.BoundRange(v);
      const double inset = p_.BoundInset(v);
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
               FitProblem::TorqueNearLimit(last_tau_(g, row.robot_index), row);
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
  FitProblem p_;  // the statement (fit/problem.h); the names below are views of it
  const double& knot_period_s_ = p_.knot_period_s;
  const std::vector<int>& robot_index_ = p_.robot_index;
  const std::vector<InverseDynamics*>& dynamics_ = p_.dynamics;
  std::vector<std::string>& infeasible_ = p_.infeasible;
  const std::vector<double>& lower_ = p_.lower;
  const std::vector<double>& upper_ = p_.upper;
  const std::vector<int>& bound_vars_ = p_.bound_vars;
  const std::vector<SpanConstraint>& constraints_ = p_.constraints;
  const std::vector<TorqueRow>& torque_rows_ = p_.torque_rows;
  const std::vector<SampleWeight>& grid_ = p_.grid;
  const std::vector<int>& torque_of_grid_ = p_.torque_of_grid;
  std::vector<std::unique_ptr<TorqueSampleData>>& torque_data_ = p_.torque_data;
  std::vector<std::unique_ptr<HandSampleData>>& hand_data_ = p_.hand_data;

  std::vector<double> lambda_bound_;  // [2 v] lower, [2 v + 1] upper
  std::vector<std::unique_ptr<BoundCost>> bound_costs_;

  std::vector<std::unique_ptr<SpanDataCost>> data_costs_;
  std::vector<std::vector<int>> data_vars_;
  std::vector<std::unique_ptr<SpanLimitCost>> limit_costs_;
  std::vector<std::vector<int>> limit_vars_;
  std::vector<double> lambda_span_;

  std::vector<std::unique_ptr<TorqueCost>> torque_costs_;
  std::vector<double> lambda_tau_;
  std::vector<int> active_;
  std::vector<bool> forced_;
  Eigen::MatrixXd last_tau_;

  std::unique_ptr<CollisionFamily> collision_;  // null: no collision limit
  std::map<int, CollisionFamily::Worst> collision_worst_;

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

}  // namespace odori::fit_internal
