// SampleWeights: precomputed basis weights of a uniform cubic B-spline at a
// regular sample grid (the 200 Hz frames), so q, q̇, q̈ at every frame are a
// 4-term dot product with the span's control points (thesis eqs. 3.9-3.11).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "spline/cubic_spline.h"

namespace odori {

struct SampleWeight {
  int span = 0;                          // uses control points span..span+3
  double u = 0.0;                        // local time in [0, 1]
  std::array<double, 4> value{};         // [1]
  std::array<double, 4> velocity{};      // [1/s]   (db/du / T)
  std::array<double, 4> acceleration{};  // [1/s^2] (d2b/du2 / T^2)
};

// Weights at t_n = sample_t0_s + n / rate_hz, n = 0..num_samples-1, for a
// spline of knot grid (t0_s, knot_period_s, num_spans). Times outside the
// spline clamp to its ends (spline/basis.h LocateSpan).
// @pre knot_period_s > 0, num_spans >= 1, rate_hz > 0, num_samples >= 0.
std::vector<SampleWeight> ComputeSampleWeights(double t0_s, double knot_period_s, int num_spans,
                                               double sample_t0_s, double rate_hz, int num_samples);
std::vector<SampleWeight> ComputeSampleWeights(const CubicSpline& spline, double sample_t0_s, double rate_hz,
                                               int num_samples);

enum class Derivative { kValue, kVelocity, kAcceleration };

// num_samples x num_joints matrix of q [rad], q̇ [rad/s] or q̈ [rad/s^2].
// @pre the weights were computed for this spline's knot grid.
Eigen::MatrixXd EvaluateSamples(const CubicSpline& spline, const std::vector<SampleWeight>& weights,
                                Derivative derivative = Derivative::kValue);

}  // namespace odori
