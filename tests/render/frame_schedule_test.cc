#include "render/frame_schedule.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace odori {
namespace {

constexpr double kTimeTolerance = 1e-12;  // [s]

Eigen::VectorXd Samples(int n, double rate_hz) {
  Eigen::VectorXd t(n);
  for (int i = 0; i < n; ++i) t(i) = i / rate_hz;
  return t;
}

TEST(FrameScheduleTest, CompletedRunEndsAtTheLastSample) {
  // 1 s of 200 Hz samples at 30 fps: frames at 0, 1/30, ..., 30/30
  const FrameSchedule s = MakeFrameSchedule(Samples(201, 200.0), std::nullopt, 30.0, -1.0);
  ASSERT_EQ(s.frames.size(), 31u);
  EXPECT_NEAR(s.end_time_s, 1.0, kTimeTolerance);
  for (size_t k = 0; k < s.frames.size(); ++k) {
    const FrameSample& f = s.frames[k];
    EXPECT_NEAR(f.time_s, k / 30.0, kTimeTolerance);
    EXPECT_FALSE(f.after_stop);
    // the interpolated time equals the frame time
    const double t = (1.0 - f.weight) * f.sample / 200.0 + f.weight * f.next / 200.0;
    EXPECT_NEAR(t, f.time_s, kTimeTolerance) << "frame " << k;
  }
  EXPECT_EQ(s.frames.back().sample, 200);
}

TEST(FrameScheduleTest, StopHoldsTheLastPoseForOneSecond) {
  // data up to 0.5 s, stop at 0.5 s: frames until 1.5 s, the last pose held
  const FrameSchedule s = MakeFrameSchedule(Samples(101, 200.0), 0.5, 30.0, -1.0);
  ASSERT_EQ(s.frames.size(), 46u);
  EXPECT_NEAR(s.end_time_s, 0.5 + kHoldAfterStopS, kTimeTolerance);
  int after = 0;
  for (const FrameSample& f : s.frames) {
    EXPECT_EQ(f.after_stop, f.time_s >= 0.5);
    after += f.after_stop ? 1 : 0;
    if (f.time_s >= 0.5) {
      EXPECT_EQ(f.sample, 100);
      EXPECT_EQ(f.next, 100);
    }
  }
  EXPECT_EQ(after, 31);
}

TEST(FrameScheduleTest, PoseFreezesAtTheStopEvenWithLaterSamples) {
  // samples go on to 2 s, the stop is at 0.52 s: later frames show t = 0.52 s
  const FrameSchedule s = MakeFrameSchedule(Samples(401, 200.0), 0.52, 10.0, -1.0);
  ASSERT_EQ(s.frames.size(), 16u);  // 0 .. 1.5 s; 1.52 s is past the end
  for (const FrameSample& f : s.frames) {
    if (!f.after_stop) continue;
    EXPECT_EQ(f.sample, 104);
    EXPECT_NEAR(f.weight, 0.0, 1e-9);
  }
}

TEST(FrameScheduleTest, MaxDurationCutsTheEnd) {
  const FrameSchedule s = MakeFrameSchedule(Samples(2001, 200.0), std::nullopt, 30.0, 0.1);
  ASSERT_EQ(s.frames.size(), 4u);  // 0, 1/30, 2/30, 3/30
  EXPECT_NEAR(s.end_time_s, 0.1, kTimeTolerance);
}

TEST(FrameScheduleTest, StartsAtTheFirstSampleTime) {
  Eigen::VectorXd t = Samples(41, 200.0).array() + 2.0;
  const FrameSchedule s = MakeFrameSchedule(t, std::nullopt, 10.0, -1.0);
  ASSERT_EQ(s.frames.size(), 3u);
  EXPECT_NEAR(s.frames[0].time_s, 2.0, kTimeTolerance);
  EXPECT_NEAR(s.frames[2].time_s, 2.2, kTimeTolerance);
}

TEST(EvenlySpacedFramesTest, IncludesFirstAndLast) {
  EXPECT_THAT(EvenlySpacedFrames(100, 12),
              ::testing::ElementsAre(0, 9, 18, 27, 36, 45, 54, 63, 72, 81, 90, 99));
  EXPECT_THAT(EvenlySpacedFrames(3, 12), ::testing::ElementsAre(0, 1, 2));
  EXPECT_THAT(EvenlySpacedFrames(5, 1), ::testing::ElementsAre(0));
  EXPECT_TRUE(EvenlySpacedFrames(0, 12).empty());
}

}  // namespace
}  // namespace odori
