// The Ceres cost functions of the augmented Lagrangian fit (solver alm,
// DESIGN.md §4), private to fit/: thin wrappers over the statement of
// fit/problem.h. The data term (5.1) and the hand term (5.2) as residuals,
// every inequality g <= 0 as sqrt(mu) max(0, g + lambda/mu) with the ALM's
// multipliers lambda and penalty mu (read through pointers: fit/alm_multipliers.h
// updates them between Ceres solves).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>
#include <ceres/ceres.h>

#include "fit/problem.h"
#include "fit/span_params.h"

namespace odori::fit_internal {

// Thesis eq. (5.1) residuals of one DataBlock (fit/problem.h).
class SpanDataCost : public ceres::CostFunction {
 public:
  explicit SpanDataCost(const DataBlock& block) : params_(block.params), rows_(block.rows), rhs_(block.rhs) {
    set_num_residuals(static_cast<int>(rows_.size()));
    for (size_t b = 0; b < params_.vars.size(); ++b) mutable_parameter_block_sizes()->push_back(1);
    jac_ = Eigen::MatrixXd::Zero(rows_.size(), params_.vars.size());
    for (size_t r = 0; r < rows_.size(); ++r)
      for (int c = 0; c < 4; ++c)
        if (params_.slot[0][c] >= 0) jac_(r, params_.slot[0][c]) += rows_[r][c];
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;
  bool empty() const { return rows_.empty(); }

 private:
  SpanParams params_;
  std::vector<Eigen::Vector4d> rows_;
  std::vector<double> rhs_;
  Eigen::MatrixXd jac_;
};

// Augmented Lagrangian residuals sqrt(mu) max(0, g + lambda/mu) of the
// constraints of one span of one joint, g = (|value| - target) / target.
class SpanLimitCost : public ceres::CostFunction {
 public:
  SpanLimitCost(SpanParams params, std::vector<int> constraint_ids, const std::vector<SpanConstraint>* all,
                const std::vector<double>* lambda, const double* mu, double knot_period_s)
      : params_(std::move(params)),
        ids_(std::move(constraint_ids)),
        all_(all),
        lambda_(lambda),
        mu_(mu),
        knot_period_s_(knot_period_s) {
    set_num_residuals(static_cast<int>(ids_.size()));
    for (size_t b = 0; b < params_.vars.size(); ++b) mutable_parameter_block_sizes()->push_back(1);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  SpanParams params_;
  std::vector<int> ids_;
  const std::vector<SpanConstraint>* all_;
  const std::vector<double>* lambda_;
  const double* mu_;
  double knot_period_s_;
};

// Torque limits of some rows of one sample: τ and its chain-rule Jacobian
// exact at every evaluation (computed by the evaluation callback on both
// threads). Rows are grouped by the unknowns they really depend on (an arm's
// torque does not see the other arm), which keeps the normal equations sparse.
class TorqueCost : public ceres::CostFunction {
 public:
  TorqueCost(const TorqueSampleData* data, std::vector<int> rows, std::vector<int> robot_rows, std::vector<int> cols,
             std::vector<double> target, std::vector<const double*> lambda, const double* mu)
      : data_(data),
        rows_(std::move(rows)),
        robot_rows_(std::move(robot_rows)),
        cols_(std::move(cols)),
        target_(std::move(target)),
        lambda_(std::move(lambda)),
        mu_(mu) {
    for (int c : cols_) vars_.push_back(data_->params.vars[c]);
    set_num_residuals(static_cast<int>(target_.size()));
    for (size_t b = 0; b < vars_.size(); ++b) mutable_parameter_block_sizes()->push_back(1);
  }
  const std::vector<int>& vars() const { return vars_; }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  const TorqueSampleData* data_;
  std::vector<int> rows_, robot_rows_, cols_;
  std::vector<int> vars_;
  std::vector<double> target_;
  std::vector<const double*> lambda_;
  const double* mu_;
};

class HandCost : public ceres::CostFunction {
 public:
  HandCost(const HandSampleData* data, double sqrt_weight) : data_(data), sqrt_weight_(sqrt_weight) {
    set_num_residuals(3);
    for (size_t b = 0; b < data_->params.vars.size(); ++b) mutable_parameter_block_sizes()->push_back(1);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  const HandSampleData* data_;
  double sqrt_weight_;
};

// Angle limit of one unknown in the augmented Lagrangian: lower' <= x <= upper'
// where lower', upper' are the buffered bounds moved inside by the margin.
// Residuals sqrt(mu) max(0, g + lambda/mu) with g = (lower' - x) / range and
// (x - upper') / range, normalized by the joint's range like the other limits.
class BoundCost : public ceres::SizedCostFunction<2, 1> {
 public:
  BoundCost(double lower, double upper, double range, const double* lambda, const double* mu)
      : lower_(lower), upper_(upper), range_(range), lambda_(lambda), mu_(mu) {}
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  double lower_, upper_, range_;
  const double* lambda_;  // [lower, upper]
  const double* mu_;
};


}  // namespace odori::fit_internal
