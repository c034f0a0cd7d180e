// StallWatch: when an IPOPT pass stops at its best feasible iterate. The
// sequences follow the level-2 refit of the salsa lead at every default
// limit (collision off) traced with ODORI_IPOPT_TRACE=2: a run of 14
// feasible iterates that climb before the objective falls again, and a
// cycle with 4 feasible iterates in each 16, none better than the best. The
// first iterate observed is the start (objective 468.93 there).
#include "fit/ipopt_stall.h"

#include <gtest/gtest.h>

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
  // 5e-10 relative below the best: under kStallRelativeGain (1e-9 x max(1, |f|))
  const double g = f - 5e-10 * f;
  for (int i = 1; i < StallWatch::kStallIterates; ++i) EXPECT_EQ(watch.Observe(true, g), Step::kStale) << i;
  EXPECT_EQ(watch.Observe(true, g), Step::kStalled);
  EXPECT_DOUBLE_EQ(watch.best_objective(), f);
  // a gain above it is a new best, and restarts the count
  StallWatch other;
  ASSERT_EQ(other.Observe(false, 600.0), Step::kInfeasible);
  ASSERT_EQ(other.Observe(true, f), Step::kBest);
  EXPECT_EQ(other.Observe(true, f - 1e-8 * f), Step::kBest);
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
  // reference breaks the limits at a lower objective) is never beaten
  StallWatch cold;
  ASSERT_EQ(cold.Observe(false, 0.0), Step::kInfeasible);
  ASSERT_EQ(cold.Observe(true, 700.0), Step::kBest);
  for (int i = 0; i < 500; ++i) EXPECT_EQ(cold.Observe(true, 700.0), Step::kStale);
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

}  // namespace
}  // namespace odori::fit_internal
