// When an IPOPT pass has stopped making progress, at kStallIterates
// feasible iterates in a row that do not improve on its best feasible
// objective by kStallRelativeGain x max(1, |f|), when either
// - its best is below the start's objective: IPOPT can cycle at a fixed mu,
//   a full step off the torque limits, then restoring steps back (likely
//   because the Hessian leaves out the torque rows' curvature). On the
//   level-2 refit of the salsa lead at every default limit (collision off)
//   the best feasible objective came at iteration 164, a period of 80
//   iterations began at 199 and ran to the 3000-iteration cap, 576 s; in
//   that trace feasible iterates that moved on, not cycling, came in runs
//   of 14. Without that condition the rule stopped a level-1 refit with the
//   collision limit at objective 711, climbing above the 655 of the level-0
//   spline it started from;
// - or they stay flat, within the gain of the best: a pass that starts off
//   its newly joined rows has no feasible start to be below. The level-1
//   refit's second pass (salsa lead, every default limit, 1,021 torque
//   samples) came to 478.86894 above its start at 476.59, stayed there for
//   90 iterations, then IPOPT's restoration phase ended it
//   Infeasible_Problem_Detected (307 iterations, 77 s).
// A cold start begins at the reference clamped into the angle bounds (556.8
// on the salsa lead) and its passes end above that, so only the flat rule
// can stop them (the lead's level-0 second pass at every default limit:
// Stalled_At_Best_Feasible after 76 iterations, 3e-6 above where it had
// converged after 78).
#pragma once

#include <algorithm>
#include <cmath>

namespace odori::fit_internal {

class StallWatch {
 public:
  static constexpr int kStallIterates = 25;
  // Not 1e-9: the objective of a feasible iterate at mu = 1e-11 moves by
  // about 1.3e-9 of itself from the finite-difference noise of the torque
  // and collision rows, and each such move counted as a new best (level-1
  // refit of the salsa lead at every default limit: 50 feasible iterates at
  // 478.86786(7 +- 5e-7), then a restoration phase and 150 iterations more).
  static constexpr double kStallRelativeGain = 1e-8;

  enum class Step {
    kInfeasible,  // not counted
    kBest,        // a new best feasible iterate: keep it
    kStale,       // feasible, not better
    kStalled,     // the kStallIterates-th stale one in a row: stop at the best
  };

  // One iterate, the first the start: whether it meets the constraints, and
  // its objective.
  Step Observe(bool feasible, double objective) {
    if (!has_start_) {
      has_start_ = true;
      start_ = objective;
    }
    if (!feasible) return Step::kInfeasible;
    if (has_best_ && objective >= best_ - Gain(best_)) {
      ++stale_;
      flat_ = objective <= best_ + Gain(best_) ? flat_ + 1 : 0;
      const bool below_start = best_ < start_ - Gain(start_);
      return (stale_ >= kStallIterates && below_start) || flat_ >= kStallIterates ? Step::kStalled : Step::kStale;
    }
    has_best_ = true;
    best_ = objective;
    stale_ = flat_ = 0;
    return Step::kBest;
  }

  double best_objective() const { return best_; }

 private:
  static double Gain(double f) { return kStallRelativeGain * std::max(1.0, std::abs(f)); }

  bool has_start_ = false, has_best_ = false;
  double start_ = 0.0;
  double best_ = 0.0;
  int stale_ = 0;  // feasible iterates since the best
  int flat_ = 0;   // of them, the last in a row within the gain of the best
};

// Whether a pass that ended without success (not stalled) hands back its
// best feasible iterate rather than its last point: it has one, and the
// last point is not a feasible one below it. IPOPT's restoration phase can
// leave a good feasible iterate for a worse one (ipopt_solver.cc).
inline bool HandBackBestFeasible(bool has_best, bool last_feasible, double last_objective, double best_objective) {
  return has_best && !(last_feasible && last_objective < best_objective);
}

// Whether the pass after `pass` starts at the refit's start rather than
// where `pass` ended, its point having broken `broken_rows` rows outside
// its problem: after a refit's first pass. Screened at its start, that pass
// moves far: on the salsa clips at every default limit its point broke
// 800-1,200 torque rows, and the next pass, warm from there, took 78-149
// iterations, most of them restoring feasibility. A refit's start meets
// every limit; from there, with the rows that broke, it took 39-43, to the
// same objective within 5e-5 (odori run --no-render: lead 55.6 -> 44.9 s,
// follow 84.6 -> 58.0 s). A later pass breaks a few rows (3-38 there),
// and from its own point costs less than the way back.
inline bool RestartsAtTheRefitStart(bool refit, int pass, int broken_rows) {
  return refit && pass == 1 && broken_rows > 0;
}

// How far past its bounds a normalized row of an iterate may be for it to
// count as feasible for StallWatch and the hand-back of a failed pass.
// - A row linear in the quantity it bounds (a velocity or acceleration
//   point row, a refit's split row, a torque row: value / target; a
//   collision row: (d - target) / kCollisionScale): 0.1 limit_margin. Its
//   target sits limit_margin inside the limit, so a violation v keeps the
//   limit by (limit_margin - v) of it, 0.9 of the margin here. At mu = 1e-11
//   IPOPT steps back and forth across its targets (finite-difference
//   Jacobians; a collision distance's closest features switch): on the
//   salsa lead at every default limit, level-1 refit, by 6.5e-6 across a
//   collision target for 70 iterations at the same objective to 1e-9, then
//   a restoration phase ended Infeasible_Problem_Detected 19 units above it.
//   A refit's acceptable point (ipopt_solver.cc SetOptions) is held to it.
// - The C1 interior velocity row of a cold fit is quadratic (max(0, B)^2 -
//   A C <= 0, problem.h): a violation v lets the span peak pass its target
//   by up to sqrt(v)/2 of it, 1.6e-4 at 1e-7, over the 1e-4 margin
//   (thesis/composition_0.8_force_1.5 handed back an iterate 1.00004x over
//   LARM_JOINT0's velocity limit). It gets IPOPT's own relaxation of the
//   bounds (bound_relax_factor, 1e-8 x max(1, |bound|)) and
//   kBestFeasibleViolation, 5e-5 of the target at most; so does every row
//   at a limit_margin below that.
inline constexpr double kBestFeasibleViolation = 1e-10;
inline constexpr double kIpoptBoundRelax = 1e-8;  // IPOPT's default bound_relax_factor
inline double FeasibleRowTolerance(bool quadratic_row, double bound, double limit_margin) {
  const double relaxed = kIpoptBoundRelax * std::max(1.0, std::abs(bound)) + kBestFeasibleViolation;
  return quadratic_row ? relaxed : std::max(relaxed, 0.1 * limit_margin);
}

}  // namespace odori::fit_internal
