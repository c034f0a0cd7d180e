#include "motion/demo_dance.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "motion/bvh.h"
#include "motion/retarget.h"

namespace odori {
namespace {

constexpr int kNumJoints = 18;
constexpr int kRight = 4, kLeft = 11;  // first arm column in Hrp2JointNames()

// Right-arm angles JOINT0..5 of a key pose; the left arm mirrors it.
struct ArmKey {
  double pitch, roll, yaw, elbow, wrist_yaw, wrist_pitch;
};

// Left arm mirrored from right-arm values: roll and yaws change sign.
ArmKey Mirror(const ArmKey& a) { return {a.pitch, -a.roll, -a.yaw, a.elbow, -a.wrist_yaw, a.wrist_pitch}; }

struct Key {
  double time_s;
  ArmKey right;
  ArmKey left;
};

// quintic smootherstep: C2, zero slope and curvature at both ends
double SmootherStep(double x) {
  const double s = std::clamp(x, 0.0, 1.0);
  return s * s * s * (s * (6.0 * s - 15.0) + 10.0);
}

// 1 inside [begin + ramp, end - ramp], 0 outside [begin, end], C2 between.
double Envelope(double t, double begin, double end, double ramp) {
  return SmootherStep((t - begin) / ramp) * SmootherStep((end - t) / ramp);
}

void SetArm(const ArmKey& a, int first, Eigen::VectorXd* q) {
  (*q)[first + 0] = a.pitch;
  (*q)[first + 1] = a.roll;
  (*q)[first + 2] = a.yaw;
  (*q)[first + 3] = a.elbow;
  (*q)[first + 4] = a.wrist_yaw;
  (*q)[first + 5] = a.wrist_pitch;
}

// right-arm key poses (HRP-2 conventions: pitch < 0 raises the arm forward,
// right roll < 0 abducts, elbow < 0 flexes, yaw > 0 turns the forearm inward)
constexpr ArmKey kRest = {0.10, -0.20, 0.00, -0.35, 0.0, 0.0};
constexpr ArmKey kWaveUp = {-2.30, -0.45, 0.40, -1.30, 0.0, -0.3};
// clap and cross poses placed by a grid search on the arm's forward
// kinematics: open wrists at y = -+0.115 m, shut at -+0.048 m with the hands
// pointing forward; crossed: right wrist at (0.30, -0.02, 0.20) m with the
// hand past the midline, the left forearm 0.15 m lower
constexpr ArmKey kClapOpen = {-1.20, -0.10, 1.25, -1.035, 0.425, 0.875};
constexpr ArmKey kClapShut = {-1.20, 0.00, 1.35, -1.255, 0.40, 1.20};
constexpr ArmKey kCrossHigh = {-1.55, 0.05, 1.475, -1.365, -0.20, 0.375};
constexpr ArmKey kCrossLow = {-0.90, 0.05, 1.275, -1.31, 0.275, 0.20};
constexpr ArmKey kPunchOut = {-1.45, -0.10, 0.00, -0.45, 0.0, 0.0};
constexpr ArmKey kPunchIn = {-0.70, -0.25, 0.20, -1.45, 0.0, 0.0};

const std::vector<Key>& Keys() {
  static const std::vector<Key> kKeys = {
      {0.0, kRest, Mirror(kRest)},
      {1.0, kRest, Mirror(kRest)},
      {1.8, kWaveUp, Mirror(kRest)},  // right hand up, waving until 4.5
      {3.0, kWaveUp, Mirror(kRest)},
      {3.8, kWaveUp, Mirror(kWaveUp)},  // both hands up, waving until 4.5
      {4.5, kWaveUp, Mirror(kWaveUp)},
      {5.1, kClapOpen, Mirror(kClapOpen)},  // three claps, shut at 5.2, 5.6, 6.0
      {6.2, kClapOpen, Mirror(kClapOpen)},
      {6.7, kCrossHigh, Mirror(kCrossLow)},  // forearms crossed 6.7 - 7.2
      {7.2, kCrossHigh, Mirror(kCrossLow)},
      {7.6, kPunchIn, Mirror(kPunchIn)},  // alternating punches 7.6 - 9.0
      {8.0, kPunchOut, Mirror(kPunchIn)},
      {8.4, kPunchIn, Mirror(kPunchOut)},
      {8.8, kPunchOut, Mirror(kPunchIn)},
      {9.2, kPunchIn, Mirror(kPunchIn)},
      {9.8, kRest, Mirror(kRest)},
      {kDemoDurationS, kRest, Mirror(kRest)},
  };
  return kKeys;
}

}  // namespace

Eigen::VectorXd DemoDancePose(double t, double hand_opening_rad) {
  t = std::clamp(t, 0.0, kDemoDurationS);
  const std::vector<Key>& keys = Keys();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kNumJoints);

