#include "fit/alm_costs.h"

#include <cmath>

namespace odori::fit_internal {

bool SpanDataCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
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

bool SpanLimitCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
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

bool TorqueCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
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

bool HandCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
  for (int i = 0; i < 3; ++i) residuals[i] = sqrt_weight_ * (data_->fk[i] - data_->target[i]);
  if (!jacobians) return true;
  if (!data_->jac_valid) return false;
  for (size_t b = 0; b < data_->params.vars.size(); ++b)
    if (jacobians[b])
      for (int i = 0; i < 3; ++i) jacobians[b][i] = sqrt_weight_ * data_->jac(i, b);
  return true;
}

bool BoundCost::Evaluate(double const* const* parameters, double* residuals, double** jacobians) const {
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

}  // namespace odori::fit_internal
