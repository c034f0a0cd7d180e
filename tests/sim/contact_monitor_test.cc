#include "sim/contact_monitor.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <memory>

#include "robot/robot_model.h"
#include "test_models.h"

namespace odori {
namespace {

// two links that overlap each other, one also sinking into the floor (world)
constexpr char kOverlapXml[] = R"(<mujoco model="overlap">
  <compiler angle="radian" autolimits="false"/>
  <size nuser_jnt="2"/>
  <worldbody>
    <geom name="floor" type="plane" size="2 2 0.1"/>
    <body name="LINK_A" pos="0 0 0.05">
      <joint name="A" axis="0 0 1" limited="true" range="-1 1" user="1 1"/>
      <geom type="box" size="0.1 0.1 0.1" mass="1"/>
    </body>
    <body name="LINK_B" pos="0.15 0 0.3">
      <joint name="B" axis="0 0 1" limited="true" range="-1 1" user="1 1"/>
      <geom type="sphere" size="0.1" pos="0 0 -0.1" mass="1"/>
      <geom type="sphere" size="0.1" pos="-0.05 0 -0.12" mass="1"/>
    </body>
  </worldbody>
  <actuator>
    <position joint="A" kp="10" forcelimited="true" forcerange="-1 1"/>
    <position joint="B" kp="10" forcelimited="true" forcerange="-1 1"/>
  </actuator>
</mujoco>)";

class ContactMonitorTest : public testing::MujocoWarningTest {};

TEST_F(ContactMonitorTest, ReportsEachRobotBodyPairOnceAtItsFirstTouch) {
  const RobotModel robot = RobotModel::FromXmlString(kOverlapXml, "overlap");
  const mjModel* m = robot.model();
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  mj_forward(m, d.get());
  // the box touches the floor and both of B's spheres: several contacts
  ASSERT_GE(d->ncon, 3);

  ContactMonitor monitor;
  EXPECT_EQ(monitor.Scan(m, d.get(), 0.25), 1);
  ASSERT_EQ(monitor.events().size(), 1u);
  EXPECT_EQ(monitor.events()[0].body1, "LINK_A");
  EXPECT_EQ(monitor.events()[0].body2, "LINK_B");
  EXPECT_DOUBLE_EQ(monitor.events()[0].time_s, 0.25);

  // the same pair later is not a new event
  EXPECT_EQ(monitor.Scan(m, d.get(), 0.5), 0);
  ASSERT_EQ(monitor.events().size(), 1u);
  EXPECT_DOUBLE_EQ(monitor.events()[0].time_s, 0.25);
}

}  // namespace
}  // namespace odori
