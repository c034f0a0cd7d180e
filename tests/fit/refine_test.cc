#include "fit/refine.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fit_test_util.h"
#include "motion/retarget.h"
#include "robot/mujoco_inverse_dynamics.h"
#include "spline/subdivide.h"

namespace odori {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::ThrowsMessage;

constexpr double kRateHz = 200.0;
constexpr double kPi = 3.14159265358979323846;
constexpr double kRmsSlack = 0.0;  // the RMS error may not rise at all

// ---- window mapping (no fit) ----

CubicSpline FineSpline(int m) {
  return CubicSpline(0.0, 0.1, {"A", "B"}, Eigen::MatrixXd::Zero(m, 2));
}

// a certificate of one joint with the given velocity and torque checks,
// and the pairs `pairs` (name, min distance, met)
Certificate CertificateOf(LimitCheck velocity, LimitCheck torque,
                          const std::vector<std::tuple<std::string, double, bool>>& pairs) {
  Certificate c;
  JointCertificate j;
  j.joint = "RARM_JOINT0";
  j.velocity = velocity;
  j.torque = torque;
  c.joints.push_back(j);
  for (const auto& [name, distance, met] : pairs) {
    PairCheck p;
    p.pair = name;
    p.min_distance_m = distance;
    p.met = met;
    p.time_s = 1.5;
    c.collision.pairs.push_back(p);
  }
  return c;
}

LimitCheck Check(double peak, double limit, double time_s) {
  LimitCheck c;
  c.enabled = true;
  c.peak = peak;
  c.limit = limit;
  c.ratio = peak / limit;
  c.time_s = time_s;
  c.met = c.ratio <= 1.0;
  return c;
}

TEST(LostLimitsTest, AMetLimitBrokenABrokenOnePeakingHigherAndANewPairBelowTheMargin) {
  const Certificate before =
      CertificateOf(Check(0.9, 1.0, 0.5), Check(102.0, 100.0, 2.0), {{"A|B", 0.008, false}});
  // velocity held and breaks; torque broke and peaks higher; A|B broke and
  // comes no closer; C|D was beyond the query radius and breaks
  const Certificate after = CertificateOf(Check(1.25, 1.0, 0.75), Check(104.0, 100.0, 2.25),
                                          {{"A|B", 0.008, false}, {"C|D", 0.004, false}});
  const std::vector<LostLimit> lost = LostLimits(before, after);
  ASSERT_EQ(lost.size(), 3u);
  EXPECT_EQ(lost[0].subject, "RARM_JOINT0");
  EXPECT_EQ(lost[0].kind, LimitKind::kVelocity);
  EXPECT_DOUBLE_EQ(lost[0].value, 1.25);
  EXPECT_DOUBLE_EQ(lost[0].time_s, 0.75);
  EXPECT_FALSE(lost[0].was.has_value());
  EXPECT_EQ(lost[1].kind, LimitKind::kTorque);
  EXPECT_DOUBLE_EQ(lost[1].value, 1.04);
  ASSERT_TRUE(lost[1].was.has_value());
  EXPECT_DOUBLE_EQ(*lost[1].was, 1.02);
  EXPECT_EQ(lost[2].subject, "C|D");
  EXPECT_EQ(lost[2].kind, LimitKind::kCollision);
  EXPECT_DOUBLE_EQ(lost[2].value, 0.004);
  EXPECT_EQ(LostLimitsText(lost),
            "RARM_JOINT0 velocity 1.25x limit at t=0.75 s; RARM_JOINT0 torque 1.04x limit at t=2.25 s "
            "(was 1.02x); self-collision C|D 0.004 m at t=1.5 s");
}

TEST(LostLimitsTest, NothingLostWhereEveryLimitHoldsOrNoBrokenOneWorsens) {
  const Certificate before =
      CertificateOf(Check(0.9, 1.0, 0.5), Check(104.0, 100.0, 2.0), {{"A|B", 0.006, false}});
  const Certificate after =
      CertificateOf(Check(0.99, 1.0, 0.5), Check(103.0, 100.0, 2.0), {{"A|B", 0.007, false}, {"C|D", 0.02, true}});
  EXPECT_TRUE(LostLimits(before, after).empty());
  EXPECT_EQ(LostLimitsText({}), "");
  // a pair that held and breaks is lost, however close it came before
  const Certificate closer = CertificateOf(Check(0.9, 1.0, 0.5), Check(103.0, 100.0, 2.0),
                                           {{"A|B", 0.006, false}, {"C|D", 0.0099, false}});
  ASSERT_EQ(LostLimits(after, closer).size(), 2u);  // A|B closer than 0.007, C|D broken
  EXPECT_EQ(LostLimitsText(LostLimits(after, closer)),
            "self-collision A|B 0.006 m at t=1.5 s (was 0.007 m); self-collision C|D 0.0099 m at t=1.5 s");
}

TEST(MapWindowsTest, SupportOfTheIntervalIsFreed) {
  const CubicSpline fine = FineSpline(40);  // spans 0..36, [0, 3.7] s
  // [1.05, 1.25] s lies in spans 10..12: control points 10..15
  const std::vector<RefineWindow> w = MapWindows({{"A", 1.05, 1.25, 0}}, {}, fine, 6);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].joint, "A");
  EXPECT_EQ(w[0].first_control_point, 10);
  EXPECT_EQ(w[0].last_control_point, 15);
  EXPECT_EQ(w[0].free_control_points, 6);
  EXPECT_EQ(w[0].cause, "error");
  EXPECT_NEAR(w[0].start_s, 0.7, 1e-12);
  EXPECT_NEAR(w[0].end_s, 1.6, 1e-12);
}

