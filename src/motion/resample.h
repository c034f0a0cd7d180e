// Resampling of joint-angle (or position) series from the clip's rate to the
// robot's 200 Hz.
//
// Scheme: uniform Catmull-Rom interpolation (cubic Hermite with central
// difference tangents, m_k = (p_{k+1} - p_{k-1}) / 2, one-sided at the two
// ends) of each column after inverse kinematics and unwrapping. It is C1 (the
// velocity is continuous, unlike slerp of rotations), local (a sample moves
// the curve only within two frames of it) and interpolating: the output
// passes exactly through every source sample at its own time, so a feature at
// time t in the source stays at t in the output.
#pragma once

#include <Eigen/Core>

namespace odori {

// Number of output samples t_n = t_start + n / rate_hz that fall inside the
// source span [0, (num_source - 1) * source_dt] (1e-9 s tolerance); 0 when
// t_start lies beyond it.
int ResampledCount(int num_source, double source_dt, double t_start, double rate_hz);

// Evaluates the Catmull-Rom curve through `samples` (rows at times k *
// source_dt) at t_n = t_start + n / rate_hz, n = 0 .. num_out - 1; times
// outside the span are clamped to its ends.
// @pre samples.rows() >= 1, source_dt > 0, rate_hz > 0.
Eigen::MatrixXd ResampleCatmullRom(const Eigen::MatrixXd& samples, double source_dt, double t_start,
                                   double rate_hz, int num_out);

}  // namespace odori
