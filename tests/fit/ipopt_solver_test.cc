// The interior-point fit (solver ipopt) against independent solutions, and
// against alm on the same problems.
#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fit/fit.h"
#include "fit_test_util.h"
#include "motion/retarget.h"
#include "robot/mujoco_inverse_dynamics.h"
#include "spline/basis.h"

namespace odori {
namespace {

using fit_test::Hrp2;
using fit_test::MakeReference;

constexpr double kCostRelativeTolerance = 1e-6;  // solver cost vs the dense QP optimum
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

TEST(IpoptFitTest, BoundedProblemMatchesTheKnownOptimum) {
  // angle bounds only: a bounded least-squares problem, the same as alm's
  const JointTrajectory ref = FastElbow(2.0);
  FitOptions options;
  options.solver = SolverKind::kIpopt;
  options.limits.velocity_scale.reset();
  options.limits.torque_scale.reset();
  options.limit_margin = 1e-6;  // close to the real limits: costs comparable to 1e-6
  MujocoInverseDynamics dyn(Hrp2());
  const FitResult fit = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  ASSERT_TRUE(fit.infeasible.empty()) << fit.infeasible.front();
  EXPECT_TRUE(fit.certificate.all_met);

  const int m = fit.spline.num_control_points();
  DenseModel dm = MakeDenseModel(ref, 0.2, m);
  // the problem ipopt solves (fit/problem.h): bounds moved inside by 0.1 limit_margin x range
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

TEST(IpoptFitTest, ConvexCaseMatchesADenseQp) {
  // thesis-mode velocity (begin and middle: linear), acceleration at the
  // knots and the angle bounds: a convex QP
  const JointTrajectory ref = FastElbow(2.0);
  FitOptions options;
  options.solver = SolverKind::kIpopt;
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
  // the problem ipopt solves (fit/problem.h): every limit scaled by (1 - limit_margin), the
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

TEST(IpoptFitTest, ExactVelocityHoldsBetweenTheKnotsAndMatchesAlm) {
  // exact mode: the interior maximum (Bernstein form) is a nonlinear
  // constraint; both solvers solve the same problem, so their optima agree
  const JointTrajectory ref = FastElbow(2.0);
  FitOptions options;
  options.limits.velocity_scale = 0.8;
  options.limits.torque_scale.reset();
  options.limits.collision_margin_m.reset();
  MujocoInverseDynamics dyn(Hrp2());
  options.solver = SolverKind::kIpopt;
  const FitResult ipopt = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  options.solver = SolverKind::kAlm;
  const FitResult alm = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  ASSERT_TRUE(ipopt.infeasible.empty()) << ipopt.infeasible.front();
  EXPECT_TRUE(ipopt.stats.converged) << ipopt.stats.message;
  EXPECT_TRUE(ipopt.certificate.all_met);
  const JointCertificate& jc = ipopt.certificate.joints.front();
  EXPECT_LE(jc.velocity.ratio, 1.0 + 1e-9);
  EXPECT_GT(jc.velocity.ratio, 0.999);  // the limit binds
  const double cost_ipopt = FitCost(ref, ipopt.spline), cost_alm = FitCost(ref, alm.spline);
  EXPECT_NEAR(cost_ipopt, cost_alm, 1e-4 * cost_alm);
}

TEST(IpoptFitTest, UnreachableWindowIsInfeasibleWithJointTimeAndExcess) {
  // as alm's: only control points 10..12 may move, between two fixed
  // plateaus 2.1 rad apart, too far for the velocity limit
  MujocoInverseDynamics dyn(Hrp2());
  const JointTrajectory ref = MakeReference({"RARM_JOINT3"}, 4.0, [](int, double t) { return t < 2.0 ? -0.1 : -2.2; });
  Eigen::MatrixXd cp(23, 1);
  for (int i = 0; i < 23; ++i) cp(i, 0) = i <= 9 ? -0.1 : -2.2;
  FitStart start{CubicSpline(0.0, 0.2, {"RARM_JOINT3"}, cp),
                 Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(23, 1, false)};
  for (int i = 10; i <= 12; ++i) start.free(i, 0) = true;
  FitOptions options;
  options.solver = SolverKind::kIpopt;
  options.limits.torque_scale.reset();
  options.limits.velocity_scale = 0.8;
  const FitResult fit = FitTrajectory(ref, nullptr, Hrp2(), dyn, options, &start);
  ASSERT_FALSE(fit.infeasible.empty());
  EXPECT_THAT(fit.infeasible[0], testing::HasSubstr("infeasible: RARM_JOINT3 at t="));
  EXPECT_THAT(fit.infeasible[0], testing::HasSubstr("velocity"));
  EXPECT_THAT(fit.infeasible[0], testing::HasSubstr("exceeds the limit"));
  EXPECT_FALSE(fit.stats.converged);
  EXPECT_FALSE(fit.certificate.all_met);
}

// Every joint of the model in the reference: the right arm swings (seeded),
// the rest holds a pose inside its range (as alm_test.cc).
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
  options.solver = SolverKind::kIpopt;
  options.joints = {"RARM_JOINT0", "RARM_JOINT1", "RARM_JOINT2", "RARM_JOINT3", "RARM_JOINT4", "RARM_JOINT5"};
  options.limits.velocity_scale = 0.8;
  options.limits.acceleration_limit = 30.0;
  options.limits.torque_scale = 1.0;
  return options;
}

TEST(IpoptFitTest, MeetsEveryLimitOnSeededRandomFeasibleProblems) {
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

TEST(IpoptFitTest, SameInputSameBytesWithOneOrTwoThreads) {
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

const JointTrajectory& SalsaLeadWindow() {
  static const JointTrajectory* ref = [] {
    RetargetOptions options;
    options.trim_start_s = 0.05;  // the CMU lead-in frames (mocap README)
    JointTrajectory full = RetargetFile("../shared/mocap/cmu_60_12_salsa_lead.bvh", Hrp2(), options).trajectory;
    const int n = 3 * static_cast<int>(full.rate_hz) + 1;  // the first 3 s
    full.angles = Eigen::MatrixXd(full.angles.topRows(n));
    return new JointTrajectory(full);
  }();
  return *ref;
}

double Objective(const JointTrajectory& ref, const FitResult& fit, const FitOptions& options) {
  double sum = 0.0;
  for (const std::string& name : OptimizedJoints(ref, options)) {
    const int col = ref.JointIndex(name), j = fit.spline.JointIndex(name);
    for (int n = 0; n < ref.num_samples(); ++n) {
      const double e = fit.spline.Value(j, ref.time(n)) - ref.angles(n, col);
      sum += e * e;
    }
  }
  return sum;
}

TEST(IpoptFitTest, ReachesAlmsObjectiveOnTheSalsaLead) {
  // 3 s of the salsa lead, velocity 0.8 and torque 0.6 (so that torque
  // binds), no collision limit: the collision distances make the problem
  // nonconvex, and there the two solvers end in different local optima
  // (14 s salsa: ipopt 3.7% lower on the lead, 2.1% higher on the follow).
  // Both certified, objectives within 0.5%.
  const JointTrajectory& ref = SalsaLeadWindow();
  FitOptions options;
  options.limits.velocity_scale = 0.8;
  options.limits.torque_scale = 0.6;
  options.limits.collision_margin_m.reset();
  MujocoInverseDynamics dyn(Hrp2());
  options.solver = SolverKind::kAlm;
  const FitResult alm = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  options.solver = SolverKind::kIpopt;
  const FitResult ipopt = FitTrajectory(ref, nullptr, Hrp2(), dyn, options);
  ASSERT_TRUE(ipopt.infeasible.empty()) << ipopt.infeasible.front();
  EXPECT_TRUE(ipopt.stats.converged) << ipopt.stats.message;
  EXPECT_TRUE(ipopt.certificate.all_met);
  EXPECT_TRUE(alm.certificate.all_met);
  double torque = 0.0;
  for (const JointCertificate& jc : ipopt.certificate.joints) torque = std::max(torque, jc.torque.ratio);
  EXPECT_GT(torque, 0.999);  // the torque limit binds
  const double a = Objective(ref, alm, options), b = Objective(ref, ipopt, options);
  EXPECT_NEAR(b, a, 0.005 * a);
}

}  // namespace
}  // namespace odori