TEST(MapWindowsTest, WidenMergeAndTie) {
  const CubicSpline fine = FineSpline(40);
  // a one-frame interval in span 20 (points 20..23) widens to 6: 19..24
  std::vector<RefineWindow> w = MapWindows({{"B", 2.02, 2.02, 0}}, {}, fine, 6);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].first_control_point, 19);
  EXPECT_EQ(w[0].last_control_point, 24);
  // an error and a density interval that overlap merge, cause names both
  w = MapWindows({{"B", 2.02, 2.02, 0}}, {{"B", 2.3, 2.5, 1}}, fine, 6);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].first_control_point, 19);
  EXPECT_EQ(w[0].last_control_point, 28);
  EXPECT_EQ(w[0].cause, "error+density");
  // far apart: two windows, by time
  w = MapWindows({{"A", 3.0, 3.1, 0}, {"A", 0.6, 0.7, 0}}, {}, fine, 6);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_LT(w[0].last_control_point, w[1].first_control_point);
  // reaching into the tied start or end group frees the whole group
  w = MapWindows({{"A", 0.0, 0.05, 0}, {"A", 3.65, 3.7, 0}}, {}, fine, 6);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].first_control_point, 0);
  EXPECT_EQ(w[1].last_control_point, 39);
  EXPECT_NEAR(w[0].start_s, 0.0, 1e-12);
  EXPECT_NEAR(w[1].end_s, fine.end_time_s(), 1e-12);
}

// A window of joint's control points first..last.
RefineWindow Window(const std::string& joint, int first, int last) {
  RefineWindow w;
  w.joint = joint;
  w.first_control_point = first;
  w.last_control_point = last;
  w.free_control_points = last - first + 1;
  return w;
}

LimitOptions VelocityOnly(double scale) {
  LimitOptions limits;
  limits.velocity_scale = scale;
  limits.torque_scale.reset();
  return limits;
}

// ---- refinement with the real fit on HRP-2 ----

class RefineTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    robot_ = &fit_test::Hrp2();
    dynamics_ = &fit_test::Hrp2Dynamics();
  }
  // A slow motion of three right-arm joints, at rest at both ends, with a
  // fast burst (3.5 - 5 Hz) that a 0.2 s spline cannot follow; seeded.
  static JointTrajectory Motion(unsigned seed, double seconds) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    JointTrajectory ref;
    ref.joint_names = {"RARM_JOINT0", "RARM_JOINT1", "RARM_JOINT3"};
    const double center[3] = {-0.6, -0.5, -1.0};
    const int n = static_cast<int>(seconds * kRateHz) + 1;
    ref.angles.resize(n, 3);
    for (int j = 0; j < 3; ++j) {
      const double f_slow = 0.3 + 0.3 * u(rng), a_slow = 0.2 + 0.2 * u(rng), phase = 2 * kPi * u(rng);
      const double f_fast = 3.5 + 1.5 * u(rng), a_fast = 0.05 * (1 + u(rng));
      const double burst_mid = 0.3 * seconds + 0.4 * seconds * u(rng);
      for (int i = 0; i < n; ++i) {
        const double t = i / kRateHz;
        const double envelope = std::exp(-std::pow((t - burst_mid) / 0.35, 2));
        const double ramp = 0.5 * (1 - std::cos(2 * kPi * t / seconds));
        ref.angles(i, j) = center[j] + ramp * a_slow * std::sin(2 * kPi * f_slow * t + phase) +
                           a_fast * envelope * std::sin(2 * kPi * f_fast * t);
      }
    }
    return ref;
  }
  static FitOptions Options() {
    FitOptions options;
    options.solver = SolverKind::kAlm;
    // tight: both limits are active in the base fit and after refinement
    options.limits.velocity_scale = 0.3;
    options.limits.torque_scale = 0.3;
    return options;
  }
  static const RobotModel* robot_;
  static MujocoInverseDynamics* dynamics_;
};
const RobotModel* RefineTest::robot_ = nullptr;
MujocoInverseDynamics* RefineTest::dynamics_ = nullptr;

TEST_F(RefineTest, NeverBreaksALimitAndNeverRaisesTheError) {
  for (unsigned seed = 1; seed <= 2; ++seed) {
    const JointTrajectory ref = Motion(seed, 2.0);
    const FitOptions options = Options();
    const FitResult base = FitTrajectory(ref, nullptr, *robot_, *dynamics_, options);
    ASSERT_TRUE(base.certificate.all_met) << "seed " << seed << ": " << ::testing::PrintToString(base.infeasible);
    const RefineResult refined = Refine(ref, nullptr, *robot_, *dynamics_, options, RefineOptions(), base);
    ASSERT_FALSE(refined.levels.empty()) << "seed " << seed;
    // the limits were tight: some peak of the base fit sits at its limit
    double top_ratio = 0.0;
    for (const JointCertificate& c : base.certificate.joints) {
      top_ratio = std::max({top_ratio, c.velocity.ratio, c.torque.ratio});
    }
    EXPECT_GT(top_ratio, 0.99);
    EXPECT_TRUE(refined.fit.certificate.all_met)
        << "seed " << seed << ": " << ::testing::PrintToString(refined.fit.certificate.violations);
    double rms = base.stats.rms_error_rad;
    for (const RefineLevel& level : refined.levels) {
      EXPECT_FALSE(level.windows.empty());
      EXPECT_TRUE(level.accepted) << "seed " << seed << " level " << level.level << ": " << level.note;
      EXPECT_LE(level.rms_error_after_rad, level.rms_error_before_rad + kRmsSlack);
      EXPECT_NEAR(level.rms_error_before_rad, rms, 1e-9);  // subdivision leaves the curve alone
      rms = level.rms_error_after_rad;
      std::printf("seed %u level %d: %zu windows, %d free, rms %.5f -> %.5f, max %.5f -> %.5f, %s %s\n", seed,
                  level.level, level.windows.size(), level.free_control_points, level.rms_error_before_rad,
                  level.rms_error_after_rad, level.max_error_before_rad, level.max_error_after_rad,
                  level.accepted ? "accepted" : "rejected", level.note.c_str());
    }
    EXPECT_NEAR(refined.fit.spline.knot_period_s(), 0.2 / std::pow(2.0, refined.levels.size()), 1e-15);
    EXPECT_LT(rms, base.stats.rms_error_rad);  // the burst is followed better
  }
}

