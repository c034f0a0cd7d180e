// Solver `none` (the negative control): the raw reference as the cubic
// B-spline that interpolates every sample exactly, knot period = 1 / rate.
#pragma once

#include "motion/joint_trajectory.h"
#include "spline/cubic_spline.h"

namespace odori {

// Knot n of the result is sample n: (p_n + 4 p_{n+1} + p_{n+2}) / 6 = θ(n)
// (thesis eq. 3.9 at u = 0), with the end conditions p_0 = p_2 and
// p_{m-1} = p_{m-3} (zero velocity at both ends). m = num_samples + 2.
// @pre reference.num_samples() >= 2 (std::invalid_argument otherwise).
CubicSpline InterpolateSamples(const JointTrajectory& reference);

}  // namespace odori
