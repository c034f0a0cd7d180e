// Zero-phase filtering with a linear-phase FIR (thesis ch. 5.4, eq. 5.24):
// the filter's constant group delay (N-1)/2 samples is compensated by
// centring the taps on each output sample,
//   y[n] = sum_k h[k] x[n + (N-1)/2 - k],
// so features (extrema, zero crossings) stay where they are in the input.
//
// Edges: the input is extended by odd (point) reflection about its end
// samples, x[-i] = 2 x[0] - x[i] and x[L-1+i] = 2 x[L-1] - x[L-1-i] (repeated
// when the filter is longer than the signal), which keeps the local level and
// slope at the ends and invents no extremum there.
#pragma once

#include <Eigen/Core>

#include "signal/fir_design.h"

namespace odori {

// Same length as x. An empty x returns empty; a one-sample x is returned as is.
Eigen::VectorXd FilterZeroPhase(const FirFilter& filter, const Eigen::VectorXd& x);

}  // namespace odori