TEST_F(RefineTest, ControlPointsOutsideTheWindowsAreBitIdentical) {
  const JointTrajectory ref = Motion(7, 2.0);
  FitOptions options = Options();
  options.limits.torque_scale.reset();  // velocity only: a level the fit can improve
  const FitResult base = FitTrajectory(ref, nullptr, *robot_, *dynamics_, options);
  RefineOptions one_level;
  one_level.levels = 1;
  const RefineResult refined = Refine(ref, nullptr, *robot_, *dynamics_, options, one_level, base);
  ASSERT_EQ(refined.levels.size(), 1u);
  ASSERT_TRUE(refined.levels[0].accepted) << refined.levels[0].note;
  const CubicSpline subdivided = Subdivide(base.spline);
  const Eigen::MatrixXd& p = refined.fit.spline.control_points();
  ASSERT_EQ(p.rows(), subdivided.num_control_points());
  int outside = 0, moved_inside = 0;
  for (int j = 0; j < p.cols(); ++j) {
    for (int i = 0; i < p.rows(); ++i) {
      bool in_window = false;
      for (const RefineWindow& w : refined.levels[0].windows) {
        in_window |= w.joint == subdivided.joint_names()[j] && i >= w.first_control_point && i <= w.last_control_point;
      }
      if (in_window) {
        moved_inside += p(i, j) != subdivided.control_points()(i, j);
      } else {
        ++outside;
        EXPECT_EQ(p(i, j), subdivided.control_points()(i, j)) << "joint " << j << " point " << i;
      }
    }
  }
  EXPECT_GT(outside, 0);
  EXPECT_GT(moved_inside, 0);
}

TEST_F(RefineTest, NothingFlaggedLeavesTheFitAlone) {
  // a slow motion from rest to rest, fitted within thErr everywhere, no density
  JointTrajectory ref;
  ref.joint_names = {"RARM_JOINT3"};
  ref.angles.resize(401, 1);
  for (int i = 0; i < 401; ++i) ref.angles(i, 0) = -1.0 + 0.1 * (1 - std::cos(kPi * i / 200.0));
  const FitOptions options = Options();
  const FitResult base = FitTrajectory(ref, nullptr, *robot_, *dynamics_, options);
  const RefineResult refined = Refine(ref, nullptr, *robot_, *dynamics_, options, RefineOptions(), base);
  EXPECT_TRUE(refined.levels.empty());
  EXPECT_EQ(refined.fit.spline.knot_period_s(), base.spline.knot_period_s());
  EXPECT_TRUE(refined.fit.spline.control_points() == base.spline.control_points());
}

TEST_F(RefineTest, BlendPiecesHoldsTheLimitsARefitBrokeOnlyWhereItBrokeThem) {
  // base: the certified fit of a slow motion (T = 0.2) subdivided to 0.1;
  // refit: control points pushed so far that the velocity breaks the limit,
  // at the first point of one piece and the last of the next (a piece's
  // points move spans first - 3 .. last), and a small change in a third
  const JointTrajectory ref = Motion(7, 3.0);
  FitOptions options = Options();
  options.limits.torque_scale.reset();
  const FitResult base = FitTrajectory(ref, nullptr, *robot_, *dynamics_, options);
  ASSERT_TRUE(base.certificate.all_met);
  const CubicSpline fine = Subdivide(base.spline);
  CubicSpline refit = fine;
  // 20 points in pieces of at least 6: [6, 11], [12, 18], [19, 25]
  const int first = 6, last = 18, quiet = 22;
  refit.mutable_control_points()(first, 0) += 0.5;   // [rad] over one 0.1 s span
  refit.mutable_control_points()(last, 0) += 0.5;    // [rad]
  refit.mutable_control_points()(quiet, 0) += 1e-3;  // [rad]
  ASSERT_FALSE(CertifySpline(refit, *robot_, *dynamics_, options.limits, kRateHz).all_met);
  const RefineWindow window = Window("RARM_JOINT0", 6, 25);

  std::vector<double> steps;
  const CubicSpline blend =
      BlendPieces(fine, refit, {window}, 6, *robot_, *dynamics_, options.limits, kRateHz, &steps);
  ASSERT_EQ(steps.size(), 3u);
  for (int p = 0; p < 2; ++p) {
    EXPECT_GT(steps[p], 0.0) << "piece " << p;
    EXPECT_LT(steps[p], 1.0) << "piece " << p;
  }
  EXPECT_EQ(steps[2], 1.0);
  EXPECT_TRUE(CertifySpline(blend, *robot_, *dynamics_, options.limits, kRateHz).all_met);
  EXPECT_NEAR(blend.control_points()(first, 0), fine.control_points()(first, 0) + steps[0] * 0.5, 1e-12);
  EXPECT_NEAR(blend.control_points()(last, 0), fine.control_points()(last, 0) + steps[1] * 0.5, 1e-12);
  EXPECT_EQ(blend.control_points()(quiet, 0), refit.control_points()(quiet, 0));
  // outside the window and on the other joints: the base, bit for bit
  for (int i = 0; i < fine.num_control_points(); ++i) {
    for (int j = 0; j < fine.num_joints(); ++j) {
      if (j != 0 || i < 6 || i > 25) {
        EXPECT_EQ(blend.control_points()(i, j), fine.control_points()(i, j));
      }
    }
  }
  // one bisection step further would break the velocity limit: the step is the largest
  for (int p = 0; p < 2; ++p) {
    CubicSpline further = blend;
    const int k = p == 0 ? first : last;
    further.mutable_control_points()(k, 0) = fine.control_points()(k, 0) + std::min(1.0, steps[p] + 2.0 / 4096) * 0.5;
    EXPECT_FALSE(CertifySpline(further, *robot_, *dynamics_, options.limits, kRateHz).all_met) << "piece " << p;
  }
}

