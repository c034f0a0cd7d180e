#include "fit/thesis_solver.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fit_test_util.h"
#include "robot/mujoco_inverse_dynamics.h"
#include "spline/spline_extrema.h"

namespace odori {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kPeriod = 0.2;             // [s]
constexpr double kLimitTolerance = 1e-9;    // relative, as the certificate
constexpr double kThesisOvershoot = 1.25;   // thesis ch. 5.2: peak <= 1.25x the limit

class ThesisSolverTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    robot_ = &fit_test::Hrp2();
    dynamics_ = &fit_test::Hrp2Dynamics();
  }
  static CubicSpline Spline(const std::vector<std::string>& names, const Eigen::MatrixXd& p) {
    return CubicSpline(0.0, kPeriod, names, p);
  }
  static const RobotModel* robot_;
  static MujocoInverseDynamics* dynamics_;
};
const RobotModel* ThesisSolverTest::robot_ = nullptr;
MujocoInverseDynamics* ThesisSolverTest::dynamics_ = nullptr;

// A bump of one control point: the voting puts the begin and middle velocity
// of every period at or under the limit, yet the exact peak, between them at
// u = 1/3, is above it (by at most 1.25x): the thesis's known overshoot.
TEST_F(ThesisSolverTest, VelocityVotingOvershootsBetweenBeginAndMiddle) {
  Eigen::MatrixXd p = Eigen::MatrixXd::Constant(11, 1, -1.0);
  p(4, 0) = -0.4;
  CubicSpline spline = Spline({"RARM_JOINT3"}, p);
  LimitOptions limits;
  limits.velocity_scale = 0.5;
  limits.torque_scale.reset();
  const double v_limit = 0.5 * robot_->Joint("RARM_JOINT3").velocity_limit;
  ASSERT_GT(VelocityPeak(spline, 0).magnitude, v_limit);  // the input breaks the limit
  ThesisReport report;
  ApplyThesisLimits(&spline, {0}, *robot_, *dynamics_, limits, ThesisOptions(), &report);
  EXPECT_GT(report.velocity_adjustments, 0);
  // begin and middle of every period within the limit
  for (int k = 0; k < spline.num_spans(); ++k) {
    EXPECT_LE(std::abs(spline.Velocity(0, k * kPeriod)), v_limit * (1 + kLimitTolerance)) << "begin " << k;
    EXPECT_LE(std::abs(spline.Velocity(0, (k + 0.5) * kPeriod)), v_limit * (1 + kLimitTolerance)) << "middle " << k;
  }
  // the exact peak is above the limit, within the thesis's 1.25x
  const Peak peak = VelocityPeak(spline, 0);
  EXPECT_GT(peak.magnitude, v_limit * (1 + 1e-3));
  EXPECT_LE(peak.magnitude, kThesisOvershoot * v_limit);
}

// Begin velocities are final once their period is processed (later periods
// move later control points), so every period before the re-tied end meets
// them on seeded random motions in the joint's range.
TEST_F(ThesisSolverTest, BeginVelocityAndAccelerationMetOnRandomMotions) {
  std::mt19937 rng(5);
  const double v_limit = 0.8 * robot_->Joint("RARM_JOINT0").velocity_limit;
  const double a_limit = 20.0;
  for (int trial = 0; trial < 20; ++trial) {
    const int m = 20;
    std::uniform_real_distribution<double> angle(-1.5, 0.5);
    Eigen::MatrixXd p(m, 1);
    for (int i = 0; i < m; ++i) p(i, 0) = angle(rng);
    p(1, 0) = p(2, 0) = p(0, 0);
    p(m - 2, 0) = p(m - 3, 0) = p(m - 1, 0);
    CubicSpline spline = Spline({"RARM_JOINT0"}, p);
    LimitOptions limits;
    limits.velocity_scale = 0.8;
    limits.torque_scale.reset();
    if (trial % 2 == 1) limits.acceleration_limit = a_limit;
    ThesisReport report;
    ApplyThesisLimits(&spline, {0}, *robot_, *dynamics_, limits, ThesisOptions(), &report);
    EXPECT_EQ(report.angle_clamps, 0);
    const Eigen::MatrixXd& q = spline.control_points();
    for (int k = 0; k + 5 <= m; ++k) {
      EXPECT_LE(std::abs(spline.Velocity(0, k * kPeriod)), v_limit * (1 + kLimitTolerance)) << trial << " " << k;
      if (limits.acceleration_limit) {
        EXPECT_LE(std::abs(spline.Acceleration(0, k * kPeriod)), a_limit * (1 + kLimitTolerance)) << trial;
      }
    }
    // ends stay tied
    EXPECT_EQ(q(1, 0), q(0, 0));
    EXPECT_EQ(q(2, 0), q(0, 0));
    EXPECT_EQ(q(m - 2, 0), q(m - 3, 0));
    EXPECT_EQ(q(m - 1, 0), q(m - 3, 0));
  }
}

