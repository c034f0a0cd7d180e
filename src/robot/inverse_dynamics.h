// InverseDynamics: tau = ID(q, qd, qdd) for the joints of a robot. The fit
// asks this interface for torques, so tests can inject an analytic model and
// only robot/ knows MuJoCo (STYLE.md §2).
#pragma once

#include <memory>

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
};

}  // namespace odori
