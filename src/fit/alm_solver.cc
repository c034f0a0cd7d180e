#include "fit/alm_solver.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <stdexcept>

#include "fit/alm_inner_solve.h"
#include "fit/alm_multipliers.h"
#include "fit/alm_torque_set.h"
#include "fit/collision_family.h"
#include "fit/infeasible_report.h"
#include "fit/problem.h"

namespace odori::fit_internal {
namespace {

constexpr double kMuStart = 1000.0;    // first penalty weight (constraints are normalized)
constexpr double kMuGrowth = 10.0;     // when the violation did not fall by kMuProgress
constexpr double kMuProgress = 0.25;
constexpr double kMuMax = 1e12;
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

// The outer loop: the penalty schedule, the stop, the undone rounds and the
// report, over the statement, its multipliers, its torque set and the inner solve.
class AlmProblem {
 public:
  AlmProblem(const SolverInput& input, const ProblemLayout& layout)
      : in_(input),
        p_(input, layout),
        lambda_(p_, &mu_),
        torque_(p_, lambda_.tau(), &mu_),
        collision_(in_.enforce_limits ? p_.MakeCollision(&mu_) : nullptr),
        inner_(p_, lambda_, &mu_, &torque_, collision_.get()) {}

  std::vector<std::string>& infeasible() { return p_.infeasible; }

  SolverOutput Run(std::vector<double> x) {
    SolverOutput out;
    // start inside the bounds
    for (int v = 0; v < p_.layout.num_vars; ++v) x[v] = std::clamp(x[v], p_.lower[v], p_.upper[v]);
    const bool has_limits = !p_.bound_vars.empty() || !p_.constraints.empty() || !torque_.empty() || collision_;

    mu_ = kMuStart;
    InnerSolveResult inner;
    if (!torque_.empty()) torque_.MeasureAll(x);
    if (collision_) collision_->MeasureAll(x);
    double previous = std::numeric_limits<double>::infinity();
    const int max_outer = std::max(1, in_.options->max_outer_iterations);
    double collision_violation = collision_ ? collision_->MaxViolation() : 0.0;
    for (int outer = 1; outer <= max_outer; ++outer) {
      const std::vector<double> x_before = x;
      // from a cold start, round 1 without torque when kinematic limits
      // exist: they decide most of it (the start's torque comes from
      // velocities they remove), and a torque block costs a dozen inverse
      // dynamics per evaluation
      torque_.Screen(/*none=*/outer == 1 && !in_.warm_start && !p_.constraints.empty());
      torque_.Linearize(x);
      // self-collision from the first round: the raw motion often starts in
      // penetration, and only this family pushes the arms out
      if (collision_) collision_->Screen(x);
      inner = inner_.Solve(&x, nonmonotonic_);
      out.inner_iterations += inner.iterations;
      out.outer_iterations = outer;
      // samples that broke their torque target outside the problem join every later one
      if (!torque_.empty()) {
        torque_.MeasureAll(x);
        torque_.ForceUnscreened();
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
          if (!torque_.empty()) torque_.MeasureAll(x);
          if (added == 0) mu_ = std::min(kMuMax, mu_ * kMuGrowth);
          stalled_ = 0;
          continue;
        }
        collision_violation = violation;
      }
      const double max_g = has_limits ? lambda_.Measure(x, torque_.last_tau(), collision_.get()) : -1.0;
      const std::array<double, 5>& family_g = lambda_.family_g();
      const auto& collision_worst = lambda_.collision_worst();
      if (trace_) {
        double closest = std::numeric_limits<double>::infinity();
        for (const auto& [pair, w] : collision_worst) closest = std::min(closest, w.distance_m);
        std::fprintf(stderr, "alm round %d: mu %.3g max_g %.4g compl %.3g worst %zu collision rows %zu below margin %zu (min %.4g m) kkt %.3g g[bound vel acc tau coll] %.3g %.3g %.3g %.3g %.3g\n",
                     outer, mu_, max_g, lambda_.complementarity(), lambda_.worst().size(),
                     collision_ ? collision_->costs().size() : 0, collision_worst.size(), closest, inner.kkt,
                     family_g[0], family_g[1], family_g[2], family_g[3], family_g[4]);
      }
      // done: every enforced peak within its limit, the targets (inside by the
      // margin) met to kStopFraction of the margin, and the multipliers
      // complementary (first-order optimal)
      const double close = (in_.warm_start ? kStopFractionWarm : kStopFraction) * in_.options->limit_margin;
      // The collision target sits limit_margin x kCollisionScale (1 µm)
      // above the margin, so its stop is the margin itself: asking for half
      // of that micrometre cost rounds at growing penalty on the 14 s salsa
      // that moved a distance by 0.2 µm.
      const double kinematic_g = *std::max_element(family_g.begin(), family_g.begin() + 4);
      const bool collision_met = !collision_ || family_g[4] <= in_.options->limit_margin;
      if (lambda_.worst().empty() && collision_worst.empty() && kinematic_g <= close && collision_met &&
          lambda_.complementarity() <= kStopComplementarity) {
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
    out.message = inner.message + (inner.kkt > kKktTolerance ? " (gradient " + FormatValue("%.3g", inner.kkt) + ")" : "");
    // what is left: one line per joint and kind
    AppendInfeasible(p_.layout.start, lambda_.worst(), collision_.get(), lambda_.collision_worst(),
                     " after " + std::to_string(out.outer_iterations) + " augmented Lagrangian rounds", &p_.infeasible);
    out.infeasible = p_.infeasible;
    if (!out.infeasible.empty()) out.converged = false;
    out.x = std::move(x);
    return out;
  }

 private:
  const SolverInput& in_;
  double mu_ = kMuStart;  // the penalty; the residuals read it through pointers
  FitProblem p_;  // the statement (fit/problem.h)
  AlmMultipliers lambda_;
  AlmTorqueSet torque_;
  std::unique_ptr<CollisionFamily> collision_;  // null: no collision limit
  AlmInnerSolve inner_;

  bool nonmonotonic_ = true;       // Ceres use_nonmonotonic_steps (fewer stalls on the CMU clips)
  int stalled_ = 0;
  bool trace_ = std::getenv("ODORI_ALM_TRACE") != nullptr;  // one line per round on stderr (development)
};

}  // namespace

SolverOutput SolveAlm(const SolverInput& input, const ProblemLayout& layout, std::vector<double> x0) {
  return SolveFromStart<AlmProblem>(input, layout, std::move(x0));
}

}  // namespace odori::fit_internal
