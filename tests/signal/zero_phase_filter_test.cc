#include "signal/zero_phase_filter.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "signal/zero_crossings.h"

namespace odori {
namespace {

constexpr double kRateHz = 200.0;
constexpr double kPi = 3.14159265358979323846;
constexpr double kOneSample = 1.0 / kRateHz;  // [s]

Eigen::VectorXd Sine(double f_hz, double seconds, double phase = 0.0) {
  const int n = static_cast<int>(seconds * kRateHz) + 1;
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x(i) = std::sin(2 * kPi * f_hz * i / kRateHz + phase);
  return x;
}

// The check: a filtered 2 Hz sine's velocity crosses zero where the
// sine's does (cos(4 pi t) = 0: t = 0.125 + 0.25 k), within one sample.
TEST(ZeroPhaseFilterTest, TwoHertzSineCrossingsStayPut) {
  const FirFilter filter = DesignKaiserLowPass(LowPassSpec());
  const Eigen::VectorXd x = Sine(2.0, 5.0);
  const Eigen::VectorXd y = FilterZeroPhase(filter, x);
  const std::vector<double> crossings = VelocityZeroCrossings(y, kRateHz);
  ASSERT_EQ(crossings.size(), 20u);  // 0.125, 0.375, ..., 4.875
  for (std::size_t k = 0; k < crossings.size(); ++k) {
    EXPECT_NEAR(crossings[k], 0.125 + 0.25 * k, kOneSample) << "crossing " << k;
  }
  // away from the edges the 2 Hz sine passes unchanged (pass band, zero phase)
  for (int n = filter.order(); n < x.size() - filter.order(); ++n) EXPECT_NEAR(y(n), x(n), 0.01);
}

TEST(ZeroPhaseFilterTest, RemovesStopBandNoise) {
  const FirFilter filter = DesignKaiserLowPass(LowPassSpec());
  const Eigen::VectorXd slow = Sine(1.0, 4.0);
  const Eigen::VectorXd fast = 0.2 * Sine(25.0, 4.0, 0.3);
  const Eigen::VectorXd y = FilterZeroPhase(filter, slow + fast);
  // 25 Hz is >= 40 dB down: residual <= 0.2 * 0.01 plus pass ripple of the slow part
  for (int n = filter.order(); n < y.size() - filter.order(); ++n) EXPECT_NEAR(y(n), slow(n), 0.2 * 0.01 + 0.01);
  // the noisy signal has many velocity crossings, the filtered one only the 1 Hz extrema
  EXPECT_GT(VelocityZeroCrossings(slow + fast, kRateHz).size(), 100u);
  EXPECT_EQ(VelocityZeroCrossings(y, kRateHz).size(), 8u);
}

TEST(ZeroPhaseFilterTest, EdgesKeepLevelAndSlope) {
  // a ramp passes unchanged everywhere, edges included (odd reflection)
  const FirFilter filter = DesignKaiserLowPass(LowPassSpec());
  Eigen::VectorXd ramp(300);
  for (int i = 0; i < 300; ++i) ramp(i) = 0.3 + 0.01 * i;
  const Eigen::VectorXd y = FilterZeroPhase(filter, ramp);
  // DC gain of the taps is within the pass ripple of 1
  double dc = 0.0;
  for (double h : filter.taps) dc += h;
  for (int i = 0; i < 300; ++i) EXPECT_NEAR(y(i), ramp(i), std::abs(dc - 1.0) * 3.3 + 1e-12);
  // a signal shorter than the filter still works (repeated reflection)
  const Eigen::VectorXd short_ramp = ramp.head(20);
  const Eigen::VectorXd ys = FilterZeroPhase(filter, short_ramp);
  ASSERT_EQ(ys.size(), 20);
  for (int i = 0; i < 20; ++i) EXPECT_NEAR(ys(i), short_ramp(i), std::abs(dc - 1.0) * 3.3 + 1e-12);
  EXPECT_EQ(FilterZeroPhase(filter, Eigen::VectorXd()).size(), 0);
}

}  // namespace
}  // namespace odori
