#include "fit/torque_jacobian.h"

#include <algorithm>
#include <cmath>

namespace odori::fit_internal {

namespace {

// The columns `columns` of m.
Eigen::MatrixXd ColumnsOf(const Eigen::MatrixXd& m, const std::vector<int>& columns) {
  Eigen::MatrixXd out(m.rows(), static_cast<Eigen::Index>(columns.size()));
  for (size_t c = 0; c < columns.size(); ++c) out.col(static_cast<Eigen::Index>(c)) = m.col(columns[c]);
  return out;
}

}  // namespace

void TorqueAndPartials(InverseDynamics& dynamics, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                       const Eigen::VectorXd& qdd, const std::vector<int>& columns, Eigen::VectorXd* tau,
                       Eigen::MatrixXd* dtau_dq, Eigen::MatrixXd* dtau_dqd, Eigen::MatrixXd* mass) {
  Eigen::MatrixXd m;  // ∂τ/∂q̈ = M(q), exact
  if (!dtau_dq && !dtau_dqd) {
    if (tau) *tau = dynamics.Compute(q, qd, qdd);
    if (mass) m = dynamics.MassMatrix(q);
  } else {
    // ∂τ/∂q and ∂τ/∂q̇ by forward differences (InverseDynamics::ComputeWithDerivatives)
    Eigen::VectorXd tau0;
    Eigen::MatrixXd dq, dqd;
    dynamics.ComputeWithDerivatives(q, qd, qdd, &tau0, &dq, &dqd, kTorqueFdStep, mass ? &m : nullptr);
    if (tau) *tau = tau0;
    if (dtau_dq) *dtau_dq = ColumnsOf(dq, columns);
    if (dtau_dqd) *dtau_dqd = ColumnsOf(dqd, columns);
  }
  if (mass) *mass = ColumnsOf(m, columns);
}

void TorqueAndPartialsOfColumns(InverseDynamics& dynamics, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& qdd, const std::vector<int>& columns, Eigen::VectorXd* tau,
                                Eigen::MatrixXd* dtau_dq, Eigen::MatrixXd* dtau_dqd, Eigen::MatrixXd* mass) {
  Eigen::VectorXd tau0;
  Eigen::MatrixXd m;
  dynamics.ComputeWithColumnDerivatives(q, qd, qdd, columns, &tau0, dtau_dq, dtau_dqd, kTorqueFdStep, &m);
  if (tau) *tau = tau0;
  *mass = ColumnsOf(m, columns);
}

Eigen::MatrixXd ChainRuleJacobian(const Eigen::MatrixXd& dtau_dq, const Eigen::MatrixXd& dtau_dqd,
                                  const Eigen::MatrixXd& mass, const SampleWeight& weight,
                                  const std::vector<int>& rows) {
  const int nc = static_cast<int>(dtau_dq.cols());
  Eigen::MatrixXd jac(rows.size(), 4 * nc);
  // DESIGN.md §4: dτ/dp = ∂τ/∂q B0 + ∂τ/∂q̇ B1 + M(q) B2
  for (size_t r = 0; r < rows.size(); ++r) {
    const int i = rows[r];
    for (int c = 0; c < nc; ++c)
      for (int k = 0; k < 4; ++k)
        jac(r, 4 * c + k) = dtau_dq(i, c) * weight.value[k] + dtau_dqd(i, c) * weight.velocity[k] +
                            mass(i, c) * weight.acceleration[k];
  }
  return jac;
}

}  // namespace odori::fit_internal

namespace odori {

SampleTorqueCost::SampleTorqueCost(InverseDynamics& dynamics, SampleWeight weight, std::vector<int> columns,
                                   std::vector<int> rows, Eigen::VectorXd base_q, Eigen::VectorXd base_qd,
                                   Eigen::VectorXd base_qdd)
    : dynamics_(dynamics),
      weight_(weight),
      columns_(std::move(columns)),
      rows_(std::move(rows)),
      base_q_(std::move(base_q)),
      base_qd_(std::move(base_qd)),
      base_qdd_(std::move(base_qdd)) {
  set_num_residuals(static_cast<int>(rows_.size()));
  for (size_t c = 0; c < columns_.size(); ++c) mutable_parameter_block_sizes()->push_back(4);
}

bool SampleTorqueCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  Eigen::VectorXd q = base_q_, qd = base_qd_, qdd = base_qdd_;
  for (size_t c = 0; c < columns_.size(); ++c) {
    const int j = columns_[c];
    q[j] = qd[j] = qdd[j] = 0.0;
    for (int k = 0; k < 4; ++k) {
      q[j] += weight_.value[k] * parameters[c][k];
      qd[j] += weight_.velocity[k] * parameters[c][k];
      qdd[j] += weight_.acceleration[k] * parameters[c][k];
    }
  }
  Eigen::VectorXd tau;
  Eigen::MatrixXd dq, dqd, mass;
  const bool want_jac = jacobians != nullptr;
  fit_internal::TorqueAndPartials(dynamics_, q, qd, qdd, columns_, &tau, want_jac ? &dq : nullptr,
                                  want_jac ? &dqd : nullptr, want_jac ? &mass : nullptr);
  for (size_t r = 0; r < rows_.size(); ++r) residuals[r] = tau[rows_[r]];
  if (want_jac) {
    const Eigen::MatrixXd jac = fit_internal::ChainRuleJacobian(dq, dqd, mass, weight_, rows_);
    for (size_t c = 0; c < columns_.size(); ++c) {
      if (!jacobians[c]) continue;
      for (size_t r = 0; r < rows_.size(); ++r)
        for (int k = 0; k < 4; ++k) jacobians[c][r * 4 + k] = jac(r, 4 * c + k);
    }
  }
  return true;
}

}  // namespace odori
