// Servo: HRP-2's joint position servo as the replay models it, a PD law on
// the model's gains whose motor torque is clamped by a torque-speed envelope,
// so a reference faster than the velocity limit cannot be tracked.
#pragma once

namespace odori {

// Torque-speed envelope of one joint (the same formula is documented in
// models/README.md). With effort limit E [N m], velocity limit v [rad/s] and
// joint speed qd [rad/s]:
//   derate(qd) = 1                          for |qd| <= v
//              = (1.2 v - |qd|) / (0.2 v)   for v < |qd| < 1.2 v
//              = 0                          for |qd| >= 1.2 v
// Motoring quadrant (tau * qd > 0): |tau| <= E * derate(qd).
// Braking quadrant (tau * qd <= 0): |tau| <= E, at any speed.
inline constexpr double kEnvelopeZeroTorqueSpeedFactor = 1.2;  // torque reaches 0 at 1.2 v

struct TorqueRange {
  double lower = 0.0;  // [N m], <= 0
  double upper = 0.0;  // [N m], >= 0
};

// Fraction of the effort available for motoring at joint speed `qd` [rad/s];
// in [0, 1]. @pre velocity_limit > 0.
double MotoringDerate(double qd, double velocity_limit);

// The admissible motor torque interval at joint speed `qd`: for qd > 0 the
// positive side is derated, for qd < 0 the negative side, at qd == 0 both are
// the full effort. @pre effort_limit > 0, velocity_limit > 0.
TorqueRange AvailableTorque(double qd, double effort_limit, double velocity_limit);

// `tau` clamped into `range`.
double ClampTorque(double tau, const TorqueRange& range);

// One joint's servo: the motor torque
//   tau_m = kp (q_ref - q) + kd (qd_ff - qd),  clamped to AvailableTorque(qd)
// where qd_ff is the reference velocity (velocity feed-forward) or 0.
// Angles [rad], speeds [rad/s], gains [N m/rad], [N m s/rad], torque [N m].
struct ServoGains {
  double kp = 0.0;
  double kd = 0.0;
  double effort_limit = 0.0;
  double velocity_limit = 0.0;
};
double ServoTorque(const ServoGains& gains, double q_ref, double qd_ff, double q, double qd);

}  // namespace odori
