#include "fit/torque_jacobian.h"

#include <random>
#include <vector>

#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include "fit_test_util.h"
#include "robot/mujoco_inverse_dynamics.h"
#include "spline/basis.h"

namespace odori {
namespace {

using fit_test::Hrp2;

// Error allowed between the chain-rule Jacobian (forward differences only in
// ∂τ/∂q, ∂τ/∂q̇) and Ceres's central differences of τ, relative to each
// block's largest entry (entries near zero carry only rounding noise).
constexpr double kJacobianPrecision = 1e-5;

TEST(SampleTorqueCostTest, ChainRuleMatchesNumericDifferencesOnHrp2) {
  const RobotModel& robot = Hrp2();
  MujocoInverseDynamics dyn(robot);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // the right arm and the chest move; everything else holds a random pose
  const std::vector<std::string> moving = {"CHEST_JOINT0", "CHEST_JOINT1", "RARM_JOINT0", "RARM_JOINT1",
                                           "RARM_JOINT2", "RARM_JOINT3", "RARM_JOINT4", "RARM_JOINT5"};
  std::vector<int> columns;
  for (const std::string& name : moving) columns.push_back(robot.JointIndex(name));
  std::vector<int> rows(robot.num_joints());
  for (int i = 0; i < robot.num_joints(); ++i) rows[i] = i;
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd q(robot.num_joints()), qd(robot.num_joints()), qdd(robot.num_joints());
    for (int i = 0; i < robot.num_joints(); ++i) {
      const JointInfo& j = robot.joints()[i];
      q[i] = j.range_lower + (0.2 + 0.6 * unit(rng)) * j.range();
      qd[i] = unit(rng) - 0.5;
      qdd[i] = 4.0 * (unit(rng) - 0.5);
    }
    SampleWeight w;
    const BasisWeights b = CubicBasis(0.37 + 0.1 * trial);
    const double period = 0.2;
    for (int k = 0; k < 4; ++k) {
      w.value[k] = b.b[k];
      w.velocity[k] = b.db[k] / period;
      w.acceleration[k] = b.ddb[k] / (period * period);
    }
    SampleTorqueCost cost(dyn, w, columns, rows, q, qd, qdd);
    // control points around each moving joint's pose
    std::vector<std::vector<double>> points(columns.size(), std::vector<double>(4));
    std::vector<double*> params;
    for (size_t c = 0; c < columns.size(); ++c) {
      const JointInfo& j = robot.joints()[columns[c]];
      for (int k = 0; k < 4; ++k) points[c][k] = j.range_lower + (0.3 + 0.4 * unit(rng)) * j.range();
      params.push_back(points[c].data());
    }
    ceres::NumericDiffOptions numeric;
    numeric.relative_step_size = 1e-6;
    const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
    ceres::GradientChecker checker(&cost, no_manifolds, numeric);
    ceres::GradientChecker::ProbeResults results;
    checker.Probe(params.data(), kJacobianPrecision, &results);
    ASSERT_EQ(results.jacobians.size(), columns.size());
    for (size_t c = 0; c < columns.size(); ++c) {
      const Eigen::MatrixXd& user = results.jacobians[c];
      const Eigen::MatrixXd& numeric_jac = results.numeric_jacobians[c];
      const double scale = numeric_jac.cwiseAbs().maxCoeff();
      ASSERT_GT(scale, 0.0) << moving[c];
      EXPECT_LE((user - numeric_jac).cwiseAbs().maxCoeff(), kJacobianPrecision * scale)
          << moving[c] << " trial " << trial << "\n" << results.error_log;
    }
  }
}

}  // namespace
}  // namespace odori
