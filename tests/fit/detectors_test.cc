#include "fit/detectors.h"

#include <cmath>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace odori {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kRateHz = 200.0;
constexpr double kPi = 3.14159265358979323846;
constexpr double kKnotPeriod = 0.2;  // [s]

// f(t) = f0 + (f1 - f0) t / D; gap between velocity zero crossings = 1 / (2 f)
constexpr double kChirpStartHz = 0.5, kChirpEndHz = 6.0, kChirpSeconds = 12.0;

JointTrajectory Chirp() {
  JointTrajectory ref;
  ref.joint_names = {"RARM_JOINT0", "RARM_JOINT3"};
  const int n = static_cast<int>(kChirpSeconds * kRateHz) + 1;
  ref.angles.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    const double t = i / kRateHz;
    const double phase = 2 * kPi * (kChirpStartHz * t + (kChirpEndHz - kChirpStartHz) * t * t / (2 * kChirpSeconds));
    ref.angles(i, 0) = -0.5 + 0.4 * std::sin(phase);
    ref.angles(i, 1) = -1.0 + 0.3 * std::sin(2 * kPi * 0.5 * t);  // slow everywhere
  }
  return ref;
}

TEST(DensityDetectorTest, ChirpFastPartFlaggedAtTheRightLevel) {
  const JointTrajectory ref = Chirp();
  DensityOptions options;
  options.knot_period_s = kKnotPeriod;
  const std::vector<JointInterval> intervals = DetectDensity(ref, ref.joint_names, options);
  ASSERT_FALSE(intervals.empty());
  // swings shorter than T = 0.2 s start at f = 2.5 Hz; shorter than T/2 at 5 Hz
  const double t_level1 = (2.5 - kChirpStartHz) / (kChirpEndHz - kChirpStartHz) * kChirpSeconds;  // 4.36 s
  const double t_level2 = (5.0 - kChirpStartHz) / (kChirpEndHz - kChirpStartHz) * kChirpSeconds;  // 9.82 s
  constexpr double kSwingSlack = 0.25;  // one swing of the chirp near the thresholds [s]
  double level1_covered = 0.0, level2_covered = 0.0, level2_start = 1e9;
  for (const JointInterval& interval : intervals) {
    // the slow joint and the slow part of the chirp are left alone
    EXPECT_EQ(interval.joint, "RARM_JOINT0");
    EXPECT_GE(interval.start_s, t_level1 - kSwingSlack);
    if (interval.level == 1) {
      EXPECT_LE(interval.start_s, t_level2 + kSwingSlack);
      level1_covered += std::min(interval.end_s, t_level2) - std::max(interval.start_s, t_level1);
    } else {
      ASSERT_EQ(interval.level, 2);
      level2_start = std::min(level2_start, interval.start_s);
      level2_covered += interval.end_s - std::max(interval.start_s, t_level2);
    }
  }
  // level 2 starts where 5 Hz begins
  EXPECT_NEAR(level2_start, t_level2, kSwingSlack);
  // the fast part is flagged from the threshold to the end
  EXPECT_GT(level1_covered + level2_covered, (kChirpSeconds - t_level1) - 2 * kSwingSlack);
  EXPECT_GT(level2_covered, (kChirpSeconds - t_level2) - 2 * kSwingSlack);
}

TEST(DensityDetectorTest, MaxLevelCapsTheLevel) {
  const JointTrajectory ref = Chirp();
  DensityOptions options;
  options.max_level = 1;
  for (const JointInterval& interval : DetectDensity(ref, {"RARM_JOINT0"}, options)) EXPECT_EQ(interval.level, 1);
}

TEST(DensityDetectorTest, RejectsBadInput) {
  const JointTrajectory ref = Chirp();
  DensityOptions options;
  EXPECT_THAT([&] { DetectDensity(ref, {"LARM_JOINT9"}, options); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("joint LARM_JOINT9 is not in the reference")));
  options.knot_period_s = 0.0;
  EXPECT_THAT([&] { DetectDensity(ref, {"RARM_JOINT0"}, options); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("knot_period_s = 0 must be > 0")));
  options = DensityOptions();
  options.max_level = 0;
  EXPECT_THAT([&] { DetectDensity(ref, {"RARM_JOINT0"}, options); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("max_level = 0 must be >= 1")));
}

TEST(ErrorDetectorTest, FlagsRunsOverThreshold) {
  // the spline is a constant 0.1; the reference adds a 0.05 rad bump on [1.0, 1.2] s
  const CubicSpline spline(0.0, kKnotPeriod, {"RARM_JOINT0", "RARM_JOINT1"}, Eigen::MatrixXd::Constant(13, 2, 0.1));
  JointTrajectory ref;
  ref.joint_names = {"RARM_JOINT1", "RARM_JOINT0"};
  ref.angles = Eigen::MatrixXd::Constant(401, 2, 0.1);
  for (int i = 200; i <= 240; ++i) ref.angles(i, 1) += 0.05;
  for (int i = 300; i <= 302; ++i) ref.angles(i, 1) -= 0.04;
  ref.angles(400, 1) += 0.036;  // last frame
  const std::vector<JointInterval> intervals = DetectErrors(ref, spline, {"RARM_JOINT0", "RARM_JOINT1"}, 0.035);
  ASSERT_EQ(intervals.size(), 3u);
  EXPECT_EQ(intervals[0].joint, "RARM_JOINT0");
  EXPECT_NEAR(intervals[0].start_s, 1.0, 1e-12);
  EXPECT_NEAR(intervals[0].end_s, 1.2, 1e-12);
  EXPECT_NEAR(intervals[1].start_s, 1.5, 1e-12);
  EXPECT_NEAR(intervals[1].end_s, 1.51, 1e-12);
  EXPECT_NEAR(intervals[2].start_s, 2.0, 1e-12);
  EXPECT_NEAR(intervals[2].end_s, 2.0, 1e-12);
  EXPECT_EQ(intervals[0].level, 0);
  // a higher threshold keeps only the larger deviations
  EXPECT_EQ(DetectErrors(ref, spline, {"RARM_JOINT0"}, 0.0399).size(), 2u);
  EXPECT_EQ(DetectErrors(ref, spline, {"RARM_JOINT0"}, 0.045).size(), 1u);
  EXPECT_TRUE(DetectErrors(ref, spline, {"RARM_JOINT1"}, 0.035).empty());
}

TEST(ErrorDetectorTest, RejectsBadInput) {
  const CubicSpline spline(0.0, kKnotPeriod, {"RARM_JOINT0"}, Eigen::MatrixXd::Zero(5, 1));
  JointTrajectory ref;
  ref.joint_names = {"RARM_JOINT0", "RARM_JOINT1"};
  ref.angles = Eigen::MatrixXd::Zero(100, 2);
  EXPECT_THAT([&] { DetectErrors(ref, spline, {"RARM_JOINT1"}, 0.035); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("joint RARM_JOINT1 is not in the spline")));
  EXPECT_THAT([&] { DetectErrors(ref, spline, {"RARM_JOINT0"}, 0.0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("refine.error_threshold_rad = 0 must be > 0")));
}

}  // namespace
}  // namespace odori
