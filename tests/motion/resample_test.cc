#include "motion/resample.h"

#include <gtest/gtest.h>

#include <cmath>

namespace odori {
namespace {

constexpr double kExactTolerance = 1e-12;
constexpr double kTimeTolerance = 1e-9;  // [s]

TEST(ResampleTest, CountCoversTheSourceSpan) {
  EXPECT_EQ(ResampledCount(121, 1.0 / 120, 0.0, 200.0), 201);  // 1 s
  EXPECT_EQ(ResampledCount(31, 1.0 / 30, 0.0, 200.0), 201);
  EXPECT_EQ(ResampledCount(31, 1.0 / 30, 0.05, 200.0), 191);
  EXPECT_EQ(ResampledCount(31, 1.0 / 30, 2.0, 200.0), 0);
  EXPECT_EQ(ResampledCount(1, 1.0 / 30, 0.0, 200.0), 1);
}

TEST(ResampleTest, PassesThroughSourceSamples) {
  // 40 Hz source and 200 Hz output share every 5th sample
  Eigen::MatrixXd samples(9, 2);
  for (int k = 0; k < 9; ++k) samples.row(k) << std::sin(k), k * k;
  const Eigen::MatrixXd out =
      ResampleCatmullRom(samples, 1.0 / 40, 0.0, 200.0, ResampledCount(9, 1.0 / 40, 0.0, 200.0));
  ASSERT_EQ(out.rows(), 41);
  for (int k = 0; k < 9; ++k)
    EXPECT_NEAR((out.row(5 * k) - samples.row(k)).norm(), 0.0, kExactTolerance) << k;
}

TEST(ResampleTest, FeatureAtTStaysAtT) {
  // a peak at source frame 37 of a 30 Hz clip (t = 1.2333 s) and one at frame
  // 53 of a 120 Hz clip (t = 0.44167 s): the 200 Hz peak is the sample nearest t
  for (double rate : {30.0, 120.0}) {
    const int n = 90;
    const int peak_frame = rate == 30.0 ? 37 : 53;
    Eigen::MatrixXd samples = Eigen::MatrixXd::Zero(n, 1);
    for (int k = 0; k < n; ++k) samples(k, 0) = std::exp(-std::pow((k - peak_frame) / 3.0, 2));
    const int m = ResampledCount(n, 1.0 / rate, 0.0, 200.0);
    const Eigen::MatrixXd out = ResampleCatmullRom(samples, 1.0 / rate, 0.0, 200.0, m);
    int best = 0;
    out.col(0).maxCoeff(&best);
    const double t_peak = peak_frame / rate;
    EXPECT_LE(std::abs(best / 200.0 - t_peak), 0.5 / 200.0 + kTimeTolerance) << rate;
  }
}

TEST(ResampleTest, TrimShiftsTimeAndIsC1) {
  // a linear ramp is reproduced exactly (Catmull-Rom reproduces linear data)
  Eigen::MatrixXd ramp(31, 1);
  for (int k = 0; k < 31; ++k) ramp(k, 0) = 2.0 * k / 30.0;  // value = 2 t
  const double trim = 0.05;
  const Eigen::MatrixXd out =
      ResampleCatmullRom(ramp, 1.0 / 30, trim, 200.0, ResampledCount(31, 1.0 / 30, trim, 200.0));
  for (int i = 0; i < out.rows(); ++i) EXPECT_NEAR(out(i, 0), 2.0 * (trim + i / 200.0), 1e-12) << i;
}

TEST(ResampleTest, VelocityIsContinuousAcrossSourceSamples) {
  // one-sided difference quotients at a source sample agree (C1), unlike slerp
  Eigen::MatrixXd samples(6, 1);
  samples << 0, 1, 0, 1, 0, 1;
  const double dt = 0.1;
  const double h = 1e-6;
  const int k = 2;
  auto at = [&](double t) { return ResampleCatmullRom(samples, dt, t, 1.0, 1)(0, 0); };
  const double left = (at(k * dt) - at(k * dt - h)) / h;
  const double right = (at(k * dt + h) - at(k * dt)) / h;
  EXPECT_NEAR(left, right, 1e-3);
}

}  // namespace
}  // namespace odori
