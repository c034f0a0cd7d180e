// FitOptions: what the fit optimizes and which limits it enforces. Field
// names follow the config keys fit.* (issue #4); an unset optional disables
// that limit.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fit/value_rule.h"

namespace odori {

enum class SolverKind { kAlm, kIpopt, kThesis, kNone };
// The config spelling of a solver: "alm", "ipopt", "thesis", "none".
inline const char* SolverName(SolverKind kind) {
  switch (kind) {
    case SolverKind::kAlm: return "alm";
    case SolverKind::kIpopt: return "ipopt";
    case SolverKind::kThesis: return "thesis";
    case SolverKind::kNone: return "none";
  }
  return "?";
}
enum class VelocityMode { kExact, kThesis };   // exact span peak | begin+middle only
enum class TorqueSamples { kAll, kKnots };     // every 200 Hz sample | span starts

struct LimitOptions {
  // angle: control points bounded to [lower + buffer, upper - buffer]
  std::optional<double> angle_buffer_rad = 0.0873;  // [rad]; nullopt = no angle limit
  // velocity: |q̇| <= scale * model velocity limit
  std::optional<double> velocity_scale = 1.0;
  VelocityMode velocity_mode = VelocityMode::kExact;
  // acceleration: |q̈| <= limit, the same absolute limit for every joint
  std::optional<double> acceleration_limit;  // [rad/s^2]
  // torque: |τ| <= scale * model effort limit, τ = ID(q, q̇, q̈) all joints
  // coupled. 0.9 by default: the PD servo saturates at the effort, and where
  // τ sits at the effort it can only produce τ itself, so M ë = τ - τ_m = 0
  // and the tracking error keeps the rate it had (Bandai dance, chest yaw at
  // 1.0: -0.43 rad/s for 80 ms into the stop; at 0.9 it passes, same RMS).
  std::optional<double> torque_scale = 0.9;
  TorqueSamples torque_samples = TorqueSamples::kAll;
  // servo tracking: HRP-2's PD servo delivers a torque tau only with a
  // tracking error of about tau / kp, so a joint whose kp x stop threshold is
  // below its effort trips the stop at certified torques (the shoulder yaw:
  // 430 N m/rad x 0.064 rad = 27.6 N m < 48.7 N m). Per model joint (robot
  // order), a cap on the torque limit [N m]; empty or +inf = no cap. The
  // pipeline fills it from fit.limits.torque.servo_error_fraction.
  std::vector<double> torque_cap_nm;
  // fit.limits.torque.servo_error_fraction: cap = fraction x kp x the replay's
  // stop threshold, so the servo tracks the torque within that share of its
  // threshold; nullopt = no cap (the thesis's effort-only force limit).
  std::optional<double> servo_error_fraction;
  // self-collision: every pair MuJoCo can collide keeps a signed distance >=
  // margin at every 200 Hz sample [m]; nullopt = no collision limit. 1 cm by
  // default: the replay stops at any contact of two links (issue 13), and
  // the thesis solver, which has no such limit, reports it as not met.
  std::optional<double> collision_margin_m = 0.01;
};
// The largest collision margin: the fit computes distances up to 6 cm and
// screens rows up to 3 cm beyond the margin.
inline constexpr double kMaxCollisionMargin = 0.03;  // [m]

// The limits a joint gets from the experiment's options and the model's
// table, defined here once for every solver and the certificate.

// The buffered angle range [lower + buffer, upper - buffer] of a joint with
// the model range [lower, upper] [rad]; the model range when the limit is off.
struct BufferedAngleRange {
  double lower = 0.0, upper = 0.0;
};
inline BufferedAngleRange BufferedRange(const LimitOptions& limits, double lower, double upper) {
  const double buffer = limits.angle_buffer_rad.value_or(0.0);
  return BufferedAngleRange{lower + buffer, upper - buffer};
}

// The velocity limit imposed on a joint with model limit `model_limit`
// [rad/s]: scale x model limit; the model limit when the limit is off.
inline double VelocityLimit(const LimitOptions& limits, double model_limit) {
  return limits.velocity_scale.value_or(1.0) * model_limit;
}

// The torque limit imposed on model joint `robot_index` with effort limit
// `effort` [N m]: scale x effort, capped by torque_cap_nm. @pre torque_scale set.
inline double TorqueLimit(const LimitOptions& limits, int robot_index, double effort) {
  const double scaled = *limits.torque_scale * effort;
  if (robot_index < 0 || robot_index >= static_cast<int>(limits.torque_cap_nm.size())) return scaled;
  return std::min(scaled, limits.torque_cap_nm[robot_index]);
}

struct HandOptions {
  double weight = 5.0;                                 // w of thesis eq. (5.2)
  std::vector<std::pair<double, double>> intervals_s;  // [start, end] [s]; empty = off
};

// Parameters of the thesis baseline's force search (ch. 5.2).
struct ThesisOptions {
  double del = 1e-3;       // step of p2 per iteration [rad]
  int max_allowable = 20;  // iterations allowed with |F| not decreasing
  int max_iterations = 2000;  // hard cap per joint and period
};

struct FitOptions {
  // fit.solver. ipopt by default: alm was nowhere 3x faster at the same
  // objective in bench/solver_bench (README "Solvers"), issue 14's rule.
  SolverKind solver = SolverKind::kIpopt;
  double knot_period_s = 0.2;        // T [s]
  std::vector<std::string> joints;   // joints optimized; empty = all but the hands
  LimitOptions limits;
  HandOptions hand;
  ThesisOptions thesis;
  int max_outer_iterations = 30;     // augmented Lagrangian outer loop
  double constraint_tolerance = 1e-9;  // relative: peak/limit <= 1 + tol
  // alm aims at (1 - limit_margin) x every velocity, acceleration and torque
  // limit and at the angle bounds moved inside by 0.1 x limit_margin x range,
  // so an iterate within that accuracy already meets the limits themselves.
  double limit_margin = 1e-4;
  int num_threads = 2;

