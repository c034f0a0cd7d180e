#include "fit/violation.h"

#include <cstdio>

namespace odori {

const char* LimitKindName(LimitKind kind) {
  switch (kind) {
    case LimitKind::kAngle: return "angle";
    case LimitKind::kVelocity: return "velocity";
    case LimitKind::kAcceleration: return "acceleration";
    case LimitKind::kTorque: return "torque";
    case LimitKind::kCollision: return "collision";
    case LimitKind::kCollisionBetweenSamples: return "collision_between_samples";
  }
  return "?";
}

bool Violation::operator==(const Violation& other) const {
  return subject == other.subject && kind == other.kind && peak == other.peak && limit == other.limit &&
         ratio == other.ratio && time_s == other.time_s;
}

std::string ViolationText(const Violation& v) {
  char buf[256];
  switch (v.kind) {
    case LimitKind::kCollision:
      std::snprintf(buf, sizeof(buf), "self-collision %s distance %.6g m below the margin %.6g m at t=%.3f s",
                    v.subject.c_str(), v.peak, v.limit, v.time_s);
      break;
    case LimitKind::kCollisionBetweenSamples:
      std::snprintf(buf, sizeof(buf), "self-collision %s: contact between samples not excluded (bound %.6g m)",
                    v.subject.c_str(), v.peak);
      break;
    default:
      std::snprintf(buf, sizeof(buf), "%s %s %.9gx limit at t=%.3f s", v.subject.c_str(), LimitKindName(v.kind),
                    v.ratio, v.time_s);
  }
  return buf;
}

std::ostream& operator<<(std::ostream& out, const Violation& v) { return out << ViolationText(v); }

}  // namespace odori