// The force search brings the begin torque of the processed joint under the
// limit in every period (later periods leave its state there untouched).
TEST_F(ThesisSolverTest, ForceSearchMeetsBeginTorqueOfOneJoint) {
  const std::vector<std::string> names = robot_->JointNames();
  const int elbow = robot_->JointIndex("RARM_JOINT3");
  const int m = 16;
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(m, names.size());
  // a fast elbow swing, the rest of the body still
  const double swing[m] = {-0.5, -0.5, -0.5, -0.5, -1.6, -0.4, -1.7, -0.5, -0.5, -1.8, -1.8, -0.6, -0.6, -0.6, -0.6,
                           -0.6};
  for (int i = 0; i < m; ++i) p(i, elbow) = swing[i];
  CubicSpline spline = Spline(names, p);
  LimitOptions limits;
  limits.velocity_scale.reset();
  limits.angle_buffer_rad.reset();
  limits.torque_scale = 0.05;
  const double f_limit = 0.05 * robot_->Joint("RARM_JOINT3").effort_limit;
  const int n = robot_->num_joints();
  auto begin_torque = [&](const CubicSpline& s, int k) {
    Eigen::VectorXd q(n), qd(n), qdd(n);
    const Eigen::MatrixXd& c = s.control_points();
    for (int j = 0; j < n; ++j) {
      q(j) = (c(k, j) + 4 * c(k + 1, j) + c(k + 2, j)) / 6;
      qd(j) = (c(k + 2, j) - c(k, j)) / (2 * kPeriod);
      qdd(j) = (c(k + 2, j) - 2 * c(k + 1, j) + c(k, j)) / (kPeriod * kPeriod);
    }
    return dynamics_->Compute(q, qd, qdd)(elbow);
  };
  double before = 0.0;
  for (int k = 0; k + 5 <= m; ++k) before = std::max(before, std::abs(begin_torque(spline, k)));
  ASSERT_GT(before, 1.5 * f_limit);
  ThesisReport report;
  ApplyThesisLimits(&spline, {elbow}, *robot_, *dynamics_, limits, ThesisOptions(), &report);
  EXPECT_GT(report.force_searches, 0);
  EXPECT_GT(report.force_iterations, 0);
  EXPECT_EQ(report.force_gave_up, 0);
  for (int k = 0; k + 5 <= m; ++k) EXPECT_LE(std::abs(begin_torque(spline, k)), f_limit) << "period " << k;
  // other joints untouched
  for (int j = 0; j < n; ++j) {
    if (j != elbow) {
      EXPECT_TRUE((spline.control_points().col(j).array() == 0.0).all()) << names[j];
    }
  }
}

TEST_F(ThesisSolverTest, RejectsBadInput) {
  CubicSpline spline = Spline({"RARM_JOINT3"}, Eigen::MatrixXd::Constant(8, 1, -1.0));
  const LimitOptions limits;
  EXPECT_THAT([&] { ApplyThesisLimits(&spline, {1}, *robot_, *dynamics_, limits, ThesisOptions()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("joint column 1 outside [0, 1)")));
  CubicSpline unknown = Spline({"TAIL_JOINT0"}, Eigen::MatrixXd::Zero(8, 1));
  EXPECT_THAT([&] { ApplyThesisLimits(&unknown, {0}, *robot_, *dynamics_, limits, ThesisOptions()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("joint TAIL_JOINT0 of the spline is not in")));
  CubicSpline short_spline = Spline({"RARM_JOINT3"}, Eigen::MatrixXd::Zero(5, 1));
  EXPECT_THAT([&] { ApplyThesisLimits(&short_spline, {0}, *robot_, *dynamics_, limits, ThesisOptions()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("5 control points; tied ends need at least 6")));
  ThesisOptions bad;
  bad.del = 0.0;
  EXPECT_THAT([&] { ApplyThesisLimits(&spline, {0}, *robot_, *dynamics_, limits, bad); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("thesis.del = 0 must be > 0")));
  LimitOptions wide;
  wide.angle_buffer_rad = 2.0;
  EXPECT_THAT([&] { ApplyThesisLimits(&spline, {0}, *robot_, *dynamics_, wide, ThesisOptions()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("angle_buffer_rad = 2 leaves no range of RARM_JOINT3")));
}

}  // namespace
}  // namespace odori
