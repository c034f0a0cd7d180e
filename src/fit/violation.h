// Violation: one limit the certificate found broken, as a typed value
// (DESIGN.md §4: findings are never strings a later stage parses back).
#pragma once

#include <ostream>
#include <string>

namespace odori {

enum class LimitKind {
  kAngle,         // peak |q - mid| over half the buffered range [rad]
  kVelocity,      // |q̇| [rad/s]
  kAcceleration,  // |q̈| [rad/s^2]
  kTorque,        // |τ| [N m]
  kCollision,     // a pair's min distance below the margin [m]
  kCollisionBetweenSamples,  // a contact between the 200 Hz samples not excluded
};

// The summary.json spelling: "angle", "velocity", "acceleration", "torque",
// "collision", "collision_between_samples".
const char* LimitKindName(LimitKind kind);

struct Violation {
  std::string subject;  // the joint, or the collision pair "RARM_palm|LARM_palm"
  LimitKind kind = LimitKind::kAngle;
  // joint limits: the peak and the limit, ratio = peak / limit (> 1).
  // kCollision: peak = min distance, limit = margin, ratio = margin / distance
  // (+inf at or past contact). kCollisionBetweenSamples: peak = the lower
  // bound between samples (< 0), limit = 0, ratio = +inf.
  double peak = 0.0;
  double limit = 0.0;
  double ratio = 0.0;
  double time_s = 0.0;  // where the peak is

  bool IsCollision() const { return kind == LimitKind::kCollision || kind == LimitKind::kCollisionBetweenSamples; }
  bool operator==(const Violation& other) const;
};

// One line for people: "RARM_JOINT0 velocity 1.23x limit at t=3.405 s",
// "self-collision A|B distance 0.004 m below the margin 0.01 m at t=1.200 s".
std::string ViolationText(const Violation& v);

// ViolationText, for logs and test messages.
std::ostream& operator<<(std::ostream& out, const Violation& v);

}  // namespace odori
