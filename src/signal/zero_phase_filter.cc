#include "signal/zero_phase_filter.h"

namespace odori {
namespace {

// x at any integer index, extended by repeated odd reflection about the ends
double Extended(const Eigen::VectorXd& x, long i) {
  const long last = static_cast<long>(x.size()) - 1;
  double offset = 0.0, sign = 1.0;
  // each reflection maps i to its mirror and x to 2 x_end - x
  while (i < 0 || i > last) {
    if (i < 0) {
      offset += sign * 2.0 * x(0);
      sign = -sign;
      i = -i;
    } else {
      offset += sign * 2.0 * x(last);
      sign = -sign;
      i = 2 * last - i;
    }
  }
  return offset + sign * x(i);
}

}  // namespace

Eigen::VectorXd FilterZeroPhase(const FirFilter& filter, const Eigen::VectorXd& x) {
  const long length = static_cast<long>(x.size());
  if (length <= 1) return x;
  const long taps = static_cast<long>(filter.taps.size());
  const long delay = filter.delay_samples();
  Eigen::VectorXd y(length);
  for (long n = 0; n < length; ++n) {
    // the taps centred on n: the group delay (N-1)/2 compensated
    double sum = 0.0;
    for (long k = 0; k < taps; ++k) {
      const long i = n + delay - k;
      sum += filter.taps[k] * (i >= 0 && i < length ? x(i) : Extended(x, i));
    }
    y(n) = sum;
  }
  return y;
}

}  // namespace odori
