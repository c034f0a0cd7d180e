#include "sim/servo.h"

#include <gtest/gtest.h>

namespace odori {
namespace {

constexpr double kTolerance = 1e-12;
constexpr double kEffort = 100.0;       // [N m]
constexpr double kVelocityLimit = 2.0;  // [rad/s]

TEST(MotoringDerateTest, FullUpToTheLimitThenLinearToZeroAt1point2) {
  EXPECT_DOUBLE_EQ(MotoringDerate(0.0, kVelocityLimit), 1.0);
  EXPECT_DOUBLE_EQ(MotoringDerate(kVelocityLimit, kVelocityLimit), 1.0);
  EXPECT_NEAR(MotoringDerate(1.1 * kVelocityLimit, kVelocityLimit), 0.5, kTolerance);
  EXPECT_NEAR(MotoringDerate(1.15 * kVelocityLimit, kVelocityLimit), 0.25, kTolerance);
  EXPECT_DOUBLE_EQ(MotoringDerate(1.2 * kVelocityLimit, kVelocityLimit), 0.0);
  EXPECT_DOUBLE_EQ(MotoringDerate(5.0 * kVelocityLimit, kVelocityLimit), 0.0);
}

TEST(MotoringDerateTest, SymmetricInTheSpeedSign) {
  for (double qd : {0.3, 2.05, 2.2, 2.39, 3.0})
    EXPECT_DOUBLE_EQ(MotoringDerate(-qd, kVelocityLimit), MotoringDerate(qd, kVelocityLimit)) << qd;
}

TEST(AvailableTorqueTest, AtRestBothSidesHaveTheFullEffort) {
  const TorqueRange range = AvailableTorque(0.0, kEffort, kVelocityLimit);
  EXPECT_DOUBLE_EQ(range.lower, -kEffort);
  EXPECT_DOUBLE_EQ(range.upper, kEffort);
}

TEST(AvailableTorqueTest, OnlyTheMotoringSideIsDerated) {
  // moving forward at 1.1 v: pushing forward gets half, braking gets all
  const TorqueRange forward = AvailableTorque(1.1 * kVelocityLimit, kEffort, kVelocityLimit);
  EXPECT_NEAR(forward.upper, 0.5 * kEffort, kTolerance);
  EXPECT_DOUBLE_EQ(forward.lower, -kEffort);
  // moving backward beyond 1.2 v: no torque backward, full braking forward
  const TorqueRange backward = AvailableTorque(-1.3 * kVelocityLimit, kEffort, kVelocityLimit);
  EXPECT_DOUBLE_EQ(backward.lower, 0.0);
  EXPECT_DOUBLE_EQ(backward.upper, kEffort);
}

TEST(ServoTorqueTest, InsideTheEnvelopeIsThePdLaw) {
  const ServoGains gains{1000.0, 50.0, kEffort, kVelocityLimit};
  // tau = kp (q_ref - q) + kd (qd_ff - qd) = 1000 * 0.01 + 50 * (0.5 - 0.2)
  EXPECT_NEAR(ServoTorque(gains, 0.31, 0.5, 0.3, 0.2), 25.0, 1e-9);
}

TEST(ServoTorqueTest, ClampsToTheEffortAndTheSpeedDerating) {
  const ServoGains gains{1000.0, 50.0, kEffort, kVelocityLimit};
  // a large error at rest saturates at the effort, both signs
  EXPECT_DOUBLE_EQ(ServoTorque(gains, 1.0, 0.0, 0.0, 0.0), kEffort);
  EXPECT_DOUBLE_EQ(ServoTorque(gains, -1.0, 0.0, 0.0, 0.0), -kEffort);
  // at 1.25 v forward nothing more can be pushed forward, but braking works
  EXPECT_DOUBLE_EQ(ServoTorque(gains, 1.0, 2.5, 0.0, 1.25 * kVelocityLimit), 0.0);
  EXPECT_DOUBLE_EQ(ServoTorque(gains, -1.0, 0.0, 0.0, 1.25 * kVelocityLimit), -kEffort);
}

}  // namespace
}  // namespace odori
