// Velocity zero crossings of a sampled signal: the times of its extrema,
// where the density detector measures swing periods (thesis ch. 5.4).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace odori {

// The velocity is the central difference v[n] = (y[n+1] - y[n-1]) fs / 2
// (one-sided at both ends). A crossing is a sign change between samples n
// and n+1 (exact zeros are skipped: the sign before and after the run of
// zeros decides); its time is the linear interpolation of v between them,
// t0_s + (n + v[n] / (v[n] - v[n+1])) / fs [s]. Increasing times.
// @pre sample_rate_hz > 0.
std::vector<double> VelocityZeroCrossings(const Eigen::VectorXd& y, double sample_rate_hz, double t0_s = 0.0);

// The central-difference velocity itself [unit/s], same length as y.
Eigen::VectorXd CentralDifference(const Eigen::VectorXd& y, double sample_rate_hz);

}  // namespace odori
