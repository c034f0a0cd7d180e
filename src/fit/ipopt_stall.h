// When an IPOPT pass has stopped making progress: its best feasible
// objective is below the start's, and kStallIterates feasible iterates in a
// row have not improved on it by kStallRelativeGain x max(1, |f|).
// IPOPT can cycle at a fixed mu: a full step off the torque limits, then
// restoring steps back (likely because the Hessian leaves out the torque
// rows' curvature). On the level-2 refit of the salsa lead at every default
// limit (collision off) the best feasible objective came at iteration 164,
// a period of 80 iterations began at 199 and ran to the 3000-iteration cap,
// 576 s; in that trace feasible iterates that moved on, not cycling, came in
// runs of 14. Below the start only: without that condition the rule stopped
// a level-1 refit with the collision limit at objective 711, above the 655
// of the level-0 spline it started from. A cold start begins at the
// reference clamped into the angle bounds (556.8 on the salsa lead), and
// its passes traced there ended above that, so they did not stop here.
#pragma once

#include <algorithm>
#include <cmath>

namespace odori::fit_internal {

class StallWatch {
 public:
  static constexpr int kStallIterates = 25;
  static constexpr double kStallRelativeGain = 1e-9;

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
      return stale_ >= kStallIterates && best_ < start_ - Gain(start_) ? Step::kStalled : Step::kStale;
    }
    has_best_ = true;
    best_ = objective;
    stale_ = 0;
    return Step::kBest;
  }

  double best_objective() const { return best_; }

 private:
  static double Gain(double f) { return kStallRelativeGain * std::max(1.0, std::abs(f)); }

  bool has_start_ = false, has_best_ = false;
  double start_ = 0.0;
  double best_ = 0.0;
  int stale_ = 0;  // feasible iterates since the best
};

// Whether a pass that ended without success (not stalled) hands back its
// best feasible iterate rather than its last point: it has one, and the
// last point is not a feasible one below it. IPOPT's restoration phase can
// leave a good feasible iterate for a worse one (ipopt_solver.cc).
inline bool HandBackBestFeasible(bool has_best, bool last_feasible, double last_objective, double best_objective) {
  return has_best && !(last_feasible && last_objective < best_objective);
}

}  // namespace odori::fit_internal