  // Every option against its rule (FitOptionRules) and every torque cap > 0.
  // @throws FitOptionError naming the key, the value and the rule.
  void Validate() const;
};

// An option outside its rule: "fit.limits.velocity.scale = 3 must be in (0, 2]".
class FitOptionError : public std::invalid_argument {
 public:
  FitOptionError(std::string key, const std::string& message) : std::invalid_argument(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }  // the config key, "fit.limits.velocity.scale"

 private:
  std::string key_;
};

// The rule of each numeric option, by its config key: the one rule set that
// the config reader (per key, with the file's line) and FitOptions::Validate
// (FitTrajectory's precondition) both apply.
struct FitOptionRule {
  const char* key;
  ValueRule rule;
  std::optional<double> (*get)(const FitOptions&);  // nullopt: the limit is off
};

inline const std::vector<FitOptionRule>& FitOptionRules() {
  static const std::vector<FitOptionRule> rules = {
      {"fit.knot_period_s", Positive(5.0), [](const FitOptions& o) { return std::optional<double>(o.knot_period_s); }},
      {"fit.limits.angle_buffer_rad", NonNegative(0.5), [](const FitOptions& o) { return o.limits.angle_buffer_rad; }},
      {"fit.limits.velocity.scale", Positive(2.0), [](const FitOptions& o) { return o.limits.velocity_scale; }},
      {"fit.limits.acceleration.limit", Positive(), [](const FitOptions& o) { return o.limits.acceleration_limit; }},
      {"fit.limits.torque.scale", Positive(10.0), [](const FitOptions& o) { return o.limits.torque_scale; }},
      {"fit.limits.torque.servo_error_fraction", Positive(1.0),
       [](const FitOptions& o) { return o.limits.servo_error_fraction; }},
      {"fit.limits.collision.margin_m", NonNegative(kMaxCollisionMargin),
       [](const FitOptions& o) { return o.limits.collision_margin_m; }},
      {"fit.hand.weight", NonNegative(), [](const FitOptions& o) { return std::optional<double>(o.hand.weight); }},
      {"fit.thesis.del", Positive(1.0), [](const FitOptions& o) { return std::optional<double>(o.thesis.del); }},
      {"fit.thesis.max_allowable", IntegerIn(1, 100000),
       [](const FitOptions& o) { return std::optional<double>(o.thesis.max_allowable); }},
      {"fit.thesis.max_iterations", IntegerIn(1, 1000000000),
       [](const FitOptions& o) { return std::optional<double>(o.thesis.max_iterations); }},
      {"fit.max_outer_iterations", IntegerIn(1, 1000000),
       [](const FitOptions& o) { return std::optional<double>(o.max_outer_iterations); }},
      {"fit.constraint_tolerance", NonNegative(0.1),
       [](const FitOptions& o) { return std::optional<double>(o.constraint_tolerance); }},
      {"fit.limit_margin", ValueRule{0.0, 0.1, false, true},
       [](const FitOptions& o) { return std::optional<double>(o.limit_margin); }},
      {"fit.num_threads", IntegerIn(1, 256), [](const FitOptions& o) { return std::optional<double>(o.num_threads); }},
  };
  return rules;
}

// The rule of `key`. @throws std::logic_error for a key without one.
inline const ValueRule& FitOptionRuleOf(const std::string& key) {
  for (const FitOptionRule& r : FitOptionRules())
    if (key == r.key) return r.rule;
  throw std::logic_error("no fit option rule for " + key);
}

inline void FitOptions::Validate() const {
  for (const FitOptionRule& r : FitOptionRules()) {
    const std::optional<double> value = r.get(*this);
    if (value && !(std::isfinite(*value) && r.rule.Contains(*value)))
      throw FitOptionError(r.key, std::string(r.key) + " = " + ShortestText(*value) + " " + r.rule.Text());
  }
  for (std::size_t i = 0; i < limits.torque_cap_nm.size(); ++i)
    if (!(limits.torque_cap_nm[i] > 0.0))  // +inf = no cap
      throw FitOptionError("fit.limits.torque.servo_error_fraction",
                           "fit: torque cap of model joint " + std::to_string(i) + " = " +
                               ShortestText(limits.torque_cap_nm[i]) + " N m must be > 0");
}

}  // namespace odori