TEST(BlendPiecesTest, ALimitTheBaseBreaksMayNotPeakHigher) {
  // the base is already over velocity 0.3 everywhere; the refit only steeper
  const RobotModel& robot = fit_test::Hrp2();
  Eigen::MatrixXd points(12, 1);
  points.col(0).setLinSpaced(12, -0.3, -2.5);  // 2 rad/s
  const CubicSpline base(0.0, 0.1, {"RARM_JOINT0"}, points);
  points.col(0).setLinSpaced(12, -0.2, -2.9);
  const CubicSpline refit(0.0, 0.1, {"RARM_JOINT0"}, points);
  const LimitOptions limits = VelocityOnly(0.3);
  ASSERT_FALSE(CertifySpline(base, robot, fit_test::Hrp2Dynamics(), limits, kRateHz).all_met);
  const RefineWindow window = Window("RARM_JOINT0", 0, 11);
  std::vector<double> steps;
  const CubicSpline blend =
      BlendPieces(base, refit, {window}, 6, robot, fit_test::Hrp2Dynamics(), limits, kRateHz, &steps);
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0], 0.0);
  EXPECT_EQ(steps[1], 0.0);
  EXPECT_TRUE(blend.control_points() == base.control_points());
}

TEST(BlendPiecesTest, PiecesNeverSplitATiedGroup) {
  // min_piece_points 1: pieces of the tied group's three points at least,
  // so p0 = p1 = p2 stays true (the start at rest)
  const RobotModel& robot = fit_test::Hrp2();
  const CubicSpline base(0.0, 0.1, {"RARM_JOINT0"}, Eigen::MatrixXd::Constant(12, 1, -0.3));
  CubicSpline refit = base;
  refit.mutable_control_points().col(0).setLinSpaced(12, -0.3, -1.4);  // too fast over 0.9 s
  refit.mutable_control_points().topRows(3).setConstant(-0.5);  // tied, as a fit leaves them
  refit.mutable_control_points().bottomRows(3).setConstant(-1.4);
  const RefineWindow window = Window("RARM_JOINT0", 0, 11);
  const LimitOptions limits = VelocityOnly(0.3);
  std::vector<double> steps;
  const CubicSpline blend =
      BlendPieces(base, refit, {window}, 1, robot, fit_test::Hrp2Dynamics(), limits, kRateHz, &steps);
  EXPECT_EQ(steps.size(), 4u);
  EXPECT_EQ(blend.control_points()(0, 0), blend.control_points()(1, 0));
  EXPECT_EQ(blend.control_points()(1, 0), blend.control_points()(2, 0));
  EXPECT_EQ(blend.control_points()(9, 0), blend.control_points()(10, 0));
  EXPECT_EQ(blend.control_points()(10, 0), blend.control_points()(11, 0));
}

