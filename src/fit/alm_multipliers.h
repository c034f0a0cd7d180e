// AlmMultipliers: the multipliers of the augmented Lagrangian fit (solver
// alm, DESIGN.md §4) and the measurement of its constraints at an iterate,
// private to fit/. The residuals of fit/alm_costs.h read the multipliers
// through pointers; Measure updates them between Ceres solves and keeps what
// the stop and the report need: the largest g per family, the
// complementarity and the worst violation per joint and kind.
#pragma once

#include <array>
#include <map>
#include <vector>

#include <Eigen/Core>

#include "fit/collision_family.h"
#include "fit/infeasible_report.h"
#include "fit/problem.h"

namespace odori::fit_internal {

class AlmMultipliers {
 public:
  // Zero multipliers for every constraint of `problem`; `mu` is the ALM's
  // penalty, read by the update. The vectors never resize: residuals keep
  // pointers into them.
  AlmMultipliers(const FitProblem& problem, const double* mu);

  // Of unknown v: [0] lower, [1] upper bound.
  const double* bound(int v) const { return &bound_[2 * v]; }
  // Per FitProblem::constraints.
  const std::vector<double>& span() const { return span_; }
  // Per (grid sample g, torque row r) at g x rows + r.
  const std::vector<double>& tau() const { return tau_; }

  // Evaluates every enforced constraint at x, updates the multipliers and
  // returns the largest normalized violation of the targets. `tau`: torque
  // at every grid sample for x (grid x robot joints; read only with torque
  // rows); `collision`: null without the collision limit, else measured at x.
  double Measure(const std::vector<double>& x, const Eigen::MatrixXd& tau, CollisionFamily* collision);

  // From the last Measure: max over constraints of min(lambda, -g).
  double complementarity() const { return complementarity_; }
  // From the last Measure: max g per family, angle bound, velocity,
  // acceleration, torque, collision.
  const std::array<double, 5>& family_g() const { return family_g_; }
  // From the last Measure: peak / limit per (joint, kind) above 1, and the
  // pairs under the collision margin.
  const LimitWorstMap& worst() const { return worst_; }
  const std::map<int, CollisionFamily::Worst>& collision_worst() const { return collision_worst_; }

 private:
  const FitProblem& p_;
  const double* mu_;
  std::vector<double> bound_;  // [2 v] lower, [2 v + 1] upper
  std::vector<double> span_;
  std::vector<double> tau_;

  double complementarity_ = 0.0;  // max over constraints of min(lambda, -g)
  // max g per family at the last Measure: angle bound, velocity, acceleration, torque, collision
  std::array<double, 5> family_g_{};
  LimitWorstMap worst_;
  std::map<int, CollisionFamily::Worst> collision_worst_;
};

}  // namespace odori::fit_internal
