#include "spline/spline_extrema.h"

#include <cmath>

#include "spline/span_polynomial.h"

namespace odori {
namespace {

Peak MakePeak(const CubicSpline& spline, int span, double u, double value) {
  Peak peak;
  peak.value = value;
  peak.magnitude = std::abs(value);
  peak.span = span;
  peak.u = u;
  peak.time_s = spline.t0_s() + (span + u) * spline.knot_period_s();
  return peak;
}

// keeps the larger |value|; ties keep the earlier candidate
void Consider(const Peak& candidate, Peak* best) {
  if (candidate.magnitude > best->magnitude) *best = candidate;
}

void ConsiderValue(const CubicSpline& spline, int span, double u, double q, bool first, ValueRange* range) {
  const double t = spline.t0_s() + (span + u) * spline.knot_period_s();
  if (first || q < range->min) {
    range->min = q;
    range->min_time_s = t;
  }
  if (first || q > range->max) {
    range->max = q;
    range->max_time_s = t;
  }
}

}  // namespace

double VelocityPeakU(const SpanPolynomial& poly) {
  // endpoints: thesis eq. (3.16) at u = 0, and its mirror at u = 1
  double best = std::abs(poly.DerivativeU(1.0)) > std::abs(poly.DerivativeU(0.0)) ? 1.0 : 0.0;
  // the parabola's vertex, where d2q/du2 = 2 c2 + 6 c3 u = 0
  if (poly.c3 != 0.0) {
    const double u_star = -poly.c2 / (3.0 * poly.c3);
    if (u_star > 0.0 && u_star < 1.0 && std::abs(poly.DerivativeU(u_star)) > std::abs(poly.DerivativeU(best)))
      best = u_star;
  }
  return best;
}

Peak SpanVelocityPeak(const CubicSpline& spline, int joint, int span) {
  const SpanPolynomial poly = SpanCoefficients(spline, joint, span);
  const double u = VelocityPeakU(poly);
  return MakePeak(spline, span, u, poly.DerivativeU(u) / spline.knot_period_s());
}

Peak SpanAccelerationPeak(const CubicSpline& spline, int joint, int span) {
  const SpanPolynomial poly = SpanCoefficients(spline, joint, span);
  const double inv_t2 = 1.0 / (spline.knot_period_s() * spline.knot_period_s());
  // q̈ is linear in u: the knots, thesis eq. (3.17) at u = 0
  Peak best = MakePeak(spline, span, 0.0, poly.SecondDerivativeU(0.0) * inv_t2);
  Consider(MakePeak(spline, span, 1.0, poly.SecondDerivativeU(1.0) * inv_t2), &best);
  return best;
}

ValueRange SpanValueRange(const CubicSpline& spline, int joint, int span) {
  const SpanPolynomial poly = SpanCoefficients(spline, joint, span);
  ValueRange range;
  // the endpoints
  ConsiderValue(spline, span, 0.0, poly.Value(0.0), true, &range);
  ConsiderValue(spline, span, 1.0, poly.Value(1.0), false, &range);
  // interior roots of dq/du = c1 + 2 c2 u + 3 c3 u^2
  const double a = 3.0 * poly.c3, b = 2.0 * poly.c2, c = poly.c1;
  double roots[2];
  int num_roots = 0;
  if (a == 0.0) {
    if (b != 0.0) roots[num_roots++] = -c / b;
  } else {
    const double disc = b * b - 4.0 * a * c;
    if (disc >= 0.0) {
      // numerically stable pair: q = -(b + sign(b) sqrt(disc)) / 2
      const double sq = std::sqrt(disc);
      const double q = -0.5 * (b + (b >= 0.0 ? sq : -sq));
      if (q != 0.0) {
        roots[num_roots++] = q / a;
        roots[num_roots++] = c / q;
      } else {
        roots[num_roots++] = 0.0;  // b = 0 and c = 0: double root at u = 0
      }
    }
  }
  for (int r = 0; r < num_roots; ++r) {
    if (roots[r] > 0.0 && roots[r] < 1.0) ConsiderValue(spline, span, roots[r], poly.Value(roots[r]), false, &range);
  }
  return range;
}

Peak VelocityPeak(const CubicSpline& spline, int joint) {
  Peak best = SpanVelocityPeak(spline, joint, 0);
  for (int k = 1; k < spline.num_spans(); ++k) Consider(SpanVelocityPeak(spline, joint, k), &best);
  return best;
}

Peak AccelerationPeak(const CubicSpline& spline, int joint) {
  Peak best = SpanAccelerationPeak(spline, joint, 0);
  for (int k = 1; k < spline.num_spans(); ++k) Consider(SpanAccelerationPeak(spline, joint, k), &best);
  return best;
}

ValueRange SplineValueRange(const CubicSpline& spline, int joint) {
  ValueRange total = SpanValueRange(spline, joint, 0);
  for (int k = 1; k < spline.num_spans(); ++k) {
    const ValueRange r = SpanValueRange(spline, joint, k);
    if (r.min < total.min) {
      total.min = r.min;
      total.min_time_s = r.min_time_s;
    }
    if (r.max > total.max) {
      total.max = r.max;
      total.max_time_s = r.max_time_s;
    }
  }
  return total;
}

}  // namespace odori
