// Subdivide: exact refinement of a uniform cubic B-spline to half its knot
// period with the mask h = 1/8{1, 4, 6, 4, 1} (thesis eqs. 5.26-5.29).
//
// With m control points p_0..p_{m-1} (span k on [t0 + kT, t0 + (k+1)T] uses
// p_k..p_{k+3}), control point p_i's basis covers [t0 + (i-3)T, t0 + (i+1)T].
// Two-scale relation N(x) = sum_j h_j N(2x - j) gives the refined points
//   hp_l = sum_i h_{l+3-2i} p_i,  l = 0 .. 2m-4   (thesis eq. 5.27, shifted
//                                                  by the 3 dropped bases of 5.29)
// i.e. hp_{2a-2} = (p_{a-1} + p_a) / 2 and hp_{2a-1} = (p_{a-1} + 6 p_a + p_{a+1}) / 8.
// The result has 2m - 3 control points (eq. 5.29: 2 cp - 1 with cp = m - 1),
// period T/2, the same t0 and end time, and is the same curve. Its first (last)
// three control points are equal iff the original's were.
#pragma once

#include "spline/cubic_spline.h"

namespace odori {

CubicSpline Subdivide(const CubicSpline& spline);

// Refined control points that depend on original control point i:
// [first, last] (inclusive, clamped to the refined range). hp_l depends on
// p_i iff 2i - 3 <= l <= 2i + 1.
struct IndexRange {
  int first = 0;
  int last = -1;
};
IndexRange SubdividedDependents(int original_index, int num_original_control_points);

}  // namespace odori
