// spline.json, format "odori-spline/1" (DESIGN.md §3), exactly:
//   {"format": "odori-spline/1", "t0_s": 0.0, "knot_period_s": T,
//    "joints": [names], "control_points": {name: [p0, p1, ...]}}
// Span k covers [t0 + kT, t0 + (k+1)T] and uses p_k..p_{k+3} (thesis eq. 3.9).
// Numbers are written as shortest round-trip decimals, so a read gives back
// bit-identical control points.
#pragma once

#include <stdexcept>
#include <string>

#include "base/error.h"
#include "spline/cubic_spline.h"

namespace odori {

inline constexpr char kSplineFormat[] = "odori-spline/1";

// A spline.json that does not follow the format (names the file and field).
class SplineFormatError : public InputError {
 public:
  explicit SplineFormatError(const std::string& message) : InputError("input error", message) {}
};

// The JSON text of `spline` (with a trailing newline).
std::string SplineJson(const CubicSpline& spline);
void WriteSplineJson(const CubicSpline& spline, const std::string& path);

// Parses spline.json text; `origin` names it in messages.
// @throws SplineFormatError on a wrong format tag, a missing field, a joint
// without control points, unequal lengths, fewer than 4 points, non-numbers.
CubicSpline ParseSplineJson(const std::string& text, const std::string& origin);
CubicSpline ReadSplineJson(const std::string& path);

}  // namespace odori
