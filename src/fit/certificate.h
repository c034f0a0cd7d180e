// Certificate: every limit checked on the final spline, recomputed from it
// independently of the optimizer (DESIGN.md §4). A limit is met when
// peak / limit <= 1 + kLimitTolerance.
#pragma once

#include <string>
#include <vector>

#include "fit/fit_options.h"
#include "fit/violation.h"
#include "robot/inverse_dynamics.h"
#include "robot/robot_model.h"
#include "spline/cubic_spline.h"

namespace odori {

inline constexpr double kLimitTolerance = 1e-9;
inline constexpr double kCollisionTolerance = 1e-6;  // [m]: met when min distance >= margin - this

struct LimitCheck {
  bool enabled = false;
  double peak = 0.0;    // max |value| over the trajectory (angle: see below)
  double limit = 0.0;   // the limit the experiment imposed (scaled)
  double ratio = 0.0;   // peak / limit; 1.0 = at the limit
  double time_s = 0.0;  // where the peak is
  bool met = true;
};

struct JointCertificate {
  std::string joint;
  // angle: peak = max |q - mid| over all t, limit = half the buffered range,
  // so ratio <= 1 means inside [lower + buffer, upper - buffer].
  LimitCheck angle;
  double angle_margin_rad = 0.0;  // min distance to the model's range; < 0 is outside
  LimitCheck velocity;            // exact span peaks of |q̇|
  LimitCheck acceleration;        // |q̈| at the knots (q̈ is piecewise linear)
  LimitCheck torque;              // |τ| at every 200 Hz sample
};

// One geom pair of the self-collision limit (robot/self_collision.h).
struct PairCheck {
  std::string pair;          // "RARM_palm|LARM_palm"
  std::string body1, body2;  // their bodies
  double min_distance_m = 0.0;  // min signed distance over the 200 Hz samples [m]
  double time_s = 0.0;          // where it is
  // A lower bound on the distance at every time of the spline, not only the
  // samples: d is Lipschitz in t with L = sum_j lever_j max|q̇_j| (the joint
  // speeds' exact peaks on the spans, SelfCollision::levers() the bound on
  // |dd/dq_j|), so on [a, b] d >= (d_a + d_b - L (b - a)) / 2. Each 200 Hz
  // interval where that is < 0 is bisected (the spline evaluated at the
  // midpoint) down to 0.1 ms. >= 0 proves no contact at any t.
  double between_samples_bound_m = 0.0;
  // min_distance_m >= margin - kCollisionTolerance and between_samples_bound_m >= 0
  bool met = true;
};

struct CollisionCheck {
  bool enabled = false;   // fit.limits.collision.margin_m set
  double margin_m = 0.0;  // the margin imposed (0 when off)
  double min_distance_m = 0.0;  // over every pair and sample; the query radius when none came that close
  double time_s = 0.0;
  std::string pair;             // the closest pair, "" when none came within the query radius
  double between_samples_bound_m = 0.0;  // min over pairs
  std::vector<PairCheck> pairs;  // pairs that came within kCertificateQueryRadius, in model pair order
  bool met = true;
};

inline constexpr double kCertificateQueryRadius = 0.10;  // pairs farther apart are not listed [m]

struct Certificate {
  std::vector<JointCertificate> joints;  // every joint of the spline
  CollisionCheck collision;
  bool all_met = true;
  // one per broken limit, in joint order (angle, velocity, acceleration per
  // joint, then torque per joint), then the collision pairs
  std::vector<Violation> violations;
};

// Certifies `spline` against the limits in `limits` and the model's table.
// Every joint of the spline is certified (optimized or not). The checks are
// always the exact ones, whatever limits.velocity_mode / torque_samples say
// (those only choose what the optimizer enforces): velocity at the exact span
// peaks, torque at every sample at `rate_hz` over [t0, end] with robot joints
// missing from the spline held at 0. A disabled limit (nullopt) still reports
// its peak and ratio against the unscaled model limit (acceleration: ratio
// 0, there is no model limit), with enabled = false
// and met = true. Self-collision: every pair MuJoCo can collide, at every
// sample, robot joints missing from the spline held at 0; a disabled limit
// still reports the distances (enabled = false, met = true).
// Joints of the spline missing from the model are an error
// (std::invalid_argument naming the joint).
// With collision = false the self-collision check is skipped (collision
// stays empty, enabled = false): refinement's many span certificates when
// the limit is off. With a `moved_joint`, only the pairs whose distance
// that joint changes are checked: refinement's blend, which compares the
// certificates before and after moving that one joint's control points.
Certificate CertifySpline(const CubicSpline& spline, const RobotModel& robot, InverseDynamics& dynamics,
                          const LimitOptions& limits, double rate_hz = 200.0, bool collision = true,
                          const std::string& moved_joint = "");

}  // namespace odori
