// AlmTorqueSet: the torque samples of the augmented Lagrangian fit (solver
// alm, DESIGN.md §4), private to fit/. Each round screens the samples that
// join the inner problem (near their limit, with a multiplier, or forced in
// by an earlier round), linearizes them once, and builds the TorqueCost
// blocks of their rows near the limit; τ itself is exact at every Ceres
// evaluation (Prepare, from the evaluation callback).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "fit/alm_costs.h"
#include "fit/problem.h"

namespace odori::fit_internal {

class AlmTorqueSet {
 public:
  // `lambda`: the torque multipliers (AlmMultipliers::tau()); `mu`: the
  // ALM's penalty. Both are read, never written.
  AlmTorqueSet(FitProblem& problem, const std::vector<double>& lambda, const double* mu);

  // No torque limit: nothing to screen, measure or enforce.
  bool empty() const { return p_.torque_rows.empty(); }

  // τ at every grid sample for x (both threads), kept for Screen and
  // ForceUnscreened and for the measurement of the constraints.
  void MeasureAll(const std::vector<double>& x) { last_tau_ = p_.AllTorques(x); }
  const Eigen::MatrixXd& last_tau() const { return last_tau_; }

  // Torque samples that broke their target in last_tau() without being in the
  // last problem: they join every later problem.
  void ForceUnscreened();
  // Torque samples in the next Ceres problem: near their limit, with a
  // multiplier, or forced in by an earlier round; none when `none`.
  void Screen(bool none);
  // Linearizes the torque of every active sample at x (both threads) and
  // builds the cost blocks of its rows near their limit.
  void Linearize(const std::vector<double>& x);
  // τ of every active sample at x, both threads, fixed partition
  // (deterministic); with `jacobians`, dτ/dx where a row is active.
  void Prepare(const std::vector<double>& x, bool jacobians);

  const std::vector<std::unique_ptr<TorqueCost>>& costs() const { return costs_; }

 private:
  bool AnyRowActive(const TorqueSampleData& d) const;

  FitProblem& p_;
  const std::vector<double>& lambda_;  // grid x torque rows
  const double* mu_;
  std::vector<std::unique_ptr<TorqueCost>> costs_;
  std::vector<int> active_;  // into FitProblem::torque_data
  std::vector<bool> forced_;
  Eigen::MatrixXd last_tau_;  // grid x robot joints [N m]
};

}  // namespace odori::fit_internal
