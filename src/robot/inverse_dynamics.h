// InverseDynamics: tau = ID(q, qd, qdd) for the joints of a robot. The fit
// asks this interface for torques, so tests can inject an analytic model and
// only robot/ knows MuJoCo (STYLE.md §2).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

namespace odori {

class InverseDynamics {
 public:
  virtual ~InverseDynamics() = default;
  // Number of joints n; q, qd, qdd and tau all have size n.
  virtual int num_joints() const = 0;
  // Joint torques [N m] for positions [rad], velocities [rad/s] and
  // accelerations [rad/s^2], including rotor inertia and passive forces.
  virtual Eigen::VectorXd Compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                  const Eigen::VectorXd& qdd) = 0;
  // Joint-space mass matrix M(q) including armature, n x n.
  virtual Eigen::MatrixXd MassMatrix(const Eigen::VectorXd& q) = 0;
  // An independent copy for another thread (each owns its scratch state).
  virtual std::unique_ptr<InverseDynamics> Clone() const = 0;

  // tau = Compute(q, qd, qdd) and its partial derivatives by forward finite
  // differences with step `step` ([rad] for q, [rad/s] for qd): column i of
  // *dtau_dq [N m/rad] is (tau(q + step e_i) - tau) / step, likewise
  // *dtau_dqd [N m s/rad]. Resizes the outputs to n and n x n. The derivative
  // with respect to qdd is MassMatrix(q), exactly. Truncation error is
  // O(step); the default step balances it against rounding for torques of
  // order 1-100 N m. `mass` (optional): MassMatrix(q), which an
  // implementation may have at hand from computing tau. This default calls
  // Compute 2n + 1 times; implementations may override it with something
  // faster that returns the same values.
  static constexpr double kDefaultDerivativeStep = 1e-7;
  virtual void ComputeWithDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                      const Eigen::VectorXd& qdd, Eigen::VectorXd* tau,
                                      Eigen::MatrixXd* dtau_dq, Eigen::MatrixXd* dtau_dqd,
                                      double step = kDefaultDerivativeStep, Eigen::MatrixXd* mass = nullptr) {
    std::vector<int> all(num_joints());
    for (int i = 0; i < num_joints(); ++i) all[i] = i;
    // the generic columns, not an override's: this is the reference the overrides are tested against
    InverseDynamics::ComputeWithColumnDerivatives(q, qd, qdd, all, tau, dtau_dq, dtau_dqd, step, mass);
  }

  // As ComputeWithDerivatives over the joints in `columns` only: column c of
  // *dtau_dq and *dtau_dqd is that of joint columns[c] (n x columns.size()).
  // This default calls Compute 2 columns.size() + 1 times.
  virtual void ComputeWithColumnDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                            const Eigen::VectorXd& qdd, const std::vector<int>& columns,
                                            Eigen::VectorXd* tau, Eigen::MatrixXd* dtau_dq,
                                            Eigen::MatrixXd* dtau_dqd, double step = kDefaultDerivativeStep,
                                            Eigen::MatrixXd* mass = nullptr) {
    const int nc = static_cast<int>(columns.size());
    if (mass) *mass = MassMatrix(q);
    *tau = Compute(q, qd, qdd);
    dtau_dq->resize(tau->size(), nc);
    dtau_dqd->resize(tau->size(), nc);
    Eigen::VectorXd shifted_q = q, shifted_qd = qd;
    for (int c = 0; c < nc; ++c) {
      const int i = columns[c];
      shifted_qd[i] = qd[i] + step;
      dtau_dqd->col(c) = (Compute(q, shifted_qd, qdd) - *tau) / step;
      shifted_qd[i] = qd[i];
      shifted_q[i] = q[i] + step;
      dtau_dq->col(c) = (Compute(shifted_q, qd, qdd) - *tau) / step;
      shifted_q[i] = q[i];
    }
  }
};

}  // namespace odori
