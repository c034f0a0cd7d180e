// SpanPolynomial: one span of a uniform cubic B-spline as a power series in
// the local time u in [0, 1] (expanding thesis eq. 3.9):
//   q(u) = c0 + c1 u + c2 u^2 + c3 u^3
//   c0 = (p0 + 4 p1 + p2) / 6     c1 = (p2 - p0) / 2
//   c2 = (p0 - 2 p1 + p2) / 2     c3 = (-p0 + 3 p1 - 3 p2 + p3) / 6
// where p0..p3 are the span's control points p_k..p_{k+3}. Derivatives are
// with respect to u; divide by T (T^2) for time derivatives.
#pragma once

#include "spline/cubic_spline.h"

namespace odori {

struct SpanPolynomial {
  double c0 = 0.0, c1 = 0.0, c2 = 0.0, c3 = 0.0;

  double Value(double u) const { return c0 + u * (c1 + u * (c2 + u * c3)); }
  double DerivativeU(double u) const { return c1 + u * (2.0 * c2 + u * 3.0 * c3); }
  double SecondDerivativeU(double u) const { return 2.0 * c2 + 6.0 * c3 * u; }
};

// Coefficients of the span whose control points are p0..p3.
SpanPolynomial SpanCoefficients(double p0, double p1, double p2, double p3);

// Coefficients of span `span` of joint `joint`.
// @pre 0 <= joint < num_joints(), 0 <= span < num_spans() (checked: throws
// std::out_of_range naming the index).
SpanPolynomial SpanCoefficients(const CubicSpline& spline, int joint, int span);

}  // namespace odori