TEST_F(RefineTest, BlendPiecesHoldsTheTorqueLimitAndKeepsPartOfTheGain) {
  // base: certified under torque 0.3 alone; refit: the same problem at T/2
  // without the torque limit, as Refine re-fits, which breaks it
  const JointTrajectory ref = Motion(3, 3.0);
  FitOptions options = Options();
  options.limits.velocity_scale.reset();
  const FitResult base = FitTrajectory(ref, nullptr, *robot_, *dynamics_, options);
  ASSERT_TRUE(base.certificate.all_met);
  FitStart start;
  start.spline = Subdivide(base.spline);
  start.free = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(start.spline.num_control_points(),
                                                                          start.spline.num_joints(), false);
  start.free.col(0).setConstant(true);
  FitOptions kinematic = options;
  kinematic.limits.torque_scale.reset();
  const FitResult refit = FitTrajectory(ref, nullptr, *robot_, *dynamics_, kinematic, &start);
  const Certificate broken = CertifySpline(refit.spline, *robot_, *dynamics_, options.limits, kRateHz);
  ASSERT_FALSE(broken.joints[0].torque.met);
  const RefineWindow window = Window("RARM_JOINT0", 0, start.spline.num_control_points() - 1);

  std::vector<double> steps;
  const CubicSpline blend =
      BlendPieces(start.spline, refit.spline, {window}, 6, *robot_, *dynamics_, options.limits, kRateHz, &steps);
  const Certificate certificate = CertifySpline(blend, *robot_, *dynamics_, options.limits, kRateHz);
  EXPECT_TRUE(certificate.all_met) << ::testing::PrintToString(certificate.violations);
  EXPECT_EQ(steps.size(), static_cast<std::size_t>(window.free_control_points / 6));
  EXPECT_LT(*std::min_element(steps.begin(), steps.end()), 1.0);  // the torque limit held some piece back
  // the refit lowered the error and a single piece is kept in part (per
  // piece steps could raise it, which Refine's RMS check rejects)
  const std::vector<std::string> joints = {"RARM_JOINT0"};
  EXPECT_LT(MeasureTrackingErrors(ref, blend, joints).rms_rad,
            MeasureTrackingErrors(ref, start.spline, joints).rms_rad);
}

TEST_F(RefineTest, RejectsBadOptions) {
  const JointTrajectory ref = Motion(1, 1.0);
  const FitResult base;
  RefineOptions bad;
  bad.levels = -1;
  EXPECT_THAT([&] { Refine(ref, nullptr, *robot_, *dynamics_, Options(), bad, base); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("refine.levels = -1 must be >= 0")));
  bad = RefineOptions();
  bad.error_threshold_rad = -0.1;
  EXPECT_THAT([&] { Refine(ref, nullptr, *robot_, *dynamics_, Options(), bad, base); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("refine.error_threshold_rad = -0.1 must be > 0")));
  bad = RefineOptions();
  bad.min_window_control_points = 0;
  EXPECT_THAT([&] { Refine(ref, nullptr, *robot_, *dynamics_, Options(), bad, base); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("refine.min_window_control_points = 0 must be >= 1")));
  bad = RefineOptions();
  bad.refit_iterations = 0;
  EXPECT_THAT([&] { Refine(ref, nullptr, *robot_, *dynamics_, Options(), bad, base); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("refine.refit_iterations = 0 must be >= 1")));
}

// The first 3 s of the salsa lead (the CMU lead-in frames trimmed, mocap README).
JointTrajectory SalsaLeadStart() {
  RetargetOptions retarget;
  retarget.trim_start_s = 0.05;
  JointTrajectory ref =
      RetargetFile("../shared/mocap/cmu_60_12_salsa_lead.bvh", fit_test::Hrp2(), retarget).trajectory;
  ref.angles = Eigen::MatrixXd(ref.angles.topRows(3 * static_cast<int>(ref.rate_hz) + 1));
  return ref;
}

