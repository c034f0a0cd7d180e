// The augmented Lagrangian fit (solver alm) against independent solutions.
#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fit/alm_solver.h"
#include "fit/fit.h"
#include "fit/ipopt_solver.h"
#include "fit_test_util.h"
#include "robot/mujoco_inverse_dynamics.h"
#include "spline/basis.h"

namespace odori {
namespace {

using fit_test::Hrp2;
using fit_test::MakeReference;
using testing::HasSubstr;

constexpr double kCostRelativeTolerance = 1e-6;  // ALM cost vs the dense QP optimum
constexpr double kKktTolerance = 1e-12;          // Hildreth: primal violation and complementarity

// min |A z - θ|^2 s.t. G z <= h by Hildreth's dual coordinate ascent: an
// independent dense solver for tiny strictly convex QPs.
Eigen::VectorXd SolveDenseQp(const Eigen::MatrixXd& a, const Eigen::VectorXd& theta, const Eigen::MatrixXd& g,
                             const Eigen::VectorXd& h) {
  const Eigen::MatrixXd hess = 2.0 * a.transpose() * a;
  const Eigen::VectorXd f = -2.0 * a.transpose() * theta;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(hess);
  const Eigen::MatrixXd hinv_gt = ldlt.solve(g.transpose());
  const Eigen::MatrixXd p = g * hinv_gt;
  const Eigen::VectorXd d = h + g * ldlt.solve(f);
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(g.rows());
  for (int sweep = 1; sweep <= 2000000; ++sweep) {
    for (int i = 0; i < g.rows(); ++i)
      lambda[i] = std::max(0.0, lambda[i] - (d[i] + p.row(i).dot(lambda)) / p(i, i));
    if (sweep % 50 != 0) continue;
    // stop at a KKT point: primal feasible and complementary
    const Eigen::VectorXd x = -ldlt.solve(f + g.transpose() * lambda);
    const Eigen::VectorXd slack = g * x - h;
    if (slack.maxCoeff() <= kKktTolerance && (lambda.array() * slack.array()).abs().maxCoeff() <= kKktTolerance)
      break;
  }
  return -ldlt.solve(f + g.transpose() * lambda);
}

// One joint, T = 0.2 s, tied ends: p_i = z_clamp(i-2, 0, m-5) (DESIGN.md §4).
struct DenseModel {
  Eigen::MatrixXd tie;  // m x (m-4)
  Eigen::MatrixXd a;    // samples x (m-4)
  Eigen::MatrixXd g;
  Eigen::VectorXd h;
  void AddTwoSided(const Eigen::RowVectorXd& row, double limit) {
    g.conservativeResize(g.rows() + 2, row.size());
    h.conservativeResize(h.rows() + 2);
    g.row(g.rows() - 2) = row;
    g.row(g.rows() - 1) = -row;
    h[h.rows() - 2] = limit;
    h[h.rows() - 1] = limit;
  }
  // lo <= z_v <= hi for every variable v
  void AddBounds(double lo, double hi) {
    const int nv = static_cast<int>(tie.cols());
    for (int v = 0; v < nv; ++v) {
      Eigen::RowVectorXd e = Eigen::RowVectorXd::Zero(nv);
      e[v] = 1.0;
      g.conservativeResize(g.rows() + 2, nv);
      h.conservativeResize(h.rows() + 2);
      g.row(g.rows() - 2) = e;
      h[h.rows() - 2] = hi;
      g.row(g.rows() - 1) = -e;
      h[h.rows() - 1] = -lo;
    }
  }
};

DenseModel MakeDenseModel(const JointTrajectory& ref, double period, int m) {
  DenseModel dm;
  const int nv = m - 4, spans = m - 3;
  dm.tie = Eigen::MatrixXd::Zero(m, nv);
  for (int i = 0; i < m; ++i) dm.tie(i, std::clamp(i - 2, 0, nv - 1)) = 1.0;
  dm.a.resize(ref.num_samples(), nv);
  for (int n = 0; n < ref.num_samples(); ++n) {
    const SpanLocation loc = LocateSpan(0.0, period, spans, ref.time(n));
    const BasisWeights w = CubicBasis(loc.u);
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(nv);
    for (int c = 0; c < 4; ++c) row += w.b[c] * dm.tie.row(loc.span + c);
    dm.a.row(n) = row;
  }
  dm.g.resize(0, nv);
  dm.h.resize(0);
  return dm;
}

Eigen::RowVectorXd SpanRow(const DenseModel& dm, int span, const std::array<double, 4>& k) {
  Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(dm.tie.cols());
  for (int c = 0; c < 4; ++c) row += k[c] * dm.tie.row(span + c);
  return row;
}

double FitCost(const JointTrajectory& ref, const CubicSpline& s) {
  double cost = 0.0;
  for (int n = 0; n < ref.num_samples(); ++n) {
    const double e = s.Value(0, ref.time(n)) - ref.angles(n, 0);
    cost += e * e;
  }
  return cost;
}

// An elbow swing faster than the limits and beyond the range on both sides.
JointTrajectory FastElbow(double duration_s) {
  return MakeReference({"RARM_JOINT3"}, duration_s,
                       [](int, double t) { return -1.2 + 1.5 * std::sin(2.0 * M_PI * 0.9 * t); });
}

TEST(AlmFitTest, BoundedProblemMatchesTheKnownOptimum) {
  // angle bounds only: a bounded least-squares problem (the case Ceres 2.1
  // stopped short on with parameter bounds)
  const JointTrajectory ref = FastElbow(2.0);
  FitOptions options;
  options.limits.velocity_scale.reset();
  options.limits.torque_scale.reset();
  options.limit_margin = 1e-6;  // close to the real limits: costs comparable to 1e-6
  MujocoInverseDynamics dyn(Hrp2());
  const FitResult fit = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  ASSERT_TRUE(fit.infeasible.empty()) << fit.infeasible.front();
  EXPECT_TRUE(fit.certificate.all_met);

  const int m = fit.spline.num_control_points();
  DenseModel dm = MakeDenseModel(ref, 0.2, m);
  // the problem alm solves: bounds moved inside by 0.1 limit_margin x range
  const JointInfo& info = Hrp2().Joint("RARM_JOINT3");
  const double lo0 = info.range_lower + *options.limits.angle_buffer_rad;
  const double hi0 = info.range_upper - *options.limits.angle_buffer_rad;
  const double inset = 0.1 * options.limit_margin * (hi0 - lo0);
  const double lo = lo0 + inset, hi = hi0 - inset;
  dm.AddBounds(lo, hi);
  const Eigen::VectorXd z = SolveDenseQp(dm.a, Eigen::Map<const Eigen::VectorXd>(ref.angles.data(), ref.num_samples()),
                                         dm.g, dm.h);
  const double qp_cost = (dm.a * z - Eigen::Map<const Eigen::VectorXd>(ref.angles.data(), ref.num_samples())).squaredNorm();
  // some bounds are active at the optimum, so this is a real bounded problem
  EXPECT_NEAR(z.maxCoeff(), hi, 1e-9);
  EXPECT_NEAR(z.minCoeff(), lo, 1e-9);
  EXPECT_NEAR(FitCost(ref, fit.spline), qp_cost, kCostRelativeTolerance * qp_cost);
  // and the fit's control points stay inside the real buffered bounds
  EXPECT_GE(fit.spline.control_points().minCoeff(), lo0);
  EXPECT_LE(fit.spline.control_points().maxCoeff(), hi0);
}

TEST(AlmFitTest, ConvexCaseMatchesADenseQp) {
  // thesis-mode velocity (begin and middle: linear), acceleration at the
  // knots and the angle bounds: a convex QP
  const JointTrajectory ref = FastElbow(2.0);
  FitOptions options;
  options.limits.velocity_scale = 0.8;
  options.limits.velocity_mode = VelocityMode::kThesis;
  options.limits.acceleration_limit = 20.0;
  options.limits.torque_scale.reset();
  options.limit_margin = 1e-6;
  MujocoInverseDynamics dyn(Hrp2());
  const FitResult fit = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  ASSERT_TRUE(fit.infeasible.empty()) << fit.infeasible.front();

  const double period = 0.2;
  const int m = fit.spline.num_control_points(), spans = m - 3;
  DenseModel dm = MakeDenseModel(ref, period, m);
  // the problem alm solves: every limit scaled by (1 - limit_margin), the
  // bounds moved inside by 0.1 limit_margin x range
  const JointInfo& info = Hrp2().Joint("RARM_JOINT3");
  const double aim = 1.0 - options.limit_margin;
  const double vlim = aim * 0.8 * info.velocity_limit;
  for (int k = 0; k < spans; ++k) {
    for (double u : {0.0, 0.5}) {
      const BasisWeights w = CubicBasis(u);
      dm.AddTwoSided(SpanRow(dm, k, {w.db[0] / period, w.db[1] / period, w.db[2] / period, w.db[3] / period}), vlim);
    }
    for (double u : {0.0, 1.0}) {
      if (u == 1.0 && k != spans - 1) continue;
      const BasisWeights w = CubicBasis(u);
      const double t2 = period * period;
      dm.AddTwoSided(SpanRow(dm, k, {w.ddb[0] / t2, w.ddb[1] / t2, w.ddb[2] / t2, w.ddb[3] / t2}), aim * 20.0);
    }
  }
  const double lo0 = info.range_lower + *options.limits.angle_buffer_rad;
  const double hi0 = info.range_upper - *options.limits.angle_buffer_rad;
  const double inset = 0.1 * options.limit_margin * (hi0 - lo0);
  const double lo = lo0 + inset, hi = hi0 - inset;
  dm.AddBounds(lo, hi);
  const Eigen::Map<const Eigen::VectorXd> theta(ref.angles.data(), ref.num_samples());
  const Eigen::VectorXd z = SolveDenseQp(dm.a, theta, dm.g, dm.h);
  const double qp_cost = (dm.a * z - theta).squaredNorm();
  // the QP solution is feasible and the limits bind
  EXPECT_LE((dm.g * z - dm.h).maxCoeff(), 1e-9);
  EXPECT_GT((dm.g * z - dm.h).maxCoeff(), -1e-6);
  EXPECT_NEAR(FitCost(ref, fit.spline), qp_cost, kCostRelativeTolerance * qp_cost);
}

// Every joint of the model in the reference: the right arm swings (seeded),
// the rest holds a pose inside its range.
JointTrajectory RandomArmDance(unsigned seed, double duration_s) {
  const RobotModel& robot = Hrp2();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> mid, amp, f1, f2, ph;
  for (const JointInfo& j : robot.joints()) {
    mid.push_back(j.range_lower + (0.35 + 0.3 * unit(rng)) * j.range());
    amp.push_back(0.5 * j.range() * unit(rng));
    f1.push_back(0.3 + 1.2 * unit(rng));
    f2.push_back(0.8 + 2.0 * unit(rng));
    ph.push_back(6.28 * unit(rng));
  }
  return MakeReference(robot.JointNames(), duration_s, [&](int j, double t) {
    const std::string& name = robot.joints()[j].name;
    if (name.rfind("RARM_", 0) != 0 || name == "RARM_JOINT6") return mid[j];
    return mid[j] + amp[j] * (0.6 * std::sin(6.283 * f1[j] * t + ph[j]) + 0.4 * std::sin(6.283 * f2[j] * t));
  });
}

FitOptions ArmOptions() {
  FitOptions options;
  options.joints = {"RARM_JOINT0", "RARM_JOINT1", "RARM_JOINT2", "RARM_JOINT3", "RARM_JOINT4", "RARM_JOINT5"};
  options.limits.velocity_scale = 0.8;
  options.limits.acceleration_limit = 30.0;
  options.limits.torque_scale = 1.0;
  return options;
}

TEST(AlmFitTest, MeetsEveryLimitOnSeededRandomFeasibleProblems) {
  MujocoInverseDynamics dyn(Hrp2());
  for (unsigned seed : {1u, 2u, 3u}) {
    const JointTrajectory ref = RandomArmDance(seed, 1.5);
    const FitResult fit = FitTrajectory(ref, nullptr, Hrp2(), dyn, ArmOptions());
    EXPECT_TRUE(fit.infeasible.empty()) << "seed " << seed << ": " << fit.infeasible.front();
    EXPECT_TRUE(fit.certificate.all_met) << "seed " << seed << ": " << fit.certificate.violations.front();
    EXPECT_TRUE(fit.stats.converged) << fit.stats.message;
    for (const JointCertificate& jc : fit.certificate.joints) {
      EXPECT_LE(jc.velocity.ratio, 1.0 + kLimitTolerance) << jc.joint;
      EXPECT_LE(jc.acceleration.ratio, 1.0 + kLimitTolerance) << jc.joint;
      EXPECT_LE(jc.torque.ratio, 1.0 + kLimitTolerance) << jc.joint;
      EXPECT_LE(jc.angle.ratio, 1.0 + kLimitTolerance) << jc.joint;
    }
    // some limit was binding, so the constraints did something
    double worst = 0.0;
    for (const JointCertificate& jc : fit.certificate.joints)
      worst = std::max({worst, jc.velocity.ratio, jc.acceleration.ratio, jc.torque.ratio});
    EXPECT_GT(worst, 0.99) << "seed " << seed;
  }
}

TEST(AlmFitTest, SameInputSameBytesWithOneOrTwoThreads) {
  MujocoInverseDynamics dyn(Hrp2());
  const JointTrajectory ref = RandomArmDance(5, 1.0);
  FitOptions options = ArmOptions();
  options.num_threads = 2;
  const FitResult a = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  const FitResult b = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  options.num_threads = 1;
  const FitResult c = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  ASSERT_EQ(a.spline.control_points().size(), b.spline.control_points().size());
  EXPECT_TRUE((a.spline.control_points().array() == b.spline.control_points().array()).all());
  EXPECT_TRUE((a.spline.control_points().array() == c.spline.control_points().array()).all());
}

TEST(AlmFitTest, ThesisVelocityModeOvershootsWhileExactDoesNot) {
  MujocoInverseDynamics dyn(Hrp2());
  const JointTrajectory ref = FastElbow(2.0);
  FitOptions options;
  options.limits.torque_scale.reset();
  options.limits.velocity_scale = 0.8;
  options.limits.velocity_mode = VelocityMode::kThesis;
  const FitResult thesis = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  options.limits.velocity_mode = VelocityMode::kExact;
  const FitResult exact = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  const double thesis_ratio = thesis.certificate.joints[0].velocity.ratio;
  EXPECT_GT(thesis_ratio, 1.0 + 1e-3);
  EXPECT_LE(thesis_ratio, 1.25 + kLimitTolerance);  // thesis eq. (5.12)
  EXPECT_TRUE(thesis.infeasible.empty());          // the mode knowingly checks less
  EXPECT_LE(exact.certificate.joints[0].velocity.ratio, 1.0 + kLimitTolerance);
  EXPECT_TRUE(exact.certificate.all_met);
}

TEST(AlmFitTest, EmptyBufferedRangeIsInfeasibleWithJointAndTime) {
  // FitTrajectory refuses angle_buffer_rad > 0.5 (fit_options.h), and every
  // HRP-2 joint spans more than 1 rad, so the solver is called directly
  MujocoInverseDynamics dyn(Hrp2());
  FitOptions options;
  options.limits.torque_scale.reset();
  options.limits.angle_buffer_rad = 1.3;  // RARM_JOINT3 spans 2.43 rad
  const JointTrajectory ref = FastElbow(1.0);
  const int m = fit_internal::NumControlPoints(ref.duration_s(), 0.2);
  const CubicSpline start(0.0, 0.2, ref.joint_names, Eigen::MatrixXd::Zero(m, 1));
  const fit_internal::ProblemLayout layout = fit_internal::MakeLayout(
      start, {true}, Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(m, 1, true));
  fit_internal::SolverInput input;
  input.reference = &ref;
  input.robot = &Hrp2();
  input.dynamics = &dyn;
  input.options = &options;
  for (SolverKind solver : {SolverKind::kAlm, SolverKind::kIpopt}) {
    const fit_internal::SolverOutput out = solver == SolverKind::kAlm
                                               ? fit_internal::SolveAlm(input, layout, layout.StartValues())
                                               : fit_internal::SolveIpopt(input, layout, layout.StartValues());
    ASSERT_FALSE(out.infeasible.empty()) << SolverName(solver);
    EXPECT_THAT(out.infeasible[0], HasSubstr("infeasible: RARM_JOINT3 at t=0.000 s: buffered range"))
        << SolverName(solver);
    EXPECT_FALSE(out.converged) << SolverName(solver);
  }
}

TEST(AlmFitTest, UnreachableWindowIsInfeasibleWithJointTimeAndExcess) {
  // refinement-style start: only control points 10..12 may move, between two
  // fixed plateaus 2.1 rad apart, too far for the velocity limit
  MujocoInverseDynamics dyn(Hrp2());
  const JointTrajectory ref = MakeReference({"RARM_JOINT3"}, 4.0, [](int, double t) { return t < 2.0 ? -0.1 : -2.2; });
  Eigen::MatrixXd cp(23, 1);
  for (int i = 0; i < 23; ++i) cp(i, 0) = i <= 9 ? -0.1 : -2.2;
  FitStart start{CubicSpline(0.0, 0.2, {"RARM_JOINT3"}, cp), Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(23, 1, false)};
  for (int i = 10; i <= 12; ++i) start.free(i, 0) = true;
  FitOptions options;
  options.limits.torque_scale.reset();
  options.limits.velocity_scale = 0.8;
  options.max_outer_iterations = 8;
  const FitResult fit = FitTrajectory(ref, nullptr, Hrp2(), dyn, options, &start);
  ASSERT_FALSE(fit.infeasible.empty());
  EXPECT_THAT(fit.infeasible[0], HasSubstr("infeasible: RARM_JOINT3 at t="));
  EXPECT_THAT(fit.infeasible[0], HasSubstr("velocity"));
  EXPECT_THAT(fit.infeasible[0], HasSubstr("exceeds the limit"));
  EXPECT_FALSE(fit.stats.converged);
  EXPECT_FALSE(fit.certificate.all_met);
}

TEST(AlmFitTest, WarmStartMovesOnlyFreeControlPointsAndHoldsLimitsAcrossEdges) {
  MujocoInverseDynamics dyn(Hrp2());
  FitOptions options;
  options.limits.torque_scale.reset();
  options.limits.velocity_scale = 0.8;
  options.limits.acceleration_limit = 20.0;
  const FitResult base = FitTrajectory(FastElbow(3.0), nullptr, Hrp2(), dyn, options);
  ASSERT_TRUE(base.certificate.all_met);
  // a shifted reference, re-optimized only on control points 5..11
  const JointTrajectory moved =
      MakeReference({"RARM_JOINT3"}, 3.0, [](int, double t) { return -1.0 + 1.5 * std::sin(2.0 * M_PI * 0.9 * t); });
  const int m = base.spline.num_control_points();
  FitStart start{base.spline, Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(m, 1, false)};
  for (int i = 5; i <= 11; ++i) start.free(i, 0) = true;
  const FitResult fit = FitTrajectory(moved, nullptr, Hrp2(), dyn, options, &start);
  EXPECT_TRUE(fit.infeasible.empty()) << fit.infeasible.front();
  EXPECT_TRUE(fit.certificate.all_met) << fit.certificate.violations.front();
  bool moved_any = false;
  for (int i = 0; i < m; ++i) {
    if (start.free(i, 0)) {
      moved_any |= fit.spline.control_points()(i, 0) != base.spline.control_points()(i, 0);
    } else {
      EXPECT_EQ(fit.spline.control_points()(i, 0), base.spline.control_points()(i, 0)) << i;
    }
  }
  EXPECT_TRUE(moved_any);
}

TEST(FitTrajectoryTest, SolverNoneInterpolatesTheReference) {
  MujocoInverseDynamics dyn(Hrp2());
  FitOptions options;
  options.solver = SolverKind::kNone;
  const JointTrajectory ref = FastElbow(1.0);
  const FitResult fit = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  EXPECT_EQ(fit.stats.solver, "none");
  EXPECT_NEAR(fit.stats.max_error_rad, 0.0, 1e-12);
  // the raw swing breaks the velocity limit, and the certificate says so
  EXPECT_FALSE(fit.certificate.all_met);
  EXPECT_GT(fit.certificate.joints[0].velocity.ratio, 1.0);
}

TEST(FitTrajectoryTest, OptimizedJointsDefaultToAllButTheHands) {
  JointTrajectory ref;
  ref.joint_names = {"CHEST_JOINT0", "RARM_JOINT6", "LARM_JOINT5", "LARM_JOINT6"};
  EXPECT_THAT(OptimizedJoints(ref, FitOptions{}), testing::ElementsAre("CHEST_JOINT0", "LARM_JOINT5"));
  FitOptions options;
  options.joints = {"NOPE"};
  EXPECT_THAT([&] { OptimizedJoints(ref, options); },
              testing::ThrowsMessage<std::invalid_argument>(HasSubstr("fit.joints: NOPE is not a joint")));
}

TEST(FitTrajectoryTest, BadOptionsNameTheKey) {
  MujocoInverseDynamics dyn(Hrp2());
  FitOptions options;
  options.knot_period_s = -0.2;
  EXPECT_THAT([&] { FitTrajectory(FastElbow(1.0), nullptr, Hrp2(), dyn, options); },
              testing::ThrowsMessage<std::invalid_argument>(HasSubstr("fit.knot_period_s = -0.2")));
  options = FitOptions{};
  options.limits.velocity_scale = -0.8;
  EXPECT_THAT([&] { FitTrajectory(FastElbow(1.0), nullptr, Hrp2(), dyn, options); },
              testing::ThrowsMessage<std::invalid_argument>(HasSubstr("fit.limits.velocity.scale = -0.8")));
}

}  // namespace
}  // namespace odori