  // key poses joined by smootherstep blends
  size_t k = 0;
  while (k + 2 < keys.size() && t >= keys[k + 1].time_s) ++k;
  const Key& a = keys[k];
  const Key& b = keys[k + 1];
  const double s = SmootherStep((t - a.time_s) / (b.time_s - a.time_s));
  Eigen::VectorXd qa = Eigen::VectorXd::Zero(kNumJoints), qb = Eigen::VectorXd::Zero(kNumJoints);
  SetArm(a.right, kRight, &qa);
  SetArm(a.left, kLeft, &qa);
  SetArm(b.right, kRight, &qb);
  SetArm(b.left, kLeft, &qb);
  q = qa + s * (qb - qa);

  // waves: forearm yaw and elbow swing under envelopes [rad], 2 Hz
  const double two_pi = 2.0 * M_PI;
  const double wave_right = Envelope(t, 1.8, 4.5, 0.3);
  const double wave_left = Envelope(t, 3.8, 4.5, 0.25);
  const double phase = two_pi * 2.0 * (t - 1.8);
  q[kRight + 2] += 0.45 * wave_right * std::sin(phase);
  q[kRight + 3] += 0.25 * wave_right * std::sin(phase + 0.5 * M_PI) * 0.999;
  q[kLeft + 2] -= 0.45 * wave_left * std::sin(phase + M_PI);
  q[kLeft + 3] += 0.25 * wave_left * std::sin(phase + 1.5 * M_PI) * 0.999;

  // claps: three closings from the open toward the shut pose, 2.5 Hz
  const double clap = Envelope(t, 5.0, 6.2, 0.15);
  const double closing = 0.5 * (1.0 - std::cos(two_pi * 2.5 * (t - 5.0)));  // 0 open, 1 shut
  Eigen::VectorXd open = Eigen::VectorXd::Zero(kNumJoints), shut = Eigen::VectorXd::Zero(kNumJoints);
  SetArm(kClapOpen, kRight, &open);
  SetArm(Mirror(kClapOpen), kLeft, &open);
  SetArm(kClapShut, kRight, &shut);
  SetArm(Mirror(kClapShut), kLeft, &shut);
  q += clap * closing * (shut - open);

  // chest and head sway
  const double sway = Envelope(t, 0.5, 9.7, 0.8);
  q[0] = 0.25 * sway * std::sin(two_pi * 0.25 * (t - 0.5));
  q[1] = 0.10 + 0.06 * sway * std::sin(two_pi * 0.5 * (t - 0.5));
  q[2] = -0.30 * sway * std::sin(two_pi * 0.25 * (t - 0.5));
  q[3] = 0.10 + 0.08 * sway * std::sin(two_pi * 0.5 * (t - 0.5) + 1.0);
  q[kRight + 6] = hand_opening_rad;
  q[kLeft + 6] = hand_opening_rad;
  return q;
}

JointTrajectory DemoDanceTrajectory(double rate_hz, double trim_start_s, double hand_opening_rad) {
  JointTrajectory trajectory;
  trajectory.t0_s = 0.0;
  trajectory.rate_hz = rate_hz;
  trajectory.joint_names = Hrp2JointNames();
  const int n = static_cast<int>(std::floor((kDemoDurationS - trim_start_s) * rate_hz + 1e-9)) + 1;
  trajectory.angles.resize(n, kNumJoints);
  for (int k = 0; k < n; ++k)
    trajectory.angles.row(k) = DemoDancePose(trim_start_s + k / rate_hz, hand_opening_rad).transpose();
  return trajectory;
}

RetargetResult MakeDemoDance(const RobotModel& robot, const RetargetOptions& options) {
  // the trim must leave kMinMotionSamples of the 10 s dance
  const bool rate_ok = options.rate_hz > 0.0 && options.rate_hz <= 1000.0;
  const double latest_trim = rate_ok ? kDemoDurationS - (kMinMotionSamples - 1) / options.rate_hz : 0.0;
  if (!rate_ok || !(options.trim_start_s >= 0.0) || !(options.trim_start_s <= latest_trim + 1e-9)) {
    throw MotionInputError("builtin:demo: motion.trim_start_s = " + std::to_string(options.trim_start_s) +
                           " must be in [0, " + std::to_string(latest_trim) + "] s, to leave " +
                           std::to_string(kMinMotionSamples) + " samples of the 10 s dance, and rate_hz = " +
                           std::to_string(options.rate_hz) + " in (0, 1000]");
  }
  RequireRetargetModel(robot);
  RetargetResult result;
  result.dialect = "builtin:demo";
  result.source_rate_hz = options.rate_hz;
  result.trajectory =
      ReorderJoints(DemoDanceTrajectory(options.rate_hz, options.trim_start_s, options.hand_opening_rad),
                    robot.JointNames());
  result.source_frames = result.trajectory.num_samples();
  // hand targets: the demo's own wrists (robot forward kinematics)
  const int n = result.trajectory.num_samples();
  result.hands.right.resize(n, 3);
  result.hands.left.resize(n, 3);
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd q = result.trajectory.angles.row(k).transpose();
    result.hands.right.row(k) = robot.HandPosition(Side::kRight, q).transpose();
    result.hands.left.row(k) = robot.HandPosition(Side::kLeft, q).transpose();
  }
  result.excess = MeasureExcess(result.trajectory, robot.joints());
  return result;
}

}  // namespace odori