// Velocity 0.8 and torque 0.6 (so that torque binds), no collision limit.
FitOptions TorqueBinds(SolverKind solver) {
  FitOptions options;
  options.solver = solver;
  options.limits.velocity_scale = 0.8;
  options.limits.torque_scale = 0.6;
  options.limits.collision_margin_m.reset();
  return options;
}

TEST(RefineIpoptTest, IpoptRefitsOptimizeTorqueWithoutBlending) {
  const JointTrajectory ref = SalsaLeadStart();
  MujocoInverseDynamics dyn(fit_test::Hrp2());
  const FitOptions options = TorqueBinds(SolverKind::kAlm);
  const FitResult base = FitTrajectory(ref, nullptr, fit_test::Hrp2(), dyn, options);
  ASSERT_TRUE(base.certificate.all_met);
  RefineOptions refine;
  refine.levels = 1;
  refine.refit_solver = RefineOptions::RefitSolver::kIpopt;
  const RefineResult refined = Refine(ref, nullptr, fit_test::Hrp2(), dyn, options, refine, base);
  ASSERT_EQ(refined.levels.size(), 1u);
  const RefineLevel& level = refined.levels.front();
  EXPECT_TRUE(level.accepted) << level.note;
  // the refit met torque itself: nothing was blended back
  EXPECT_THAT(level.note, Not(HasSubstr("blended"))) << level.note;
  EXPECT_LT(level.rms_error_after_rad, level.rms_error_before_rad);
  EXPECT_TRUE(refined.fit.certificate.all_met) << ::testing::PrintToString(refined.fit.certificate.violations);
  double torque = 0.0;
  for (const JointCertificate& jc : refined.fit.certificate.joints) torque = std::max(torque, jc.torque.ratio);
  EXPECT_GT(torque, 0.99);  // the torque limit binds
}

// refine.refit_iterations bounds an ipopt refit: over all its passes IPOPT
// takes no more, says it stopped short, and refinement still keeps every
// limit and never raises the error (what the refit left broken is blended
// back).
TEST(RefineIpoptTest, ARefitStopsAtItsIterationBudget) {
  constexpr int kBudget = 5;
  const JointTrajectory ref = SalsaLeadStart();
  MujocoInverseDynamics dyn(fit_test::Hrp2());
  const FitOptions options = TorqueBinds(SolverKind::kIpopt);
  const FitResult base = FitTrajectory(ref, nullptr, fit_test::Hrp2(), dyn, options);
  ASSERT_TRUE(base.certificate.all_met);

  // the refit alone: the subdivided spline, the right arm freed over 1-2 s
  FitStart start;
  start.spline = Subdivide(base.spline);
  start.free = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>::Constant(start.spline.num_control_points(),
                                                                          start.spline.num_joints(), false);
  for (int j = 0; j < start.spline.num_joints(); ++j) {
    if (start.spline.joint_names()[j].rfind("RARM_", 0) != 0) continue;
    for (int i = 0; i < start.spline.num_control_points(); ++i) {
      const double t = start.spline.t0_s() + (i - 1) * start.spline.knot_period_s();
      start.free(i, j) = t >= 1.0 && t <= 2.0;
    }
  }
  start.ipopt_iterations = kBudget;
  FitOptions refit = options;
  refit.knot_period_s = start.spline.knot_period_s();
  const FitResult stopped = FitTrajectory(ref, nullptr, fit_test::Hrp2(), dyn, refit, &start);
  EXPECT_LE(stopped.stats.inner_iterations, kBudget);
  EXPECT_GT(stopped.stats.inner_iterations, 0);
  EXPECT_FALSE(stopped.stats.converged);
  EXPECT_TRUE(stopped.stats.iteration_budget_spent);
  EXPECT_THAT(stopped.stats.message, HasSubstr("Maximum_Iterations_Exceeded")) << stopped.stats.message;
  start.ipopt_iterations = 0;  // no budget: the same refit converges
  const FitResult whole = FitTrajectory(ref, nullptr, fit_test::Hrp2(), dyn, refit, &start);
  EXPECT_TRUE(whole.stats.converged);
  EXPECT_FALSE(whole.stats.iteration_budget_spent);

  RefineOptions refine;
  refine.levels = 1;
  refine.refit_iterations = kBudget;
  const RefineResult refined = Refine(ref, nullptr, fit_test::Hrp2(), dyn, options, refine, base);
  ASSERT_EQ(refined.levels.size(), 1u);
  const RefineLevel& level = refined.levels.front();
  EXPECT_THAT(level.note, HasSubstr("its refit stopped at refine.refit_iterations = 5")) << level.note;
  EXPECT_LE(level.rms_error_after_rad, level.rms_error_before_rad) << level.note;
  EXPECT_TRUE(refined.fit.certificate.all_met) << ::testing::PrintToString(refined.fit.certificate.violations);
}

