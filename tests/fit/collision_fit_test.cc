// The self-collision limit in the alm fit: on the demo's palm-through-palm
// moment and on a start in penetration, the fit keeps every pair at >= the
// margin; without the limit the same references come closer or collide.
// The hand term (on the salsa's first 1.5 s) and refinement keep it too.
#include <cmath>
#include <optional>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "fit/certificate.h"
#include "fit/fit.h"
#include "fit/refine.h"
#include "fit_test_util.h"
#include "motion/demo_dance.h"
#include "motion/retarget.h"
#include "robot/self_collision.h"

namespace odori {
namespace {

using fit_test::Hrp2;
using fit_test::Hrp2Dynamics;

// Samples [first, first + count) of `ref` as a trajectory starting at 0 s.
JointTrajectory Window(const JointTrajectory& ref, double start_s, double duration_s) {
  JointTrajectory out = ref;
  const int first = static_cast<int>(std::lround((start_s - ref.t0_s) * ref.rate_hz));
  const int count = static_cast<int>(std::lround(duration_s * ref.rate_hz)) + 1;
  out.t0_s = 0.0;
  out.angles = ref.angles.middleRows(first, count);
  return out;
}

// The demo around 6.41 s, where its right finger goes 8.5 cm into the left palm.
const JointTrajectory& DemoPalms() {
  static const JointTrajectory* ref =
      new JointTrajectory(Window(DemoDanceTrajectory(kControlRateHz, 0.0, 0.0), 5.6, 1.6));
  return *ref;
}

// The first 1.5 s of the salsa lead: hands on hips, inside the waist at t = 0.
struct Clip {
  JointTrajectory trajectory;
  HandTargets hands;
};
const Clip& SalsaStart() {
  static const Clip* clip = [] {
    RetargetOptions options;
    options.trim_start_s = 0.05;  // the CMU lead-in frames (mocap README)
    const RetargetResult full = RetargetFile("../shared/mocap/cmu_60_12_salsa_lead.bvh", Hrp2(), options);
    auto* c = new Clip{Window(full.trajectory, full.trajectory.t0_s, 1.5), {}};
    c->hands.right = full.hands.right.topRows(c->trajectory.num_samples());
    c->hands.left = full.hands.left.topRows(c->trajectory.num_samples());
    return c;
  }();
  return *clip;
}

FitOptions Options(std::optional<double> margin) {
  FitOptions options;
  options.solver = SolverKind::kAlm;
  options.limits.collision_margin_m = margin;
  options.limits.torque_scale.reset();  // kinematic limits and collision: the fast fit
  return options;
}

void ExpectCollisionCertified(const FitResult& fit, double margin) {
  ASSERT_TRUE(fit.infeasible.empty()) << fit.infeasible.front();
  EXPECT_TRUE(fit.certificate.all_met) << ::testing::PrintToString(fit.certificate.violations);
  const CollisionCheck& cc = fit.certificate.collision;
  EXPECT_TRUE(cc.enabled);
  EXPECT_TRUE(cc.met);
  EXPECT_GE(cc.min_distance_m, margin - kCollisionTolerance) << cc.pair << " at " << cc.time_s;
  EXPECT_GE(cc.between_samples_bound_m, 0.0);
  for (const PairCheck& p : cc.pairs) EXPECT_TRUE(p.met) << p.pair;
}

TEST(CollisionFitTest, DemoPalmsKeepTheMarginAndCollideWithout) {
  const FitResult off = FitTrajectory(DemoPalms(), nullptr, Hrp2(), Hrp2Dynamics(), Options(std::nullopt));
  EXPECT_FALSE(off.certificate.collision.enabled);
  EXPECT_TRUE(off.certificate.collision.met);  // off: reported, not judged
  EXPECT_LT(off.certificate.collision.min_distance_m, 0.009) << off.certificate.collision.pair;

  const FitResult on = FitTrajectory(DemoPalms(), nullptr, Hrp2(), Hrp2Dynamics(), Options(0.01));
  ExpectCollisionCertified(on, 0.01);
  // it costs accuracy only where the palms meet
  EXPECT_LT(on.stats.rms_error_rad, off.stats.rms_error_rad + 0.02);
}

// A reference that starts with the right palm 1-3 cm inside the waist (a
// pose found among random ones), holds it 0.2 s and swings to the rest pose.
JointTrajectory StartInsideTheWaist() {
  SelfCollision collision(Hrp2(), 0.05);
  std::mt19937 rng(21);
  Eigen::VectorXd start;
  for (int trial = 0; trial < 100000 && start.size() == 0; ++trial) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(Hrp2().num_joints());
    for (const char* name : {"RARM_JOINT0", "RARM_JOINT1", "RARM_JOINT2", "RARM_JOINT3", "RARM_JOINT4", "RARM_JOINT5"}) {
      const JointInfo& j = Hrp2().Joint(name);
      q[Hrp2().JointIndex(name)] = std::uniform_real_distribution<double>(j.range_lower + 0.1, j.range_upper - 0.1)(rng);
    }
    double waist = 1.0, others = 1.0;
    for (const PairDistance& pd : collision.Near(q, false)) {
      const std::string name = collision.pairs()[pd.pair].name();
      (name == "waist|RARM_palm" ? waist : others) = std::min(name == "waist|RARM_palm" ? waist : others, pd.distance_m);
    }
    if (waist < -0.01 && waist > -0.03 && others > -0.01) start = q;
  }
  EXPECT_EQ(start.size(), Hrp2().num_joints()) << "no start pose found";
  const std::vector<std::string> names = Hrp2().JointNames();
  return fit_test::MakeReference(names, 1.5, [&](int j, double t) {
    const double blend = t < 0.2 ? 0.0 : t > 1.2 ? 1.0 : 0.5 - 0.5 * std::cos(M_PI * (t - 0.2));
    return (1.0 - blend) * start[j];
  });
}

TEST(CollisionFitTest, AStartInPenetrationIsPushedOut) {
  const JointTrajectory ref = StartInsideTheWaist();
  const FitResult off = FitTrajectory(ref, nullptr, Hrp2(), Hrp2Dynamics(), Options(std::nullopt));
  ASSERT_LT(off.certificate.collision.min_distance_m, -0.005);
  EXPECT_LT(off.certificate.collision.time_s, 0.2);
  EXPECT_EQ(off.certificate.collision.pair, "waist|RARM_palm");
  const FitResult on = FitTrajectory(ref, nullptr, Hrp2(), Hrp2Dynamics(), Options(0.01));
  ExpectCollisionCertified(on, 0.01);
}

TEST(CollisionFitTest, TheHandTermWorksBesideIt) {
  const Clip& salsa = SalsaStart();
  FitOptions options = Options(0.01);
  options.hand.intervals_s = {{0.0, 1.5}};
  const FitResult with_hand = FitTrajectory(salsa.trajectory, &salsa.hands, Hrp2(), Hrp2Dynamics(), options);
  ExpectCollisionCertified(with_hand, 0.01);
  // the hand term pulls the wrists towards the dancer's: the hand error drops
  const FitResult without = FitTrajectory(salsa.trajectory, nullptr, Hrp2(), Hrp2Dynamics(), Options(0.01));
  auto hand_error = [&](const FitResult& fit) {
    double sum = 0.0;
    const JointTrajectory& ref = salsa.trajectory;
    for (int n = 0; n < ref.num_samples(); ++n) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(Hrp2().num_joints());
      for (int j = 0; j < fit.spline.num_joints(); ++j)
        q[Hrp2().JointIndex(fit.spline.joint_names()[j])] = fit.spline.Value(j, ref.time(n));
      sum += (Hrp2().HandPosition(Side::kRight, q) - salsa.hands.right.row(n).transpose()).squaredNorm();
    }
    return sum;
  };
  EXPECT_LT(hand_error(with_hand), hand_error(without));
}

TEST(CollisionFitTest, RefinementKeepsTheMargin) {
  const FitOptions options = Options(0.01);
  const FitResult base = FitTrajectory(DemoPalms(), nullptr, Hrp2(), Hrp2Dynamics(), options);
  RefineOptions refine;
  refine.levels = 2;
  const RefineResult refined = Refine(DemoPalms(), nullptr, Hrp2(), Hrp2Dynamics(), options, refine, base);
  ExpectCollisionCertified(refined.fit, 0.01);
}

TEST(CollisionFitTest, RejectsAMarginOutOfRange) {
  FitOptions options = Options(0.5);
  try {
    FitTrajectory(DemoPalms(), nullptr, Hrp2(), Hrp2Dynamics(), options);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fit.limits.collision.margin_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace odori
