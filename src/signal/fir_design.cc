#include "signal/fir_design.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace odori {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGridStepHz = 0.01;

// zeroth-order modified Bessel function of the first kind, power series
double BesselI0(double x) {
  double sum = 1.0, term = 1.0;
  const double half = 0.5 * x;
  for (int k = 1; k < 500; ++k) {
    term *= (half / k) * (half / k);
    sum += term;
    if (term < 1e-17 * sum) break;
  }
  return sum;
}

std::vector<double> KaiserSinc(int order, double beta, double wc) {
  std::vector<double> h(order + 1);
  const double m = 0.5 * order;
  const double i0_beta = BesselI0(beta);
  for (int n = 0; n <= order; ++n) {
    // ideal low-pass impulse response sin(wc (n - M)) / (pi (n - M))
    const double x = n - m;
    const double ideal = x == 0.0 ? wc / kPi : std::sin(wc * x) / (kPi * x);
    // Kaiser window I0(beta sqrt(1 - (x/M)^2)) / I0(beta)
    const double r = x / m;
    const double window = BesselI0(beta * std::sqrt(std::max(0.0, 1.0 - r * r))) / i0_beta;
    h[n] = ideal * window;
  }
  return h;
}

}  // namespace

double KaiserBeta(double a) {
  if (a > 50.0) return 0.1102 * (a - 8.7);
  if (a >= 21.0) return 0.5842 * std::pow(a - 21.0, 0.4) + 0.07886 * (a - 21.0);
  return 0.0;
}

int KaiserOrder(double a, double dw) {
  int order = static_cast<int>(std::ceil((a - 7.95) / (2.285 * dw)));
  order = std::max(order, 2);
  if (order % 2 != 0) ++order;  // even order: odd length, integer delay
  return order;
}

double MagnitudeResponse(const std::vector<double>& taps, double f_hz, double fs_hz) {
  const double w = 2.0 * kPi * f_hz / fs_hz;
  double re = 0.0, im = 0.0;
  for (std::size_t n = 0; n < taps.size(); ++n) {
    re += taps[n] * std::cos(w * n);
    im -= taps[n] * std::sin(w * n);
  }
  return std::hypot(re, im);
}

MeasuredResponse MeasureResponse(const std::vector<double>& taps, const LowPassSpec& spec) {
  MeasuredResponse measured;
  double stop_max = 0.0;
  const int n_pass = static_cast<int>(std::floor(spec.pass_hz / kGridStepHz));
  for (int i = 0; i <= n_pass; ++i) {
    const double f = std::min(i * kGridStepHz, spec.pass_hz);
    measured.pass_ripple = std::max(measured.pass_ripple, std::abs(MagnitudeResponse(taps, f, spec.sample_rate_hz) - 1.0));
  }
  measured.pass_ripple =
      std::max(measured.pass_ripple, std::abs(MagnitudeResponse(taps, spec.pass_hz, spec.sample_rate_hz) - 1.0));
  const double nyquist = 0.5 * spec.sample_rate_hz;
  const int n_stop = static_cast<int>(std::ceil((nyquist - spec.stop_hz) / kGridStepHz));
  for (int i = 0; i <= n_stop; ++i) {
    const double f = std::min(spec.stop_hz + i * kGridStepHz, nyquist);
    stop_max = std::max(stop_max, MagnitudeResponse(taps, f, spec.sample_rate_hz));
  }
  measured.stop_attenuation_db = -20.0 * std::log10(std::max(stop_max, 1e-300));
  return measured;
}

FirFilter DesignKaiserLowPass(const LowPassSpec& spec) {
  // the spec must describe a low-pass below Nyquist
  auto fail = [](const std::string& what) { throw std::invalid_argument("DesignKaiserLowPass: " + what); };
  std::ostringstream msg;
  if (!(spec.sample_rate_hz > 0.0)) {
    msg << "sample_rate_hz = " << spec.sample_rate_hz << " must be > 0";
    fail(msg.str());
  }
  if (!(spec.pass_hz > 0.0 && spec.pass_hz < spec.stop_hz)) {
    msg << "pass_hz = " << spec.pass_hz << " must be in (0, stop_hz = " << spec.stop_hz << ")";
    fail(msg.str());
  }
  if (!(spec.stop_hz < 0.5 * spec.sample_rate_hz)) {
    msg << "stop_hz = " << spec.stop_hz << " must be below the Nyquist frequency " << 0.5 * spec.sample_rate_hz;
    fail(msg.str());
  }
  if (!(spec.attenuation_db > 0.0)) {
    msg << "attenuation_db = " << spec.attenuation_db << " must be > 0";
    fail(msg.str());
  }
  // Kaiser's formulas for beta and the order
  const double dw = 2.0 * kPi * (spec.stop_hz - spec.pass_hz) / spec.sample_rate_hz;
  const double wc = kPi * (spec.pass_hz + spec.stop_hz) / spec.sample_rate_hz;
  const double delta = std::pow(10.0, -spec.attenuation_db / 20.0);
  FirFilter filter;
  filter.beta = KaiserBeta(spec.attenuation_db);
  filter.formula_order = KaiserOrder(spec.attenuation_db, dw);
  // raise the order until the measured response meets the spec
  for (int order = filter.formula_order; order <= filter.formula_order + kMaxExtraOrder; order += 2) {
    filter.taps = KaiserSinc(order, filter.beta, wc);
    const MeasuredResponse measured = MeasureResponse(filter.taps, spec);
    if (measured.stop_attenuation_db >= spec.attenuation_db && measured.pass_ripple <= delta) return filter;
  }
  msg << "no Kaiser design of order <= " << filter.formula_order + kMaxExtraOrder << " meets " << spec.attenuation_db
      << " dB with pass " << spec.pass_hz << " Hz, stop " << spec.stop_hz << " Hz";
  throw std::runtime_error("DesignKaiserLowPass: " + msg.str());
}

}  // namespace odori
