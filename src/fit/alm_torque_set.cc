#include "fit/alm_torque_set.h"

#include <cmath>
#include <map>

#include "fit/span_params.h"

namespace odori::fit_internal {

AlmTorqueSet::AlmTorqueSet(FitProblem& problem, const std::vector<double>& lambda, const double* mu)
    : p_(problem), lambda_(lambda), mu_(mu) {}

bool AlmTorqueSet::AnyRowActive(const TorqueSampleData& d) const {
  const std::vector<TorqueRow>& rows = p_.torque_rows;
  const size_t base = static_cast<size_t>(d.grid_index) * rows.size();
  for (size_t r = 0; r < rows.size(); ++r) {
    const TorqueRow& row = rows[r];
    const double a = (std::abs(d.tau[row.robot_index]) - row.target) / row.target + lambda_[base + r] / *mu_;
    if (a > 0.0) return true;
  }
  return false;
}

void AlmTorqueSet::ForceUnscreened() {
  std::vector<bool> in_problem(p_.torque_data.size(), false);
  for (int i : active_) in_problem[i] = true;
  for (size_t i = 0; i < p_.torque_data.size(); ++i) {
    if (in_problem[i] || forced_[i]) continue;
    const int g = p_.torque_data[i]->grid_index;
    for (const TorqueRow& row : p_.torque_rows)
      if (std::abs(last_tau_(g, row.robot_index)) > row.target) {
        forced_[i] = true;
        break;
      }
  }
}

void AlmTorqueSet::Screen(bool none) {
  if (forced_.size() != p_.torque_data.size()) forced_.assign(p_.torque_data.size(), false);
  active_.clear();
  if (none) return;
  const size_t nr = p_.torque_rows.size();
  for (size_t i = 0; i < p_.torque_data.size(); ++i) {
    const int g = p_.torque_data[i]->grid_index;
    bool keep = false;
    for (size_t r = 0; r < nr && !keep; ++r) {
      const TorqueRow& row = p_.torque_rows[r];
      keep = forced_[i] || lambda_[g * nr + r] > 0.0 || FitProblem::TorqueNearLimit(last_tau_(g, row.robot_index), row);
    }
    if (keep) active_.push_back(static_cast<int>(i));
  }
}

void AlmTorqueSet::Linearize(const std::vector<double>& x) {
  p_.LinearizeTorque(x, active_);
  costs_.clear();
  const std::vector<TorqueRow>& all_rows = p_.torque_rows;
  const size_t nr = all_rows.size();
  for (int i : active_) {
    const TorqueSampleData& d = *p_.torque_data[i];
    const size_t base = static_cast<size_t>(d.grid_index) * nr;
    // rows near their limit, grouped by the unknowns they depend on
    std::map<std::vector<int>, std::vector<int>> groups;
    for (size_t r = 0; r < nr; ++r) {
      const TorqueRow& row = all_rows[r];
      if (!(forced_[i] || lambda_[base + r] > 0.0 || FitProblem::TorqueNearLimit(d.tau0[r], row))) continue;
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
        robot_rows.push_back(all_rows[r].robot_index);
        target.push_back(all_rows[r].target);
        lambda.push_back(&lambda_[base + r]);
      }
      costs_.push_back(
          std::make_unique<TorqueCost>(&d, rows, std::move(robot_rows), cols, std::move(target), std::move(lambda), mu_));
    }
  }
}

void AlmTorqueSet::Prepare(const std::vector<double>& x, bool jacobians) {
  ParallelFor(static_cast<int>(active_.size()), p_.num_threads(), [&](int t, int i) {
    TorqueSampleData& d = *p_.torque_data[active_[i]];
    Eigen::VectorXd q, qd, qdd;
    p_.SampleState(x, d.weight, &q, &qd, &qdd);
    d.tau = p_.dynamics[t]->Compute(q, qd, qdd);
    // the Jacobian only where some torque residual is active (else it is zero)
    if (jacobians && AnyRowActive(d)) p_.TorqueJacobian(*p_.dynamics[t], d, x);
  });
}

}  // namespace odori::fit_internal
