// Linear-phase FIR low-pass by the Kaiser window method (Kaiser 1974, as in
// Oppenheim & Schafer, Discrete-Time Signal Processing, sec. 7.5.3), for the
// density detector of thesis ch. 5.4: pass band 6 Hz, stop band 10 Hz at
// 200 Hz, attenuation >= 40 dB.
//
// For a ripple delta = 10^(-A/20) in both bands and transition width
// dw = 2 pi (f_stop - f_pass) / f_s [rad/sample]:
//   beta  = 0.1102 (A - 8.7)                          A > 50
//         = 0.5842 (A - 21)^0.4 + 0.07886 (A - 21)     21 <= A <= 50
//         = 0                                          A < 21
//   order = ceil((A - 7.95) / (2.285 dw)), rounded up to even (odd length:
//           a type I filter whose delay (N-1)/2 is a whole number of samples)
//   h[n]  = w_kaiser[n] * sin(wc (n - M)) / (pi (n - M)), M = order / 2,
//           wc = pi (f_pass + f_stop) / f_s (the band middle).
// The formula's order is an estimate: the design measures its own response on
// a dense grid and raises the order by 2 until both bands meet delta (at most
// kMaxExtraOrder more), so the returned filter meets the spec as measured.
#pragma once

#include <vector>

namespace odori {

struct LowPassSpec {
  double sample_rate_hz = 200.0;  // f_s [Hz]
  double pass_hz = 6.0;           // pass band edge [Hz]
  double stop_hz = 10.0;          // stop band edge [Hz]
  double attenuation_db = 40.0;   // A: stop band >= A dB down, pass ripple delta
};

struct FirFilter {
  std::vector<double> taps;        // h[0..N-1], N odd, symmetric
  double beta = 0.0;               // Kaiser window shape
  int formula_order = 0;           // the order the Kaiser formula predicted
  int order() const { return static_cast<int>(taps.size()) - 1; }
  // constant group delay (N - 1) / 2 [samples]
  int delay_samples() const { return order() / 2; }
};

inline constexpr int kMaxExtraOrder = 40;

// @throws std::invalid_argument naming the field when the spec is not
// 0 < pass_hz < stop_hz < sample_rate_hz / 2 and attenuation_db > 0.
FirFilter DesignKaiserLowPass(const LowPassSpec& spec);

// Kaiser's formulas (above).
double KaiserBeta(double attenuation_db);
int KaiserOrder(double attenuation_db, double transition_rad_per_sample);

// |H(e^{jw})| at frequency f_hz for sample rate fs_hz.
double MagnitudeResponse(const std::vector<double>& taps, double f_hz, double fs_hz);

// Measured worst figures on a dense grid (step 0.01 Hz): pass-band
// deviation max | |H| - 1 | over [0, pass_hz] and the stop-band attenuation
// -20 log10 max |H| over [stop_hz, fs/2] [dB].
struct MeasuredResponse {
  double pass_ripple = 0.0;
  double stop_attenuation_db = 0.0;
};
MeasuredResponse MeasureResponse(const std::vector<double>& taps, const LowPassSpec& spec);

}  // namespace odori
