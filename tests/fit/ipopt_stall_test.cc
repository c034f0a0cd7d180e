// StallWatch: when an IPOPT pass stops at its best feasible iterate. The
// sequences follow the level-2 refit of the salsa lead at every default
// limit (collision off) traced with ODORI_IPOPT_TRACE=2: a run of 14
// feasible iterates that climb before the objective falls again, and a
// cycle with 4 feasible iterates in each 16, none better than the best. The
// first iterate observed is the start (objective 468.93 there).
#include "fit/ipopt_stall.h"

#include <cmath>

#include <gtest/gtest.h>

#include "fit/collision_family.h"

namespace odori::fit_internal {
namespace {

using Step = StallWatch::Step;

TEST(StallWatchTest, InfeasibleIteratesNeverStallAndKeepNoBest) {
  StallWatch watch;
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(watch.Observe(false, 468.93 - i), Step::kInfeasible);
  EXPECT_EQ(watch.Observe(true, 451.43), Step::kBest);
  EXPECT_DOUBLE_EQ(watch.best_objective(), 451.43);
}

TEST(StallWatchTest, ARunOfFourteenClimbingIteratesDoesNotStall) {
  StallWatch watch;
  ASSERT_EQ(watch.Observe(false, 468.93), Step::kInfeasible);
  ASSERT_EQ(watch.Observe(true, 451.427), Step::kBest);
  for (int i = 1; i <= 14; ++i) EXPECT_EQ(watch.Observe(true, 451.427 + 0.08 * i), Step::kStale) << i;
  for (int i = 0; i < 80; ++i) EXPECT_EQ(watch.Observe(false, 440.0 - i), Step::kInfeasible);
  EXPECT_EQ(watch.Observe(true, 424.549), Step::kBest);  // the fall resets the count
  for (int i = 1; i < StallWatch::kStallIterates; ++i) EXPECT_EQ(watch.Observe(true, 424.6), Step::kStale) << i;
  EXPECT_DOUBLE_EQ(watch.best_objective(), 424.549);
}

TEST(StallWatchTest, ACycleAboveTheBestStallsAtTheTwentyFifthStaleIterate) {
  StallWatch watch;
  ASSERT_EQ(watch.Observe(false, 468.93), Step::kInfeasible);
  ASSERT_EQ(watch.Observe(true, 424.46016), Step::kBest);
  int stale = 0, iterations = 0;
  Step last = Step::kBest;
  while (last != Step::kStalled && iterations < 3000) {
    // one period: 12 infeasible iterates restoring, 4 feasible ones at 424.5927-424.5930
    for (int k = 0; k < 16 && last != Step::kStalled; ++k, ++iterations) {
      last = watch.Observe(k >= 12, 424.5927 + 1e-4 * (k - 12));
      if (last == Step::kStale || last == Step::kStalled) ++stale;
    }
  }
  EXPECT_EQ(last, Step::kStalled);
  EXPECT_EQ(stale, StallWatch::kStallIterates);
  EXPECT_LT(iterations, 16 * 7);  // 7 periods at most, not the 3000-iteration cap
  EXPECT_DOUBLE_EQ(watch.best_objective(), 424.46016);
}

TEST(StallWatchTest, GainsBelowTheRelativeThresholdAreStale) {
  StallWatch watch;
  const double f = 500.0;
  ASSERT_EQ(watch.Observe(false, 600.0), Step::kInfeasible);
  ASSERT_EQ(watch.Observe(true, f), Step::kBest);
  // half kStallRelativeGain x max(1, |f|) below the best: not a gain
  const double g = f - 0.5 * StallWatch::kStallRelativeGain * f;
  for (int i = 1; i < StallWatch::kStallIterates; ++i) EXPECT_EQ(watch.Observe(true, g), Step::kStale) << i;
  EXPECT_EQ(watch.Observe(true, g), Step::kStalled);
  EXPECT_DOUBLE_EQ(watch.best_objective(), f);
  // a gain above it is a new best, and restarts the count
  StallWatch other;
  ASSERT_EQ(other.Observe(false, 600.0), Step::kInfeasible);
  ASSERT_EQ(other.Observe(true, f), Step::kBest);
  EXPECT_EQ(other.Observe(true, f - 2.0 * StallWatch::kStallRelativeGain * f), Step::kBest);
  // near zero the threshold is absolute (max(1, |f|)): 5e-10 is not a gain at f = 0.01
  StallWatch small;
  ASSERT_EQ(small.Observe(false, 1.0), Step::kInfeasible);
  ASSERT_EQ(small.Observe(true, 0.01), Step::kBest);
  EXPECT_EQ(small.Observe(true, 0.01 - 5e-10), Step::kStale);
}

TEST(StallWatchTest, NoStallBeforeTheBestGainsOnTheStart) {
  // a warm refit that starts feasible at 654.97 and climbs (collision
  // limit, level 1): stale iterates, never a stall, however many
  StallWatch warm;
  ASSERT_EQ(warm.Observe(true, 654.97), Step::kBest);
  for (int i = 1; i <= 200; ++i) EXPECT_EQ(warm.Observe(true, 654.97 + 0.3 * i), Step::kStale) << i;
  // once it falls below the start, the count runs from the new best
  EXPECT_EQ(warm.Observe(true, 654.0), Step::kBest);
  for (int i = 1; i < StallWatch::kStallIterates; ++i) EXPECT_EQ(warm.Observe(true, 654.1), Step::kStale) << i;
  EXPECT_EQ(warm.Observe(true, 654.1), Step::kStalled);
  // a start below every feasible iterate (as a cold start, whose clamped
  // reference breaks the limits at a lower objective) is never beaten: its
  // feasible iterates that move on never stall (flat ones do:
  // AFlatRunAboveAnInfeasibleStartStalls)
  StallWatch cold;
  ASSERT_EQ(cold.Observe(false, 0.0), Step::kInfeasible);
  ASSERT_EQ(cold.Observe(true, 700.0), Step::kBest);
  for (int i = 1; i <= 500; ++i) EXPECT_EQ(cold.Observe(true, 700.0 + 0.01 * (i % 7 + 1)), Step::kStale) << i;
}

TEST(HandBackBestFeasibleTest, AFailedPassKeepsItsBestUnlessItEndedFeasibleBelowIt) {
  // thesis/all_limits' torque pass: best feasible 654.746, then the
  // restoration phase ended feasible at 669.084: the best is handed back
  EXPECT_TRUE(HandBackBestFeasible(true, true, 669.084, 654.746));
  // a last point that breaks a row is never kept over a feasible best
  EXPECT_TRUE(HandBackBestFeasible(true, false, 600.0, 654.746));
  // a feasible last point below the best is the better answer
  EXPECT_FALSE(HandBackBestFeasible(true, true, 650.0, 654.746));
  // no feasible iterate: nothing to hand back
  EXPECT_FALSE(HandBackBestFeasible(false, false, 600.0, 0.0));
}

TEST(StallWatchTest, AFlatRunAboveAnInfeasibleStartStalls) {
  // a second pass: its start (the first pass's end) breaks newly joined
  // torque rows at 476.59; it comes back feasible at 478.86894 and stays
  StallWatch watch;
  ASSERT_EQ(watch.Observe(false, 476.5873), Step::kInfeasible);
  for (int i = 0; i < 200; ++i) ASSERT_EQ(watch.Observe(false, 480.0 - 0.005 * i), Step::kInfeasible);
  ASSERT_EQ(watch.Observe(true, 478.868938), Step::kBest);
  // noise of a few 1e-7 either side of the best, and infeasible iterates between
  const double noise[] = {-1e-7, 2e-7, -3e-7, 1e-7, 0.0};
  Step last = Step::kBest;
  int feasible = 0;
  for (int i = 0; i < 200 && last != Step::kStalled; ++i) {
    if (i % 4 == 3) {
      EXPECT_EQ(watch.Observe(false, 478.868), Step::kInfeasible);
      continue;
    }
    last = watch.Observe(true, 478.868938 + noise[i % 5]);
    ++feasible;
  }
  EXPECT_EQ(last, Step::kStalled);
  EXPECT_EQ(feasible, StallWatch::kStallIterates);
  EXPECT_DOUBLE_EQ(watch.best_objective(), 478.868938);
}

TEST(StallWatchTest, AMoveAboveTheGainRestartsTheFlatRun) {
  StallWatch watch;
  ASSERT_EQ(watch.Observe(false, 476.59), Step::kInfeasible);
  ASSERT_EQ(watch.Observe(true, 478.87), Step::kBest);
  for (int i = 1; i < StallWatch::kStallIterates; ++i) ASSERT_EQ(watch.Observe(true, 478.87), Step::kStale) << i;
  // one iterate above best + gain: the run of flat ones starts again
  EXPECT_EQ(watch.Observe(true, 478.87 + 1e-3), Step::kStale);
  for (int i = 1; i < StallWatch::kStallIterates; ++i) EXPECT_EQ(watch.Observe(true, 478.87), Step::kStale) << i;
  EXPECT_EQ(watch.Observe(true, 478.87), Step::kStalled);
}

TEST(RestartsAtTheRefitStartTest, OnlyARefitsFirstPassThatBrokeRows) {
  EXPECT_TRUE(RestartsAtTheRefitStart(true, 1, 822));
  EXPECT_TRUE(RestartsAtTheRefitStart(true, 1, 1));
  EXPECT_FALSE(RestartsAtTheRefitStart(true, 1, 0));    // nothing broke: it goes on from its point
  EXPECT_FALSE(RestartsAtTheRefitStart(true, 2, 38));   // a later pass breaks few
  EXPECT_FALSE(RestartsAtTheRefitStart(false, 1, 297)); // a cold fit's start meets no limit
}

TEST(FeasibleRowToleranceTest, ALinearRowMayMissItsTargetByATenthOfTheMargin) {
  // the level-1 refit's iterates stepped 6.5e-6 across the collision target
  EXPECT_GT(FeasibleRowTolerance(false, 0.0, 1e-4), 6.5e-6);
  EXPECT_DOUBLE_EQ(FeasibleRowTolerance(false, 0.0, 1e-4), 1e-5);
  EXPECT_DOUBLE_EQ(FeasibleRowTolerance(false, 1.0, 1e-4), 1e-5);  // a torque or split row in [-1, 1]
  EXPECT_DOUBLE_EQ(FeasibleRowTolerance(false, -1.0, 1e-3), 1e-4);  // scales with the margin
  // a torque row at that tolerance past its target keeps the limit
  const double margin = 1e-4, limit = 64.0, target = limit * (1.0 - margin);
  EXPECT_LT(target * (1.0 + FeasibleRowTolerance(false, 1.0, margin)), limit);
  // 0.1 limit_margin x kCollisionScale short of the target is 0.9 of the
  // way clear of the margin (the target sits limit_margin x kCollisionScale above it)
  const double miss_m = FeasibleRowTolerance(false, 0.0, margin) * kCollisionScale;
  EXPECT_LT(miss_m, margin * kCollisionScale);
  // without a margin, only as far as IPOPT relaxes the bounds
  EXPECT_DOUBLE_EQ(FeasibleRowTolerance(false, 1.0, 0.0), 1e-8 + 1e-10);
}

TEST(FeasibleRowToleranceTest, TheQuadraticInteriorRowOnlyAsFarAsIpoptRelaxesItsBound) {
  // a cold fit's interior velocity row <= 0
  EXPECT_DOUBLE_EQ(FeasibleRowTolerance(true, 0.0, 1e-4), 1e-8 + 1e-10);
  // the margin does not loosen it: a violation v moves the peak by up to
  // sqrt(v)/2 of the target, 5e-5 here, inside the 1e-4 margin
  EXPECT_DOUBLE_EQ(FeasibleRowTolerance(true, 0.0, 0.1), FeasibleRowTolerance(true, 0.0, 1e-4));
  EXPECT_LT(0.5 * std::sqrt(FeasibleRowTolerance(true, 0.0, 1e-4)), 1e-4);
  // where a linear row's tolerance would let it pass by 1.6e-3
  EXPECT_GT(0.5 * std::sqrt(FeasibleRowTolerance(false, 0.0, 1e-4)), 1e-3);
}

}  // namespace
}  // namespace odori::fit_internal
