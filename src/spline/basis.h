// Uniform cubic B-spline basis (thesis eqs. 3.9-3.11) and span lookup.
//
// With local time u in [0, 1] on span k, q = sum_i b[i] p_{k+i} (eq. 3.9);
// dq/du = sum_i db[i] p_{k+i} (eq. 3.10), d2q/du2 = sum_i ddb[i] p_{k+i}
// (eq. 3.11). Time derivatives divide by T and T^2: q̇ = dq/du / T,
// q̈ = d2q/du2 / T^2. Everything here is header-only and allocation-free so
// the fit can precompute the weights of every 200 Hz sample.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace odori {

// The four basis weights of one span, and their first and second derivatives
// with respect to u (not t: divide by T, T^2 for [1/s], [1/s^2]).
struct BasisWeights {
  std::array<double, 4> b{};    // value, thesis eq. (3.9); sums to 1
  std::array<double, 4> db{};   // d/du, thesis eq. (3.10); sums to 0
  std::array<double, 4> ddb{};  // d2/du2, thesis eq. (3.11); sums to 0
};

// Basis weights at local time u. Any u is accepted (the cubic polynomials are
// evaluated as they are); the spline only uses u in [0, 1].
inline BasisWeights CubicBasis(double u) {
  const double u2 = u * u;
  const double u3 = u2 * u;
  const double v = 1.0 - u;
  BasisWeights w;
  // thesis eq. (3.9)
  w.b = {v * v * v / 6.0, (3.0 * u3 - 6.0 * u2 + 4.0) / 6.0, (-3.0 * u3 + 3.0 * u2 + 3.0 * u + 1.0) / 6.0,
         u3 / 6.0};
  // thesis eq. (3.10)
  w.db = {-0.5 * v * v, 0.5 * (3.0 * u2 - 4.0 * u), 0.5 * (-3.0 * u2 + 2.0 * u + 1.0), 0.5 * u2};
  // thesis eq. (3.11)
  w.ddb = {v, 3.0 * u - 2.0, 1.0 - 3.0 * u, u};
  return w;
}

// Where time t falls: span k (uses control points p_k..p_{k+3}) and local
// time u in [0, 1].
struct SpanLocation {
  int span = 0;
  double u = 0.0;
};

// Span k covers [t0 + kT, t0 + (k+1)T]. A time on an interior knot belongs to
// the span that starts there (u = 0); the end time belongs to the last span
// (u = 1). Times outside [t0, t0 + num_spans T] clamp to the nearest end
// (span 0 with u = 0, or the last span with u = 1).
// @pre knot_period_s > 0, num_spans >= 1.
inline SpanLocation LocateSpan(double t0_s, double knot_period_s, int num_spans, double t_s) {
  const double s = (t_s - t0_s) / knot_period_s;
  SpanLocation loc;
  if (!(s > 0.0)) {  // also catches NaN
    loc.span = 0;
    loc.u = 0.0;
    return loc;
  }
  if (s >= static_cast<double>(num_spans)) {
    loc.span = num_spans - 1;
    loc.u = 1.0;
    return loc;
  }
  const double k = std::floor(s);
  loc.span = std::min(static_cast<int>(k), num_spans - 1);
  loc.u = std::clamp(s - static_cast<double>(loc.span), 0.0, 1.0);
  return loc;
}

}  // namespace odori
