#include "sim/servo.h"

#include <algorithm>
#include <cmath>

namespace odori {

double MotoringDerate(double qd, double velocity_limit) {
  // full torque up to the velocity limit, then a linear fall to 0 at 1.2 v
  const double speed = std::abs(qd);
  const double zero_speed = kEnvelopeZeroTorqueSpeedFactor * velocity_limit;
  if (speed <= velocity_limit) return 1.0;
  if (speed >= zero_speed) return 0.0;
  return (zero_speed - speed) / (zero_speed - velocity_limit);
}

TorqueRange AvailableTorque(double qd, double effort_limit, double velocity_limit) {
  // braking is always allowed up to the effort; motoring is derated
  const double motoring = effort_limit * MotoringDerate(qd, velocity_limit);
  TorqueRange range{-effort_limit, effort_limit};
  if (qd > 0.0) range.upper = motoring;
  if (qd < 0.0) range.lower = -motoring;
  return range;
}

double ClampTorque(double tau, const TorqueRange& range) { return std::clamp(tau, range.lower, range.upper); }

double ServoTorque(const ServoGains& gains, double q_ref, double qd_ff, double q, double qd) {
  // PD law on the model's gains, then the torque-speed envelope
  const double tau = gains.kp * (q_ref - q) + gains.kd * (qd_ff - qd);
  return ClampTorque(tau, AvailableTorque(qd, gains.effort_limit, gains.velocity_limit));
}

}  // namespace odori
