// AlmInnerSolve: one Ceres solve of the augmented Lagrangian of the fit
// (solver alm, DESIGN.md §4) and its first-order check, private to fit/. It
// owns the residual blocks that every round shares (data, angle bounds,
// velocity and acceleration, hand) and adds the screened ones of the torque
// set and the collision family; as the Ceres evaluation callback it brings
// τ, the distances and the hand term to each new point.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <ceres/ceres.h>

#include "fit/alm_costs.h"
#include "fit/alm_multipliers.h"
#include "fit/alm_torque_set.h"
#include "fit/collision_family.h"
#include "fit/problem.h"

namespace odori::fit_internal {

struct InnerSolveResult {
  int iterations = 0;    // Ceres iterations
  std::string message;   // Ceres's summary message
  double kkt = 0.0;      // inf-norm of the gradient, but for components held by a bound
};

class AlmInnerSolve : public ceres::EvaluationCallback {
 public:
  // `mu`: the ALM's penalty; `collision`: null without the collision limit.
  // All are read by the residuals during Solve and must outlive this.
  AlmInnerSolve(FitProblem& problem, const AlmMultipliers& lambda, const double* mu, AlmTorqueSet* torque,
                CollisionFamily* collision);

  // Minimizes the current augmented Lagrangian from *x in place.
  // `nonmonotonic`: Ceres use_nonmonotonic_steps.
  InnerSolveResult Solve(std::vector<double>* x, bool nonmonotonic);

  // ceres::EvaluationCallback
  void PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) override;

 private:
  FitProblem& p_;
  AlmTorqueSet* torque_;
  CollisionFamily* collision_;
  std::vector<double>* x_ = nullptr;  // the point Ceres evaluates (during Solve)

  std::vector<std::unique_ptr<SpanDataCost>> data_costs_;
  std::vector<std::vector<int>> data_vars_;
  std::vector<std::unique_ptr<BoundCost>> bound_costs_;
  std::vector<std::unique_ptr<SpanLimitCost>> limit_costs_;
  std::vector<std::vector<int>> limit_vars_;
  std::vector<std::unique_ptr<HandCost>> hand_costs_;
};

}  // namespace odori::fit_internal
