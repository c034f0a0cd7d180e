// builtin:demo, a synthetic 10 s upper-body dance generated in code so the
// default experiment needs no file outside the repository.
//
// Timeline (s): 0-1 rest; 1-3.2 right-hand wave overhead; 3.2-4.4 both hands
// waving; 4.4-6.2 three claps (hands meet in front of the chest); 6.2-7.4
// forearms crossing in front of the chest (right above left, the hands past
// the midline); 7.4-9.0 fast alternating punches; 9.0-10 back to rest. Chest
// and head sway throughout. Key poses are joined by quintic smootherstep
// blends and the waves are sines under smootherstep envelopes, so every joint
// is C2. Every sample stays inside HRP-2's ranges, the start and end pose by
// at least the fit's 5 degree buffer; the waves, claps and punches exceed the
// velocity limits of several arm joints (about 1.3-2x).
#pragma once

#include <Eigen/Core>

#include "motion/joint_trajectory.h"

namespace odori {

inline constexpr double kDemoDurationS = 10.0;

// The demo's angles at time t [s] (clamped to [0, kDemoDurationS]), in
// Hrp2JointNames() order [rad]; `hand_opening_rad` for both JOINT6.
Eigen::VectorXd DemoDancePose(double t, double hand_opening_rad);

// The demo sampled at `rate_hz` from t = trim_start_s to kDemoDurationS, the
// first sample at t0_s = 0, joints in Hrp2JointNames() order.
JointTrajectory DemoDanceTrajectory(double rate_hz, double trim_start_s, double hand_opening_rad);

}  // namespace odori
