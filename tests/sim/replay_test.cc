// Replay on a small inline two-link arm: the stop rule end to end, the
// torque-speed envelope, contacts, interpolation, failures and determinism.
#include "sim/replay.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <stdexcept>

#include "test_models.h"

namespace odori {
namespace {

using testing::ArmSpec;
using testing::CosineMove;
using ::testing::HasSubstr;
using testing::MakeTrajectory;
using testing::TwoLinkArmXml;

constexpr double kRelativeMargin = 1e-9;   // "just" under / over a threshold
constexpr double kTimeTolerance = 1e-12;   // [s]
constexpr double kTorqueTolerance = 1e-9;  // [N m]
const std::vector<std::string> kArmJoints{"SHOULDER", "ELBOW"};

class ReplayTest : public testing::MujocoWarningTest {
 protected:
  static RobotModel Arm(const ArmSpec& spec = ArmSpec()) {
    return RobotModel::FromXmlString(TwoLinkArmXml(spec), "two_link_arm");
  }
  // both joints still at a pose for `seconds`
  static JointTrajectory Still(double shoulder, double elbow, double seconds) {
    return MakeTrajectory(kArmJoints, static_cast<int>(seconds * kControlRateHz) + 1,
                          [&](double, int c) { return c == 0 ? shoulder : elbow; });
  }
  static std::string ErrorOf(const RobotModel& robot, const JointTrajectory& trajectory,
                             const ReplayOptions& options) {
    try {
      Replay(robot, trajectory, options);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  }
};

TEST_F(ReplayTest, RejectsBadInputNamingTheFieldAndRule) {
  const RobotModel robot = Arm();
  const ReplayOptions options;
  JointTrajectory empty = Still(0.0, 0.0, 0.0);
  empty.angles.resize(0, 2);
  EXPECT_THAT(ErrorOf(robot, empty, options), HasSubstr("has no samples"));

  JointTrajectory unknown = Still(0.0, 0.0, 0.1);
  unknown.joint_names[1] = "KNEE";
  EXPECT_THAT(ErrorOf(robot, unknown, options),
              HasSubstr("commanded joint 'KNEE' is not a joint of the model two_link_arm"));

  JointTrajectory repeated = Still(0.0, 0.0, 0.1);
  repeated.joint_names[1] = "SHOULDER";
  EXPECT_THAT(ErrorOf(robot, repeated, options), HasSubstr("commanded joint 'SHOULDER' appears twice"));

  JointTrajectory nan = Still(0.0, 0.0, 0.1);
  nan.angles(3, 1) = std::nan("");
  EXPECT_THAT(ErrorOf(robot, nan, options), HasSubstr("commanded ELBOW at sample 3 is nan"));

  JointTrajectory no_rate = Still(0.0, 0.0, 0.1);
  no_rate.rate_hz = 0.0;
  EXPECT_THAT(ErrorOf(robot, no_rate, options), HasSubstr("rate_hz = 0 must be a finite number > 0"));

  ReplayOptions uneven;
  uneven.physics_dt_s = 0.003;
  EXPECT_THAT(ErrorOf(robot, Still(0.0, 0.0, 0.1), uneven),
              HasSubstr("replay.physics_dt_s = 0.003 must divide the control period 0.005 s"));
  ReplayOptions zero_dt;
  zero_dt.physics_dt_s = 0.0;
  EXPECT_THAT(ErrorOf(robot, Still(0.0, 0.0, 0.1), zero_dt),
              HasSubstr("replay.physics_dt_s = 0 must be a finite number > 0"));
  ReplayOptions zero_threshold;
  zero_threshold.stop_rad = 0.0;
  EXPECT_THAT(ErrorOf(robot, Still(0.0, 0.0, 0.1), zero_threshold),
              HasSubstr("replay.stop_threshold.rad = 0 must be"));
}

TEST_F(ReplayTest, HoldingAPoseCompletesWithOneRowPerSample) {
  const RobotModel robot = Arm();
  const JointTrajectory still = Still(0.3, -0.5, 1.0);
  const ReplayResult result = Replay(robot, still, ReplayOptions());
  EXPECT_TRUE(result.completed);
  EXPECT_FALSE(result.stop.has_value());
  ASSERT_EQ(result.time_s.size(), still.num_samples());
  EXPECT_EQ(result.commanded.rows(), still.num_samples());
  EXPECT_EQ(result.actual.cols(), 2);
  EXPECT_NEAR(result.time_s[still.num_samples() - 1], 1.0, kTimeTolerance);
  EXPECT_NEAR(result.simulated_s, 1.0, kTimeTolerance);
  EXPECT_EQ(result.physics_steps, 1000);
  EXPECT_EQ(result.joint_names, kArmJoints);
  ASSERT_EQ(result.joints.size(), 2u);
  EXPECT_EQ(result.joints[0].joint, "SHOULDER");
  // the first row is the initial state: exactly the first sample
  EXPECT_EQ(result.actual(0, 0), 0.3);
  EXPECT_EQ(result.actual(0, 1), -0.5);
  // gravity sags the arm a little under the servos, far from the threshold
  for (const JointReplayStats& joint : result.joints) {
    EXPECT_GT(joint.max_tracking_error_rad, 0.0) << joint.joint;
    EXPECT_LT(joint.error_ratio, 0.1) << joint.joint;
    EXPECT_DOUBLE_EQ(joint.error_ratio, joint.max_tracking_error_rad / joint.threshold_rad);
  }
  EXPECT_DOUBLE_EQ(result.joints[0].threshold_rad, 0.02 * 4.0);
  EXPECT_TRUE(result.contacts.empty());
}

// Without gravity a resting arm stays exactly at rest, so a step of the
// reference under zero-order hold gives an error equal to the step at the
// sample where it appears.
class ThresholdEndToEndTest : public ReplayTest {
 protected:
  static constexpr int kStepSample = 40;
  static constexpr double kStopRad = 0.01;
  ReplayResult RunStep(double step) {
    ArmSpec spec;
    spec.gravity_z = 0.0;
    const RobotModel robot = Arm(spec);
    const JointTrajectory trajectory = MakeTrajectory(kArmJoints, 100, [&](double t, int c) {
      return c == 0 && t >= kStepSample / kControlRateHz - 1e-9 ? step : 0.0;
    });
    ReplayOptions options;
    options.interpolation = CommandInterpolation::kHold;
    options.stop_rad = kStopRad;
    return Replay(robot, trajectory, options);
  }
};

TEST_F(ThresholdEndToEndTest, AStepJustUnderTheThresholdPasses) {
  const ReplayResult result = RunStep(kStopRad * (1.0 - kRelativeMargin));
  EXPECT_TRUE(result.completed);
  EXPECT_EQ(result.actual(kStepSample, 0), 0.0);
  EXPECT_DOUBLE_EQ(result.joints[0].max_tracking_error_rad, kStopRad * (1.0 - kRelativeMargin));
}

TEST_F(ThresholdEndToEndTest, AStepJustOverTheThresholdStopsAtThatSample) {
  const ReplayResult result = RunStep(kStopRad * (1.0 + kRelativeMargin));
  EXPECT_FALSE(result.completed);
  ASSERT_TRUE(result.stop.has_value());
  EXPECT_EQ(result.stop->joint, "SHOULDER");
  EXPECT_NEAR(result.stop->time_s, kStepSample / kControlRateHz, kTimeTolerance);
  EXPECT_DOUBLE_EQ(result.stop->error_rad, kStopRad * (1.0 + kRelativeMargin));
  EXPECT_DOUBLE_EQ(result.stop->threshold_rad, kStopRad);
  EXPECT_EQ(result.stop->reason, "tracking error");
  // rows up to and including the stop sample
  EXPECT_EQ(result.time_s.size(), kStepSample + 1);
  EXPECT_EQ(result.physics_steps, kStepSample * 5);
}

// elbow: 2 rad rest to rest; the peak speed is pi / duration
JointTrajectory ElbowMove(double peak_speed) {
  const double duration = M_PI * 2.0 / (2.0 * peak_speed);
  return MakeTrajectory(
      kArmJoints, static_cast<int>((duration + 0.5) * kControlRateHz),
      [&](double t, int c) { return c == 0 ? 0.0 : CosineMove(t, -0.1, -2.1, 0.1, duration); });
}

// the folding forearm would reach the chest box: leave it out
ArmSpec NoChest() {
  ArmSpec spec;
  spec.chest = false;
  return spec;
}

TEST_F(ReplayTest, HalfTheVelocityLimitIsTracked) {
  const ArmSpec spec = NoChest();
  const ReplayResult result = Replay(Arm(spec), ElbowMove(0.5 * spec.elbow_velocity), ReplayOptions());
  EXPECT_TRUE(result.completed);
  EXPECT_LT(result.joints[1].error_ratio, 0.2);
  EXPECT_TRUE(result.contacts.empty());
}

TEST_F(ReplayTest, TwiceTheVelocityLimitIsStoppedNamingTheJoint) {
  const ArmSpec spec = NoChest();
  const ReplayResult result = Replay(Arm(spec), ElbowMove(2.0 * spec.elbow_velocity), ReplayOptions());
  EXPECT_FALSE(result.completed);
  ASSERT_TRUE(result.stop.has_value());
  EXPECT_EQ(result.stop->joint, "ELBOW");
  EXPECT_GT(result.stop->error_rad, result.stop->threshold_rad);
  // the envelope held: the servo never exceeded its effort, and the joint
  // never ran far past 1.2x its velocity limit
  EXPECT_LE(result.joints[1].peak_torque, spec.elbow_effort + kTorqueTolerance);
  EXPECT_LE(result.joints[1].torque_ratio, 1.0 + kTorqueTolerance);
  const int rows = static_cast<int>(result.time_s.size());
  for (int r = 1; r < rows; ++r) {
    const double speed = std::abs(result.actual(r, 1) - result.actual(r - 1, 1)) * kControlRateHz;
    EXPECT_LT(speed, 1.25 * spec.elbow_velocity) << "row " << r;
  }
}

// shoulder pitch forward from 0 to -1.2 rad in 3 s: the arm meets the chest
JointTrajectory ForearmIntoChest() {
  return MakeTrajectory(kArmJoints, 801,
                        [](double t, int c) { return c == 0 ? CosineMove(t, 0.0, -1.2, 0.2, 3.0) : 0.0; });
}

TEST_F(ReplayTest, ForearmTouchingTheChestIsASelfContactStop) {
  const RobotModel robot = Arm();
  const ReplayResult result = Replay(robot, ForearmIntoChest(), ReplayOptions());
  EXPECT_FALSE(result.completed);
  ASSERT_TRUE(result.stop.has_value());
  EXPECT_EQ(result.stop->reason, "self-contact");
  EXPECT_EQ(result.stop->body1, "lower");
  EXPECT_EQ(result.stop->body2, "chest");
  EXPECT_EQ(result.stop->geom2, "chest");
  EXPECT_TRUE(result.stop->joint.empty());
  // the stop is the first touch, logged as well
  ASSERT_EQ(result.contacts.size(), 1u);
  EXPECT_EQ(result.contacts[0].time_s, result.stop->time_s);
  EXPECT_GT(result.stop->time_s, 0.2);
  // rows end at the last control sample before the touch: t_k <= stop < t_k + period
  const double last_row = result.time_s[result.time_s.size() - 1];
  EXPECT_LE(last_row, result.stop->time_s + kTimeTolerance);
  EXPECT_LT(result.stop->time_s, last_row + 1.0 / kControlRateHz - kTimeTolerance);
  // the physics ran up to the end of the step that found the contact
  EXPECT_NEAR(result.simulated_s, result.stop->time_s + ReplayOptions().physics_dt_s, kTimeTolerance);
}

TEST_F(ReplayTest, AnInitialPoseInContactStopsAtTheFirstSample) {
  // shoulder pitched -1.2 rad: upper arm and forearm both inside the chest box
  const ReplayResult result = Replay(Arm(), Still(-1.2, 0.0, 0.5), ReplayOptions());
  EXPECT_FALSE(result.completed);
  ASSERT_TRUE(result.stop.has_value());
  EXPECT_EQ(result.stop->reason, "self-contact");
  EXPECT_EQ(result.stop->time_s, 0.0);
  EXPECT_EQ(result.time_s.size(), 1);
  EXPECT_EQ(result.physics_steps, 0);
  // both pairs are logged; the stop names the first in body-id order
  ASSERT_EQ(result.contacts.size(), 2u);
  EXPECT_EQ(result.contacts[0].body1, "upper");
  EXPECT_EQ(result.contacts[1].body1, "lower");
  EXPECT_EQ(result.stop->body1, "upper");
  EXPECT_EQ(result.stop->body2, "chest");
}

TEST_F(ReplayTest, ForearmIntoTheChestIsReportedAndStopsWhenBlocked) {
  // with contacts only logged, the blocked arm trips the tracking-error stop
  const RobotModel robot = Arm();
  const JointTrajectory trajectory = ForearmIntoChest();
  ReplayOptions log_only;
  log_only.self_contact_stops = false;
  const ReplayResult result = Replay(robot, trajectory, log_only);
  ASSERT_FALSE(result.contacts.empty());
  EXPECT_EQ(result.contacts[0].body1, "lower");
  EXPECT_EQ(result.contacts[0].body2, "chest");
  EXPECT_GT(result.contacts[0].time_s, 0.2);
  EXPECT_FALSE(result.completed);
  ASSERT_TRUE(result.stop.has_value());
  EXPECT_EQ(result.stop->joint, "SHOULDER");
  EXPECT_GT(result.stop->time_s, result.contacts[0].time_s);
  // up to the touch it is the same replay as the one the contact stopped
  const ReplayResult stopped = Replay(robot, trajectory, ReplayOptions());
  ASSERT_TRUE(stopped.stop.has_value());
  EXPECT_EQ(stopped.stop->time_s, result.contacts[0].time_s);
  const Eigen::Index rows = stopped.actual.rows();
  ASSERT_GT(result.actual.rows(), rows);
  EXPECT_EQ(stopped.actual, result.actual.topRows(rows));

  // the same motion without self-collision passes through and completes
  ReplayOptions no_collision;
  no_collision.self_collision = false;
  const ReplayResult ghost = Replay(robot, trajectory, no_collision);
  EXPECT_TRUE(ghost.completed);
  EXPECT_TRUE(ghost.contacts.empty());
}

TEST_F(ReplayTest, AJointWithoutServoIsLeftOutOfTheStopRule) {
  // the elbow has kp = 0 (and no damping): it swings freely, far from its
  // command, and the replay still completes
  ArmSpec spec = NoChest();
  spec.elbow_kp = 0.0;
  spec.kd = 0.0;
  const ReplayResult result = Replay(Arm(spec), Still(0.0, -1.0, 1.0), ReplayOptions());
  EXPECT_TRUE(result.completed);
  EXPECT_TRUE(result.joints[0].monitored);
  EXPECT_FALSE(result.joints[1].monitored);
  EXPECT_GT(result.joints[1].error_ratio, 1.0);
  EXPECT_EQ(result.joints[1].peak_torque, 0.0);
}

TEST_F(ReplayTest, AbsentJointsAreHeldAtZeroAndLeftOutOfTheResult) {
  const RobotModel robot = Arm();
  const JointTrajectory shoulder_only =
      MakeTrajectory({"SHOULDER"}, 201, [](double t, int) { return CosineMove(t, 0.0, 0.5, 0.0, 1.0); });
  const ReplayResult result = Replay(robot, shoulder_only, ReplayOptions());
  EXPECT_TRUE(result.completed);
  EXPECT_EQ(result.joint_names, std::vector<std::string>{"SHOULDER"});
  EXPECT_EQ(result.commanded.cols(), 1);
  ASSERT_EQ(result.joints.size(), 1u);
  EXPECT_EQ(result.joints[0].joint, "SHOULDER");
}

// a ramp at 1 rad/s on the shoulder, from rest
constexpr double kRampSpeed = 1.0;  // [rad/s]
JointTrajectory ShoulderRamp() {
  return MakeTrajectory(kArmJoints, 201,
                        [](double t, int c) { return c == 0 ? -0.5 + kRampSpeed * t : 0.0; });
}
// the tracking error at the last sample, after the start transient
double SteadyError(const ReplayResult& result) {
  const int last = static_cast<int>(result.time_s.size()) - 1;
  return std::abs(result.commanded(last, 0) - result.actual(last, 0));
}

TEST_F(ReplayTest, LinearInterpolationTracksARampBetterThanHold) {
  ArmSpec spec = NoChest();  // the ramp starts pitched into the chest box
  spec.gravity_z = 0.0;
  const RobotModel robot = Arm(spec);
  ReplayOptions hold;
  hold.interpolation = CommandInterpolation::kHold;
  const ReplayResult held = Replay(robot, ShoulderRamp(), hold);
  const ReplayResult linear = Replay(robot, ShoulderRamp(), ReplayOptions());
  ASSERT_TRUE(held.completed);
  ASSERT_TRUE(linear.completed);
  // hold lags by about half a control period, the interpolated ramp not at all
  const double hold_lag = 0.5 * kRampSpeed / kControlRateHz;
  EXPECT_NEAR(SteadyError(held), hold_lag, 0.5 * hold_lag);
  EXPECT_LT(SteadyError(linear), 0.05 * hold_lag);
}

TEST_F(ReplayTest, WithoutVelocityFeedForwardTheDampingLagsARamp) {
  // a plain position servo lags a ramp of speed v by about kd / kp * v
  ArmSpec spec = NoChest();  // the ramp starts pitched into the chest box
  spec.gravity_z = 0.0;
  const RobotModel robot = Arm(spec);
  ReplayOptions plain;
  plain.velocity_feedforward = false;
  const ReplayResult lagging = Replay(robot, ShoulderRamp(), plain);
  const ReplayResult tracking = Replay(robot, ShoulderRamp(), ReplayOptions());
  const double expected_lag = spec.kd / spec.shoulder_kp * kRampSpeed;
  EXPECT_NEAR(SteadyError(lagging), expected_lag, 0.02 * expected_lag);
  EXPECT_LT(SteadyError(tracking), 0.01 * expected_lag);
}

TEST_F(ReplayTest, AnUnstableServoEndsAsASimulatorFailure) {
  // a servo far too stiff for its inertia and step diverges
  ArmSpec spec;
  spec.shoulder_kp = 1e9;
  spec.shoulder_effort = 1e15;
  spec.shoulder_velocity = 1e12;
  expect_warnings_ = true;
  const RobotModel robot = Arm(spec);
  const JointTrajectory trajectory =
      MakeTrajectory(kArmJoints, 200, [](double t, int c) { return c == 0 && t > 0.02 ? 0.001 : 0.0; });
  ReplayOptions options;
  options.stop_rad = 1e6;  // only the simulator failure can end it
  const ReplayResult result = Replay(robot, trajectory, options);
  EXPECT_FALSE(result.completed);
  ASSERT_TRUE(result.stop.has_value());
  EXPECT_EQ(result.stop->joint, "");
  EXPECT_THAT(result.stop->reason, HasSubstr("MuJoCo warning"));
  EXPECT_LT(result.stop->time_s, 0.1);
}

// slow swing of both joints; reference derivatives known in closed form
constexpr double kSwingOmega = 2.0;  // [rad/s]
double Swing(double t, int c, int derivative) {
  const double amplitude = c == 0 ? 0.4 : 0.3;
  const double center = c == 0 ? 0.2 : -0.9;
  const double w = kSwingOmega * (c == 0 ? 1.0 : 1.5);
  switch (derivative) {
    case 0:
      return center + amplitude * std::sin(w * t);
    case 1:
      return amplitude * w * std::cos(w * t);
    default:
      return -amplitude * w * w * std::sin(w * t);
  }
}

TEST_F(ReplayTest, MotorTorqueAgreesWithInverseDynamicsOfTheReference) {
  // with the D term on the velocity error, the motor torque of a tracked
  // motion is the rigid-body torque M q'' + c + g (armature included, the
  // servo damping not): mj_inverse on a copy without joint damping
  const RobotModel robot = Arm(NoChest());
  const JointTrajectory swing =
      MakeTrajectory(kArmJoints, 601, [](double t, int c) { return Swing(t, c, 0); });
  const ReplayResult result = Replay(robot, swing, ReplayOptions());
  ASSERT_TRUE(result.completed);

  std::unique_ptr<mjModel, void (*)(mjModel*)> m(mj_copyModel(nullptr, robot.model()), mj_deleteModel);
  for (int i = 0; i < m->nv; ++i) m->dof_damping[i] = 0.0;
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m.get()), mj_deleteData);
  constexpr double kSettleS = 0.5;             // start transient: the swing starts at speed
  constexpr double kAgreementFraction = 0.01;  // of the effort limit
  const double effort[2] = {ArmSpec().shoulder_effort, ArmSpec().elbow_effort};
  int compared = 0;
  for (int r = 0; r < result.time_s.size(); ++r) {
    const double t = result.time_s[r];
    if (t < kSettleS) continue;
    for (int c = 0; c < 2; ++c) {
      d->qpos[c] = Swing(t, c, 0);
      d->qvel[c] = Swing(t, c, 1);
      d->qacc[c] = Swing(t, c, 2);
    }
    mj_inverse(m.get(), d.get());
    for (int c = 0; c < 2; ++c)
      EXPECT_NEAR(result.torque(r, c), d->qfrc_inverse[c], kAgreementFraction * effort[c])
          << kArmJoints[c] << " at t = " << t;
    ++compared;
  }
  EXPECT_GT(compared, 100);
}

TEST_F(ReplayTest, AHalvedPhysicsStepChangesTheTrackingLittle) {
  // the replay converges in physics_dt_s: 1 ms and 0.5 ms agree closely
  const RobotModel robot = Arm(NoChest());
  const JointTrajectory swing =
      MakeTrajectory(kArmJoints, 401, [](double t, int c) { return Swing(t, c, 0); });
  ReplayOptions fine;
  fine.physics_dt_s = 0.0005;
  const ReplayResult coarse_result = Replay(robot, swing, ReplayOptions());
  const ReplayResult fine_result = Replay(robot, swing, fine);
  ASSERT_TRUE(coarse_result.completed);
  ASSERT_TRUE(fine_result.completed);
  EXPECT_EQ(fine_result.physics_steps, 2 * coarse_result.physics_steps);
  constexpr double kAngleAgreement = 2e-4;  // [rad]
  EXPECT_LT((coarse_result.actual - fine_result.actual).cwiseAbs().maxCoeff(), kAngleAgreement);
}

TEST_F(ReplayTest, SameInputGivesBitIdenticalOutput) {
  const RobotModel robot = Arm();
  const JointTrajectory dance = MakeTrajectory(kArmJoints, 601, [](double t, int c) {
    return c == 0 ? -0.6 * std::sin(2.0 * t) : -0.8 + 0.7 * std::sin(3.0 * t + 0.4);
  });
  const ReplayResult a = Replay(robot, dance, ReplayOptions());
  const ReplayResult b = Replay(robot, dance, ReplayOptions());
  ASSERT_EQ(a.actual.size(), b.actual.size());
  ASSERT_GT(a.actual.size(), 0);
  auto same = [](const auto& x, const auto& y) {
    return std::memcmp(x.data(), y.data(), sizeof(double) * x.size()) == 0;
  };
  EXPECT_TRUE(same(a.time_s, b.time_s));
  EXPECT_TRUE(same(a.commanded, b.commanded));
  EXPECT_TRUE(same(a.actual, b.actual));
  EXPECT_TRUE(same(a.torque, b.torque));
  EXPECT_EQ(a.completed, b.completed);
}

}  // namespace
}  // namespace odori