// auto is the winner case by case: the fit's solver, with or without the
// collision limit; alm and ipopt override it; thesis keeps its own
// projection whatever is asked.
TEST(RefineIpoptTest, RefitSolverForPicksTheWinnerOfEachCase) {
  using Refit = RefineOptions::RefitSolver;
  constexpr SolverKind kAlm = SolverKind::kAlm, kIpopt = SolverKind::kIpopt, kThesis = SolverKind::kThesis;
  struct Case {
    SolverKind fit;
    bool collision;
    Refit refit;
    SolverKind expected;
  };
  const Case cases[] = {
      {kIpopt, true, Refit::kAuto, kIpopt},   {kIpopt, true, Refit::kIpopt, kIpopt},
      {kIpopt, false, Refit::kAuto, kIpopt},  {kIpopt, false, Refit::kAlm, kAlm},
      {kAlm, true, Refit::kAuto, kAlm},       {kAlm, false, Refit::kAuto, kAlm},
      {kIpopt, true, Refit::kAlm, kAlm},
      {kAlm, false, Refit::kIpopt, kIpopt},   {kThesis, false, Refit::kAlm, kThesis},
      {kThesis, true, Refit::kIpopt, kThesis},
  };
  for (const Case& c : cases) {
    FitOptions options;
    options.solver = c.fit;
    if (!c.collision) options.limits.collision_margin_m.reset();
    EXPECT_EQ(RefitSolverFor(options, c.refit), c.expected)
        << SolverName(c.fit) << (c.collision ? " with" : " without") << " collision, refit " << static_cast<int>(c.refit);
  }
  EXPECT_TRUE(FitOptions().limits.collision_margin_m.has_value());  // the default: collision on
}

// refine.refit_solver after a level-0 ipopt fit: auto refits with ipopt,
// alm refits with alm (torque left out, blended back), each certified.
TEST(RefineIpoptTest, RefitSolverPicksWhoRefitsAnIpoptFit) {
  const JointTrajectory ref = SalsaLeadStart();
  MujocoInverseDynamics dyn(fit_test::Hrp2());
  const FitOptions options = TorqueBinds(SolverKind::kIpopt);
  const FitResult base = FitTrajectory(ref, nullptr, fit_test::Hrp2(), dyn, options);
  ASSERT_TRUE(base.certificate.all_met);
  ASSERT_EQ(base.stats.solver, "ipopt");
  for (const auto& [refit, solver] : {std::make_pair(RefineOptions::RefitSolver::kAuto, "ipopt"),
                                      std::make_pair(RefineOptions::RefitSolver::kAlm, "alm")}) {
    RefineOptions refine;
    refine.levels = 1;
    refine.refit_solver = refit;
    const RefineResult refined = Refine(ref, nullptr, fit_test::Hrp2(), dyn, options, refine, base);
    ASSERT_EQ(refined.levels.size(), 1u);
    const RefineLevel& level = refined.levels.front();
    ASSERT_TRUE(level.accepted) << solver << ": " << level.note;
    EXPECT_EQ(refined.fit.stats.solver, solver);  // the kept level is the refit's
    EXPECT_LT(level.rms_error_after_rad, level.rms_error_before_rad) << solver;
    EXPECT_TRUE(refined.fit.certificate.all_met) << solver << ": "
                                                 << ::testing::PrintToString(refined.fit.certificate.violations);
  }
}

}  // namespace
}  // namespace odori
