// Joint torques of one 200 Hz sample and their derivatives with respect to
// the spline's control points (DESIGN.md §4):
//   dτ/dp = ∂τ/∂q · B0 + ∂τ/∂q̇ · B1 + M(q) · B2
// where B0, B1, B2 are the basis weights of q, q̇, q̈ (thesis eqs. 3.9-3.11).
// Only ∂τ/∂q and ∂τ/∂q̇ are finite differences (forward, step kTorqueFdStep,
// through InverseDynamics::ComputeWithDerivatives); M(q), exact because τ is
// affine in q̈, comes with them (their `mass` output).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <ceres/cost_function.h>

#include "robot/inverse_dynamics.h"
#include "spline/sample_weights.h"

namespace odori::fit_internal {

inline constexpr double kTorqueFdStep = 1e-7;  // forward-difference step [rad], [rad/s]

// Torques at (q, q̇, q̈) (all robot joints, robot order) and the partials
// with respect to the robot joints listed in `columns`:
// dtau_dq(i, c) = ∂τ_i/∂q_{columns[c]}, likewise dtau_dqd; mass = M(q) restricted
// to those columns (n x columns.size()). Any output may be null.
void TorqueAndPartials(InverseDynamics& dynamics, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                       const Eigen::VectorXd& qdd, const std::vector<int>& columns, Eigen::VectorXd* tau,
                       Eigen::MatrixXd* dtau_dq, Eigen::MatrixXd* dtau_dqd, Eigen::MatrixXd* mass);

// As TorqueAndPartials, but the finite differences only over `columns`
// (InverseDynamics::ComputeWithColumnDerivatives: 2 columns.size() + 1
// torques instead of 2 n + 1). Cheaper when few joints have unknowns at a
// sample (refinement windows, an arm's torque rows); alm keeps
// TorqueAndPartials.
void TorqueAndPartialsOfColumns(InverseDynamics& dynamics, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& qdd, const std::vector<int>& columns, Eigen::VectorXd* tau,
                                Eigen::MatrixXd* dtau_dq, Eigen::MatrixXd* dtau_dqd, Eigen::MatrixXd* mass);

// The chain rule for one sample: jacobian(i, 4 c + k) = dτ_{rows[i]} / dp_{span + k}
// of robot joint columns[c], for the partials returned above.
Eigen::MatrixXd ChainRuleJacobian(const Eigen::MatrixXd& dtau_dq, const Eigen::MatrixXd& dtau_dqd,
                                  const Eigen::MatrixXd& mass, const SampleWeight& weight,
                                  const std::vector<int>& rows);

}  // namespace odori::fit_internal

namespace odori {

// τ at one sample as a Ceres cost function of the control points of its span,
// for checking the chain-rule Jacobian (tests) and for callers that want τ
// of a spline span directly. Parameter block c (size 4) is the span's control
// points p_k..p_{k+3} of robot joint columns[c]; residual i is τ of robot joint
// rows[i] [N m]. Joints not in `columns` take their q, q̇, q̈ from `base_*`.
class SampleTorqueCost : public ceres::CostFunction {
 public:
  // `dynamics` must outlive this object; base_* are robot-ordered vectors.
  SampleTorqueCost(InverseDynamics& dynamics, SampleWeight weight, std::vector<int> columns,
                   std::vector<int> rows, Eigen::VectorXd base_q, Eigen::VectorXd base_qd,
                   Eigen::VectorXd base_qdd);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  InverseDynamics& dynamics_;
  SampleWeight weight_;
  std::vector<int> columns_, rows_;
  Eigen::VectorXd base_q_, base_qd_, base_qdd_;
};

}  // namespace odori
