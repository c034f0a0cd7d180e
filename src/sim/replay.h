// Replay: the reference played on the simulated HRP-2 with its position
// servos and its own safety rule, stop when a joint's tracking error passes a
// threshold (thesis ch. 1.2; hrpsys SoftErrorLimiter).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "motion/joint_trajectory.h"
#include "robot/robot_model.h"

namespace odori {

// How the 200 Hz reference becomes a command for each physics step. The
// command of a step is the reference at the step's start time t:
//   kLinear: linear interpolation between the samples k and k+1 around t
//            (the servo sees a ramp; velocity feed-forward (q_{k+1}-q_k)*rate);
//   kHold:   zero-order hold of the latest sample q_k (the servo sees steps;
//            velocity feed-forward is the backward difference (q_k-q_{k-1})*rate,
//            0 at the first sample).
enum class CommandInterpolation { kHold, kLinear };

struct ReplayOptions {
  double physics_dt_s = 0.001;  // replay.physics_dt_s [s]; must divide 1/rate_hz
  CommandInterpolation interpolation = CommandInterpolation::kLinear;
  double stop_fraction_of_range = 0.02;  // threshold = fraction * range
  std::optional<double> stop_rad;        // absolute threshold, overrides the fraction
  bool self_collision = true;            // false disables all contacts
  // A contact between two links of the robot stops the replay (reason
  // kStopReasonSelfContact) when true; when false it is only logged.
  bool self_contact_stops = true;
  // The servo's D term acts on the velocity error (qd_ref - qd) when true, on
  // -qd alone (a plain position servo) when false. Without it the D term alone
  // lags a ramp of speed v by kd/kp * v (0.23 s * v at HRP-2's shoulder yaw).
  bool velocity_feedforward = true;
};

struct StopEvent {
  double time_s = 0.0;
  std::string joint;  // empty for a self-contact or a simulator failure
  double error_rad = 0.0;
  double threshold_rad = 0.0;
  // kStopReasonTrackingError, kStopReasonSelfContact (sim/stop_rule.h) or MuJoCo's warning
  std::string reason;
  // a self-contact: the two links (lower body id first) and their deepest
  // touching geoms; empty otherwise ({}: the shorter StopEvent{...} stays warning-free)
  std::string body1{}, body2{};
  std::string geom1{}, geom2{};
};

struct ContactEvent {
  double time_s = 0.0;  // first time the pair touched
  std::string body1, body2;
  std::string geom1, geom2;  // the pair's deepest contact at that time: geom of body1, of body2
};

struct JointReplayStats {
  std::string joint;
  double max_tracking_error_rad = 0.0;
  double threshold_rad = 0.0;
  double error_ratio = 0.0;  // max error / threshold
  double peak_torque = 0.0;  // |actuator torque| max [N m]
  double effort_limit = 0.0;
  double torque_ratio = 0.0;  // peak / effort
  bool monitored = true;      // false: no servo (kp == 0), not part of the stop rule
};

struct ReplayResult {
  bool completed = false;
  std::optional<StopEvent> stop;
  std::vector<JointReplayStats> joints;  // reference's joints, in order
  std::vector<ContactEvent> contacts;    // one per body pair, first touch
  // per control sample up to the stop (rows), one column per joint
  std::vector<std::string> joint_names;
  Eigen::VectorXd time_s;
  Eigen::MatrixXd commanded;  // [rad]
  Eigen::MatrixXd actual;     // [rad]
  Eigen::MatrixXd torque;     // servo motor torque [N m] of the step ending at the
                              // sample (row 0: of the first step)
  double simulated_s = 0.0;   // physics time replayed [s]
  long physics_steps = 0;     // mj_step calls
};

// Replays `commanded` on a private copy of robot.model() with its own mjData.
//
// Servo (sim/servo.h): every joint with kp > 0 gets the motor torque
//   tau_m = kp (q_ref - q) + kd (qd_ff - qd),
// clamped to the torque-speed envelope (full effort up to the velocity limit,
// motoring torque falling linearly to 0 at 1.2x the limit, braking up to the
// effort at any speed). The clamp covers the whole motor torque, D term
// included. The model's joint damping is the servo's D gain: MuJoCo keeps
// integrating it implicitly (stable at 1 ms) and the actuator (turned into a
// torque motor on the copy) is commanded tau_m + damping * qd so that the
// total equals tau_m; qd is the velocity at the start of each step. Joints
// with kp == 0 or no actuator get no torque, move passively and are left out
// of the stop rule (monitored = false; models/hrp2_upper.xml has none: its
// hands have a small servo). Model joints absent from `commanded` are servoed
// to 0 rad and are part of the stop rule.
//
// Initial state: qpos = the first sample (0 for absent joints), qvel = 0,
// mj_forward. Then each control period runs 1/(rate_hz * physics_dt_s)
// physics steps. At each control sample, after stepping to it, the stop rule
// (sim/stop_rule.h) compares the sample with the angles reached; the first
// sample over a threshold ends the replay (completed = false, stop set, the
// sample's row included). A MuJoCo warning (bad qpos/qvel/qacc/ctrl, singular
// inertia, full contact or constraint buffer) or a non-finite state after any
// step ends it as a failure: stop.joint empty, stop.reason names the warning,
// stop.time_s is the start of the failing step (the rows end at the last
// complete control sample).
// Contacts (distance <= 0) between two robot bodies (not the world) are
// reported once per pair, time = the start of the step whose collision
// detection found them: mj_step detects on the state it starts from, so this
// is the time of the touching state (t0 for the initial pose; the final state
// is checked by one mj_forward after the last step). With
// self_contact_stops, the first such contact ends the replay (completed =
// false, stop.reason = kStopReasonSelfContact, stop.body1/body2/geom1/geom2
// and stop.time_s as in its ContactEvent, which is also logged). The rows
// kept are the control samples at or before stop.time_s: the stop lies in
// [t_k, t_k + period) after the last row k. A tracking-error stop at the same
// sample wins over a contact found in the step starting from it.
// Per-joint peak torque is over every physics step; the matrices hold one row
// per control sample replayed.
//
// `commanded` has one column per joint name of the model it drives (others
// held at 0). Deterministic: the same input gives bit-identical output.
// @throws std::invalid_argument naming the field and rule for bad input: no
// samples, rate_hz or physics_dt_s not > 0, physics_dt_s not dividing the
// control period, an unknown or repeated joint name, a non-finite angle, a
// stop threshold not > 0.
ReplayResult Replay(const RobotModel& robot, const JointTrajectory& commanded, const ReplayOptions& options);

}  // namespace odori
