#include "signal/fir_design.h"

#include <cmath>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace odori {
namespace {

using ::testing::HasSubstr;

constexpr double kSpecAttenuationDb = 40.0;
constexpr double kTolerance = 1e-12;
constexpr double kPi = 3.14159265358979323846;

TEST(FirDesignTest, KaiserFormulas) {
  // beta for A = 40 dB: 0.5842 * 19^0.4 + 0.07886 * 19
  EXPECT_NEAR(KaiserBeta(40.0), 0.5842 * std::pow(19.0, 0.4) + 0.07886 * 19.0, kTolerance);
  EXPECT_NEAR(KaiserBeta(60.0), 0.1102 * (60.0 - 8.7), kTolerance);
  EXPECT_EQ(KaiserBeta(20.0), 0.0);
  // 6 -> 10 Hz at 200 Hz: dw = 0.1257 rad, (40 - 7.95) / (2.285 dw) = 111.6 -> 112
  EXPECT_EQ(KaiserOrder(40.0, 2.0 * kPi * 4.0 / 200.0), 112);
}

TEST(FirDesignTest, DefaultSpecIsMetAsMeasured) {
  const LowPassSpec spec;  // 6 Hz pass, 10 Hz stop, 200 Hz, 40 dB
  const FirFilter filter = DesignKaiserLowPass(spec);
  // odd length, symmetric: linear phase with integer delay
  ASSERT_EQ(filter.taps.size() % 2, 1u);
  for (std::size_t n = 0; n < filter.taps.size(); ++n) {
    EXPECT_EQ(filter.taps[n], filter.taps[filter.taps.size() - 1 - n]);
  }
  EXPECT_EQ(filter.delay_samples(), filter.order() / 2);
  EXPECT_GE(filter.order(), filter.formula_order);
  // measured on the frequency response: >= 40 dB from 10 Hz, ripple <= 1%
  const MeasuredResponse measured = MeasureResponse(filter.taps, spec);
  EXPECT_GE(measured.stop_attenuation_db, kSpecAttenuationDb);
  EXPECT_LE(measured.pass_ripple, std::pow(10.0, -kSpecAttenuationDb / 20.0));
  // independent spot checks of |H|
  EXPECT_NEAR(MagnitudeResponse(filter.taps, 0.0, 200.0), 1.0, 0.01);
  EXPECT_NEAR(MagnitudeResponse(filter.taps, 6.0, 200.0), 1.0, 0.01);
  for (double f = 10.0; f <= 100.0; f += 0.37) {
    EXPECT_LE(20.0 * std::log10(MagnitudeResponse(filter.taps, f, 200.0)), -kSpecAttenuationDb) << f << " Hz";
  }
  // half amplitude near the band middle, 8 Hz
  EXPECT_NEAR(MagnitudeResponse(filter.taps, 8.0, 200.0), 0.5, 0.05);
  std::cout << "order " << filter.order() << " (formula " << filter.formula_order << "), beta " << filter.beta
            << ", ripple " << measured.pass_ripple << ", stop " << measured.stop_attenuation_db << " dB\n";
}

// thesis eq. (5.24): the delay -d arg H / dw is the constant (N-1)/2, since
// H(e^{jw}) e^{jwM} is real for symmetric taps
TEST(FirDesignTest, GroupDelayIsConstant) {
  const FirFilter filter = DesignKaiserLowPass(LowPassSpec());
  const double m = filter.delay_samples();
  for (double f = 0.0; f <= 100.0; f += 0.5) {
    const double w = 2.0 * kPi * f / 200.0;
    double re = 0.0, im = 0.0;
    for (std::size_t n = 0; n < filter.taps.size(); ++n) {
      re += filter.taps[n] * std::cos(w * (n - m));
      im -= filter.taps[n] * std::sin(w * (n - m));
    }
    EXPECT_NEAR(im, 0.0, kTolerance) << f << " Hz";
  }
}

TEST(FirDesignTest, RejectsBadSpecs) {
  LowPassSpec spec;
  spec.pass_hz = 12.0;
  EXPECT_THAT([&] { DesignKaiserLowPass(spec); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                                     HasSubstr("pass_hz = 12 must be in (0, stop_hz = 10)")));
  spec = LowPassSpec();
  spec.stop_hz = 120.0;
  EXPECT_THAT([&] { DesignKaiserLowPass(spec); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                                     HasSubstr("stop_hz = 120 must be below the Nyquist frequency 100")));
  spec = LowPassSpec();
  spec.sample_rate_hz = 0.0;
  EXPECT_THAT([&] { DesignKaiserLowPass(spec); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("sample_rate_hz = 0 must be > 0")));
  spec = LowPassSpec();
  spec.attenuation_db = -3.0;
  EXPECT_THAT([&] { DesignKaiserLowPass(spec); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("attenuation_db = -3 must be > 0")));
}

}  // namespace
}  // namespace odori
