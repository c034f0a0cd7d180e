#include "fit/alm_inner_solve.h"

#include <algorithm>
#include <cmath>

#include "fit/span_params.h"

namespace odori::fit_internal {
namespace {

constexpr int kInnerIterations = 100;  // Ceres iterations per round (inexact inner solves stalled the loop)
// A refinement refit (warm start) at T/2 or T/4 needs more: at 100 its inner
// solves never converged, the penalty climbed to 1e12 and the salsa's level-2
// refits were rejected; at 300 both levels are kept on both CMU clips.
constexpr int kInnerIterationsWarm = 300;

}  // namespace

AlmInnerSolve::AlmInnerSolve(FitProblem& problem, const AlmMultipliers& lambda, const double* mu,
                             AlmTorqueSet* torque, CollisionFamily* collision)
    : p_(problem), torque_(torque), collision_(collision) {
  for (const DataBlock& b : p_.data) {
    data_costs_.push_back(std::make_unique<SpanDataCost>(b));
    data_vars_.push_back(b.params.vars);
  }
  for (int v : p_.bound_vars)
    bound_costs_.push_back(
        std::make_unique<BoundCost>(p_.AimLower(v), p_.AimUpper(v), p_.BoundRange(v), lambda.bound(v), mu));
  for (const SpanConstraintGroup& g : p_.span_groups) {
    limit_costs_.push_back(
        std::make_unique<SpanLimitCost>(g.params, g.ids, &p_.constraints, &lambda.span(), mu, p_.knot_period_s));
    limit_vars_.push_back(g.params.vars);
  }
  const double sqrt_w = std::sqrt(p_.in.options->hand.weight);
  for (const auto& d : p_.hand_data) hand_costs_.push_back(std::make_unique<HandCost>(d.get(), sqrt_w));
}

// Every limit is in the residuals; with collision rows the angle bounds are
// also its box. Then the first-order optimality check: the gradient must
// vanish, but for the components that push an unknown on its bound outwards.
InnerSolveResult AlmInnerSolve::Solve(std::vector<double>* x, bool nonmonotonic) {
  x_ = x;
  const int num_vars = p_.layout.num_vars;
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.evaluation_callback = this;
  ceres::Problem problem(po);
  std::vector<double*> blocks;
  for (int v = 0; v < num_vars; ++v) {
    problem.AddParameterBlock(&(*x)[v], 1);
    blocks.push_back(&(*x)[v]);
  }
  // With self-collision rows, the angle bounds are also the solve's box
  // (the residuals then only hold the inset): as penalties alone, the
  // collision rows pushed the chest 3% of its range past a bound on the
  // 14 s salsa, and 30 rounds stalled there (certified in 8 with the box).
  // Without such rows, penalties only: Ceres 2.1's projected steps stop
  // 9e-5 short of a bounded least-squares optimum (AlmFitTest.BoundedProblem...).
  if (collision_ && !collision_->costs().empty())
    for (int v : p_.bound_vars) {
      problem.SetParameterLowerBound(&(*x)[v], 0, p_.lower[v]);
      problem.SetParameterUpperBound(&(*x)[v], 0, p_.upper[v]);
    }
  auto add = [&](ceres::CostFunction* cost, const std::vector<int>& vars) {
    std::vector<double*> pb;
    for (int v : vars) pb.push_back(&(*x)[v]);
    problem.AddResidualBlock(cost, nullptr, pb);
  };
  for (size_t i = 0; i < data_costs_.size(); ++i) add(data_costs_[i].get(), data_vars_[i]);
  for (size_t i = 0; i < bound_costs_.size(); ++i) add(bound_costs_[i].get(), {p_.bound_vars[i]});
  for (size_t i = 0; i < limit_costs_.size(); ++i) add(limit_costs_[i].get(), limit_vars_[i]);
  for (const auto& cost : torque_->costs()) add(cost.get(), cost->vars());
  if (collision_)
    for (size_t i = 0; i < collision_->costs().size(); ++i) add(collision_->costs()[i].get(), collision_->cost_vars()[i]);
  for (size_t i = 0; i < hand_costs_.size(); ++i) add(hand_costs_[i].get(), p_.hand_data[i]->params.vars);

  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.use_nonmonotonic_steps = nonmonotonic;
  so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  so.num_threads = 1;  // the callback parallelizes the expensive terms deterministically
  so.max_num_iterations = p_.in.warm_start ? kInnerIterationsWarm : kInnerIterations;
  // tight: the constraint terms are tiny next to the data term near the end
  so.function_tolerance = 1e-16;
  so.gradient_tolerance = 1e-10;
  so.parameter_tolerance = 1e-14;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  InnerSolveResult result;
  result.message = summary.message;
  // first-order optimality of the inner problem
  double cost = 0.0;
  std::vector<double> grad;
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = blocks;
  problem.Evaluate(eo, &cost, nullptr, &grad, nullptr);
  for (int v = 0; v < num_vars; ++v) {
    const double g = grad[v];
    const bool held =
        (g > 0.0 && (*x)[v] <= p_.lower[v] + kBoundTouch) || (g < 0.0 && (*x)[v] >= p_.upper[v] - kBoundTouch);
    if (!held) result.kkt = std::max(result.kkt, std::abs(g));
  }
  result.iterations = static_cast<int>(summary.iterations.size()) - 1;
  return result;
}

// The torque, distances and hand term (forward kinematics) for the current
// point, both threads, fixed partition (deterministic).
void AlmInnerSolve::PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) {
  if (!new_evaluation_point && !evaluate_jacobians) return;
  torque_->Prepare(*x_, evaluate_jacobians);
  // distances at every new point, their gradients only when Ceres asks for Jacobians
  if (collision_) collision_->Prepare(*x_, evaluate_jacobians);
  ParallelFor(static_cast<int>(p_.hand_data.size()), p_.num_threads(), [&](int, int i) {
    HandSampleData& d = *p_.hand_data[i];
    if (!new_evaluation_point && d.jac_valid) return;
    p_.HandEvaluate(d, *x_, evaluate_jacobians);
  });
}

}  // namespace odori::fit_internal
