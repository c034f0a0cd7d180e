#include "motion/angle_continuity.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace odori {
namespace {

constexpr double kTolerance = 1e-12;                        // [rad]
constexpr AngleRange kShoulderPitch{-3.14159, 1.0472};      // HRP-2 JOINT0 [rad]
constexpr double kTurn = 2 * M_PI;                          // [rad]
constexpr std::array<double, 3> kTurns = {-1.0, 0.0, 1.0};  // branches around the chosen one

double MaxStep(const std::vector<double>& a) {
  double step = 0.0;
  for (size_t k = 1; k < a.size(); ++k) step = std::max(step, std::abs(a[k] - a[k - 1]));
  return step;
}

// Summed range excess of series + 2 pi turns.
double ExcessSum(const Eigen::VectorXd& series, double turns, const AngleRange& range) {
  double sum = 0.0;
  for (int k = 0; k < series.size(); ++k) sum += RangeExcess(series[k] + kTurn * turns, range);
  return sum;
}

// Samples of series + 2 pi turns outside the range.
int Outside(const Eigen::VectorXd& series, double turns, const AngleRange& range) {
  int outside = 0;
  for (int k = 0; k < series.size(); ++k)
    outside += RangeExcess(series[k] + kTurn * turns, range) > 0.0 ? 1 : 0;
  return outside;
}

TEST(AngleContinuityTest, WrapAndUnwrap) {
  EXPECT_NEAR(WrapToPi(3 * M_PI), M_PI, kTolerance);
  EXPECT_NEAR(WrapToPi(-M_PI), M_PI, kTolerance);
  std::vector<double> angle = {3.0, -3.1, 3.05, -3.0};
  Unwrap(&angle);
  EXPECT_LT(MaxStep(angle), M_PI);
  EXPECT_NEAR(angle[1], -3.1 + kTurn, kTolerance);
}

TEST(AngleContinuityTest, RangeExcess) {
  const AngleRange range{-1.0, 1.0};
  EXPECT_EQ(RangeExcess(0.5, range), 0.0);
  EXPECT_NEAR(RangeExcess(1.5, range), 0.5, kTolerance);
  EXPECT_NEAR(RangeExcess(0.5 + kTurn, range), kTurn - 0.5, kTolerance);
  EXPECT_NEAR(RangeExcess(-1.5, range), 0.5, kTolerance);
  EXPECT_EQ(RangeExcess(100.0, AngleRange()), 0.0);
  EXPECT_FALSE(AngleRange().bounded());
}

TEST(AngleContinuityTest, HoldFollowsTheChordWhereUndefined) {
  // frames 2..4 ill-defined (weight 0): replaced by the chord from frame 1 to 5
  std::vector<double> angle = {0.0, 0.1, 3.0, -3.0, 1.0, 0.5, 0.6};
  const std::vector<double> weight = {1, 1, 0, 0, 0, 1, 1};
  HoldWhereIllDefined(weight, &angle);
  const std::vector<double> expected = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  for (size_t k = 0; k < angle.size(); ++k) EXPECT_NEAR(angle[k], expected[k], kTolerance) << k;
}

TEST(AngleContinuityTest, HoldIsContinuousWhileTheRawAngleWhirls) {
  // near a singularity the raw angle spins ten turns within 100 frames (0.63
  // rad per frame, each sample wrapped into (-pi, pi]) while the weight dips
  // to 0 and back. The held angle (chord + w sin(raw - chord)) never moves
  // faster than the raw one plus the weight's change, and does not take up
  // the ten turns; a blend of the wrapped difference would jump by 2 pi w
  const int n = 200;
  const double raw_step = 20 * M_PI / 100;  // [rad] per frame
  std::vector<double> angle(n), weight(n);
  double max_weight_step = 0.0;
  for (int k = 0; k < n; ++k) {
    weight[k] = SmoothStep(std::abs(k - 100) / 50.0);  // 0 at frame 100, 1 outside frames 51..149
    if (k > 0) max_weight_step = std::max(max_weight_step, std::abs(weight[k] - weight[k - 1]));
    angle[k] = WrapToPi(0.2 + raw_step * std::clamp(k - 50, 0, 100));
  }
  const std::vector<double> raw = angle;
  HoldWhereIllDefined(weight, &angle);
  EXPECT_LE(MaxStep(angle), raw_step + max_weight_step + kTolerance);
  // exact where well-defined, and on the branch it entered with
  for (int k : {0, 50, 150, n - 1}) EXPECT_NEAR(WrapToPi(angle[k] - raw[k]), 0.0, kTolerance) << k;
  EXPECT_NEAR(angle[n - 1], 0.2, kTolerance);
}

TEST(AngleContinuityTest, HoldEndsOnTheBranchInsideTheRange) {
  // an arm overhead (pitch -2.8) swings through the sideways singularity to
  // behind (pitch 0.9): the shortest way ends at 0.9 - 2 pi, below the range;
  // the pitch is free in the singular zone, so the held path takes the
  // other way, through the middle of the range
  const std::vector<double> raw = {-2.8, -2.8, 1.0, -1.0, 2.0, 0.9, 0.9, 0.9};
  const std::vector<double> weight = {1, 1, 0, 0, 0, 1, 1, 1};
  std::vector<double> shortest = raw, in_range = raw;
  HoldWhereIllDefined(weight, &shortest);
  EXPECT_NEAR(shortest.back(), 0.9 - kTurn, kTolerance);
  HoldWhereIllDefined(weight, kShoulderPitch, nullptr, &in_range);
  EXPECT_NEAR(in_range.back(), 0.9, kTolerance);
  for (double a : in_range) EXPECT_EQ(RangeExcess(a, kShoulderPitch), 0.0) << a;
  EXPECT_LT(MaxStep(in_range), M_PI);
}

TEST(AngleContinuityTest, HoldWeighsTheCoaxialJoint) {
  // a coaxial joint takes up what the held one does not turn: other = 1 - held.
  // The held angle goes from 0 to 2.5 (mod 2 pi): the shortest way (+2.5)
  // drives the other joint to -1.5, outside its range [-1, 5]; the long way
  // (2.5 - 2 pi) keeps it inside (4.78)
  const std::vector<double> raw = {0.0, 0.0, 1.0, 2.0, 2.5, 2.5};
  const std::vector<double> weight = {1, 1, 0, 0, 1, 1};
  const CoaxialJoint other{[](int, double held) { return 1.0 - held; }, AngleRange{-1.0, 5.0}};
  std::vector<double> alone = raw, with_other = raw;
  HoldWhereIllDefined(weight, AngleRange(), nullptr, &alone);
  EXPECT_NEAR(alone.back(), 2.5, kTolerance);
  HoldWhereIllDefined(weight, AngleRange(), &other, &with_other);
  EXPECT_NEAR(with_other.back(), 2.5 - kTurn, kTolerance);
  EXPECT_LT(MaxStep(with_other), M_PI);
}

TEST(AngleContinuityTest, HoldUndoesAnEarlierWindingWhenItCan) {
  // a pitch that has wound a turn down while well-defined (0 -> -2 pi + 0.5,
  // below the range), then passes the singularity: of the branches that end
  // on the raw value, the one a turn up brings it back into the range
  std::vector<double> raw, weight;
  for (int k = 0; k <= 100; ++k) {
    raw.push_back(WrapToPi(-(kTurn - 0.5) * k / 100.0));
    weight.push_back(1.0);
  }
  for (int k = 0; k < 5; ++k) {
    raw.push_back(0.0);
    weight.push_back(0.0);
  }
  for (int k = 0; k < 10; ++k) {
    raw.push_back(0.6);
    weight.push_back(1.0);
  }
  std::vector<double> shortest = raw, held = raw;
  HoldWhereIllDefined(weight, &shortest);
  EXPECT_NEAR(shortest.back(), 0.6 - kTurn, kTolerance);
  HoldWhereIllDefined(weight, kShoulderPitch, nullptr, &held);
  EXPECT_NEAR(held.back(), 0.6, kTolerance);
  EXPECT_NEAR(held[100], 0.5 - kTurn, kTolerance);  // the winding itself stays
  EXPECT_LT(MaxStep(held), M_PI);
}

TEST(AngleContinuityTest, GuideSetsThePathThroughARun) {
  // the guide turns by 3.27 rad across the run, unevenly; the raw angle is
  // the guide plus 0.1 where defined, noise inside the run. The held angle
  // follows the guide (and its way round: the shortest chord would turn by
  // -3.01); with the guide unknown in the run it takes that chord
  const int n = 12;
  std::vector<double> raw(n), weight(n, 1.0), guide(n), truth(n);
  for (int k = 0; k < n; ++k) {
    const double s = static_cast<double>(k) / (n - 1);
    guide[k] = WrapToPi(0.1 + 4.0 * s * s);
    truth[k] = 0.2 + 4.0 * s * s;
    raw[k] = WrapToPi(truth[k]);
  }
  for (int k = 2; k < n - 2; ++k) {
    weight[k] = 0.0;
    raw[k] = 3.0;  // noise
  }
  std::vector<double> held = raw;
  HoldWhereIllDefined(weight, AngleRange(), nullptr, &guide, &held);
  for (int k = 0; k < n; ++k) EXPECT_NEAR(held[k], truth[k], kTolerance) << k;
  guide[5] = std::nan("");
  std::vector<double> chord = raw;
  HoldWhereIllDefined(weight, AngleRange(), nullptr, &guide, &chord);
  EXPECT_NEAR(chord.back(), truth.back() - kTurn, kTolerance);
  EXPECT_LT(MaxStep(chord), M_PI);
}

TEST(AngleContinuityTest, HoldAtTheEndsKeepsTheNearestValue) {
  std::vector<double> angle = {2.0, -2.0, 0.5, 0.6, 3.0};
  HoldWhereIllDefined({0, 0, 1, 1, 0}, &angle);
  EXPECT_NEAR(angle[0], 0.5, kTolerance);
  EXPECT_NEAR(angle[1], 0.5, kTolerance);
  EXPECT_NEAR(angle[4], 0.6, kTolerance);
  std::vector<double> none = {2.0, -2.0};
  HoldWhereIllDefined({0, 0}, &none);
  EXPECT_EQ(none[0], 0.0);
  EXPECT_EQ(none[1], 0.0);
}

TEST(AngleContinuityTest, SeriesInsideTheRangeKeepsItsTurn) {
  Eigen::VectorXd series = Eigen::VectorXd::LinSpaced(100, -3.0, 1.0);
  EXPECT_EQ(TurnOffsetIntoRange(series, kShoulderPitch), 0);
  EXPECT_EQ(TurnOffsetIntoRange(series.array() + 2 * kTurn, kShoulderPitch), -2);
  EXPECT_EQ(TurnOffsetIntoRange(series.array() + 100.0, AngleRange()), 0);
  EXPECT_EQ(TurnOffsetIntoRange(Eigen::VectorXd(), kShoulderPitch), 0);
}

TEST(AngleContinuityTest, WindingSeriesGetsTheOffsetOfLeastExcess) {
  // an arm windmilling: the pitch falls by three turns, continuously
  const Eigen::VectorXd series = Eigen::VectorXd::LinSpaced(601, 0.5, 0.5 - 3 * kTurn);
  EXPECT_EQ(CountTurnSteps(series), 0);
  const int turns = TurnOffsetIntoRange(series, kShoulderPitch);
  const int best = Outside(series, turns, kShoulderPitch);
  for (double other : kTurns) {
    if (other == 0.0) continue;
    EXPECT_GE(Outside(series, turns + other, kShoulderPitch), best) << turns + other;
  }
  // the range (4.19 rad wide) fits anywhere along the ramp: the tie goes to
  // the least summed excess, the range nearest the middle of the series
  EXPECT_EQ(turns, 1);
  // as many samples inside as the range holds: 4.19 rad at 0.0314 rad a sample
  EXPECT_LE(best, 601 - 133);
}

TEST(AngleContinuityTest, OffsetPrefersFewerSamplesOutsideToLessExcess) {
  // 60 samples at 1.0 (inside), 40 far out at 7.2: a turn down brings the
  // 40 in (0.92) and pushes the 60 out by 2.14 each; the summed excess would
  // prefer that (128 < 246 rad), the share outside keeps the series
  Eigen::VectorXd series(100);
  series.head(60).setConstant(1.0);
  series.tail(40).setConstant(7.2);
  EXPECT_GT(ExcessSum(series, 0, kShoulderPitch), ExcessSum(series, -1, kShoulderPitch));
  EXPECT_EQ(TurnOffsetIntoRange(series, kShoulderPitch), 0);
}

TEST(AngleContinuityTest, CountsOnlyStepsLargerThanPi) {
  Eigen::VectorXd series(5);
  series << 0.0, 3.0, 3.0 - kTurn, -3.0, 0.1;
  EXPECT_EQ(CountTurnSteps(series), 1);
}

}  // namespace
}  // namespace odori