namespace odori {
namespace {

TEST(AlmFitTest, HandTermPullsTheWristTowardsItsTargetOnTheInterval) {
  const RobotModel& robot = Hrp2();
  MujocoInverseDynamics dyn(robot);
  // the arm holds a pose; the human wrist is elsewhere during [0.5, 1.0] s
  Eigen::VectorXd pose = Eigen::VectorXd::Zero(robot.num_joints());
  pose[robot.JointIndex("RARM_JOINT0")] = -0.8;
  pose[robot.JointIndex("RARM_JOINT3")] = -1.0;
  Eigen::VectorXd other = pose;
  other[robot.JointIndex("RARM_JOINT0")] = -1.1;
  other[robot.JointIndex("RARM_JOINT3")] = -0.7;
  const JointTrajectory ref = MakeReference(robot.JointNames(), 1.5, [&](int j, double) { return pose[j]; });
  HandTargets hands;
  hands.right.resize(ref.num_samples(), 3);
  hands.left.resize(ref.num_samples(), 3);
  const Eigen::Vector3d target = robot.HandPosition(Side::kRight, other);
  for (int n = 0; n < ref.num_samples(); ++n) {
    hands.right.row(n) = target.transpose();
    hands.left.row(n) = robot.HandPosition(Side::kLeft, pose).transpose();
  }
  FitOptions options;
  options.limits.torque_scale.reset();
  options.hand.weight = 5.0;  // thesis eq. (5.2)
  const FitResult plain = FitTrajectory(ref, &hands, robot, dyn, options);  // no intervals: term off
  options.hand.intervals_s = {{0.5, 1.0}};
  const FitResult with_hand = FitTrajectory(ref, &hands, robot, dyn, options);
  ASSERT_TRUE(with_hand.infeasible.empty()) << with_hand.infeasible.front();
  EXPECT_TRUE(with_hand.certificate.all_met);
  auto wrist_error = [&](const CubicSpline& s, double t) {
    Eigen::VectorXd q(robot.num_joints());
    for (int j = 0; j < robot.num_joints(); ++j) q[j] = s.Value(s.JointIndex(robot.joints()[j].name), t);
    return (robot.HandPosition(Side::kRight, q) - target).norm();
  };
  const double before = wrist_error(plain.spline, 0.75), after = wrist_error(with_hand.spline, 0.75);
  EXPECT_GT(before, 0.05);          // the poses differ by centimetres
  EXPECT_LT(after, 0.7 * before);   // the hand term moves the wrist towards the target
  EXPECT_GT(with_hand.stats.rms_error_rad, plain.stats.rms_error_rad);  // at some joint-angle cost
}

}  // namespace
}  // namespace odori
