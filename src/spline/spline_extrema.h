// Exact extrema of a uniform cubic B-spline, span by span (DESIGN.md §4).
//
// On a span the velocity is a parabola in u, so max |q̇| is at an endpoint or
// at the vertex u* = -c2 / (3 c3); the acceleration is a line, so max |q̈| is
// at a knot; the value is a cubic, so its min/max are at the endpoints or at
// the roots of the quadratic derivative. No sampling anywhere: these are the
// figures the certificate and the exact velocity limit rely on.
#pragma once

#include "spline/cubic_spline.h"
#include "spline/span_polynomial.h"

namespace odori {

// Where a peak of |f| is and its signed value. `span` and `u` locate it
// (t = t0 + (span + u) T), so the gradient of the peak with respect to the
// span's control points is the basis derivative at u (spline/basis.h): at an
// interior vertex dq̇/du = 0, hence the envelope theorem applies.
struct Peak {
  double value = 0.0;      // signed f at the peak [rad/s] or [rad/s^2]
  double magnitude = 0.0;  // |value|
  double time_s = 0.0;
  int span = 0;
  double u = 0.0;
};

// Min and max of q over a span or the whole spline, with where they are.
struct ValueRange {
  double min = 0.0, max = 0.0;  // [rad]
  double min_time_s = 0.0, max_time_s = 0.0;
};

// Local time u in [0, 1] where |dq/du| of a span peaks: an end or the
// parabola's interior vertex u* = -c2 / (3 c3); ties keep the earlier.
double VelocityPeakU(const SpanPolynomial& poly);

// Exact max |q̇| on span `span` of joint `joint` (endpoints and the parabola's
// vertex). @pre valid joint and span (std::out_of_range otherwise).
Peak SpanVelocityPeak(const CubicSpline& spline, int joint, int span);
// Exact max |q̈| on a span: at one of its two knots.
Peak SpanAccelerationPeak(const CubicSpline& spline, int joint, int span);
// Exact min/max of q on a span (endpoints and the roots of dq/du).
ValueRange SpanValueRange(const CubicSpline& spline, int joint, int span);

// The same over every span of the spline; ties go to the earliest span.
Peak VelocityPeak(const CubicSpline& spline, int joint);
Peak AccelerationPeak(const CubicSpline& spline, int joint);
ValueRange SplineValueRange(const CubicSpline& spline, int joint);

}  // namespace odori
