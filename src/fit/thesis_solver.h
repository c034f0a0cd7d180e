// The thesis baseline (solver `thesis`): the per-period projection of
// thesis ch. 5.2, applied as written after an unconstrained fit, so every
// improvement of the exact solver is measured against the original method.
//
// Period k (span k, control points p0..p3 = p_k..p_{k+3}, period T) is
// processed forward, k = 0 .. num_spans - 1, and only its p2 = p_{k+2} moves:
//  1. torque (if limits.torque_scale): the iterative per-joint force search
//     of eqs. (5.20)-(5.22) with `del` and `maxAllowable`: F_i is the inverse
//     dynamics at the period begin, q = (p0 + 4 p1 + p2)/6, q̇ = (p2 - p0)/2T,
//     q̈ = (p2 - 2 p1 + p0)/T^2 for every joint of the spline (robot joints not
//     in the spline at 0); while F_i is outside +-torque_scale * effort, p2 of
//     joint i alone moves by `del` in the direction sign(K) (K = 2 M_ii / T,
//     M including armature: the thesis's 2 M_ii/T + 2 Ia/T; its Coriolis part
//     is omitted, only the sign of K is used). The search gives up after
//     `max_allowable` iterations in which |F| did not decrease (counted over
//     the search, as in the thesis) or after `max_iterations`.
//  2. velocity and/or acceleration: the p2 voting of ch. 5.2 on the begin and
//     middle velocity (eqs. 5.6, 5.7) and the begin acceleration (eq. 5.16):
//     velocity alone, acceleration alone, or the velocity+acceleration
//     composition with its priority order, exactly as the thesis lists them.
//     Velocity limit = velocity_scale * model limit, whatever velocity_mode
//     says (this method only knows begin and middle: the peak may reach 1.25x).
//  3. angle: p2 clamped to [lower + buffer, upper - buffer] (the thesis's
//     bound constraint), when limits.angle_buffer_rad is set.
// Ends: the first and last three control points stay tied (thesis 5.1).
// Period 0 may only move p_2 of the start block; after the pass the start
// block is re-tied to p_0 (never moved: the fitted start pose) and the end
// block to p_{m-3} (the last value a period's projection chose), documented
// here because re-tying changes the last spans: the certificate is the judge.
#pragma once

#include <vector>

#include "fit/fit_options.h"
#include "robot/inverse_dynamics.h"
#include "robot/robot_model.h"
#include "spline/cubic_spline.h"

namespace odori {

// What the projection did, for the log.
struct ThesisReport {
  int periods = 0;                   // periods processed
  int force_searches = 0;            // (period, joint) pairs whose begin force was out of limits
  int force_iterations = 0;          // p2 steps of `del` summed
  int force_gave_up = 0;             // searches stopped by max_allowable or max_iterations
  int velocity_adjustments = 0;      // p2 changed by the velocity (or composition) voting
  int acceleration_adjustments = 0;  // p2 changed by the acceleration-only rule
  int angle_clamps = 0;              // p2 clamped into the buffered range
};

// Projects the columns `joints` of `spline` period by period (above).
// @pre spline->num_control_points() >= 6; every joint of the spline is in
// `robot`, and dynamics.num_joints() == robot.num_joints() (robot order).
// @throws std::invalid_argument naming the joint or index that breaks it.
void ApplyThesisLimits(CubicSpline* spline, const std::vector<int>& joints, const RobotModel& robot,
                       InverseDynamics& dynamics, const LimitOptions& limits, const ThesisOptions& thesis,
                       ThesisReport* report = nullptr);

}  // namespace odori
