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
      <geom name="A_box" type="box" size="0.1 0.1 0.1" mass="1"/>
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

TEST_F(ContactMonitorTest, NamesTheGeomsOfThePairsDeepestContact) {
  const RobotModel robot = RobotModel::FromXmlString(kOverlapXml, "overlap");
  const mjModel* m = robot.model();
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  mj_forward(m, d.get());

  // the deepest A-B contact, straight from MuJoCo's list
  const int body_a = mj_name2id(m, mjOBJ_BODY, "LINK_A");
  const int body_b = mj_name2id(m, mjOBJ_BODY, "LINK_B");
  int deepest = -1;
  int b_contacts = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    if (!((b1 == body_a && b2 == body_b) || (b1 == body_b && b2 == body_a))) continue;
    ++b_contacts;
    if (deepest < 0 || c.dist < d->contact[deepest].dist) deepest = i;
  }
  ASSERT_EQ(b_contacts, 2);  // the box against both of B's spheres
  const mjContact& c = d->contact[deepest];
  const int b_geom = m->geom_bodyid[c.geom1] == body_b ? c.geom1 : c.geom2;

  ContactMonitor monitor;
  ASSERT_EQ(monitor.Scan(m, d.get(), 0.0), 1);
  // body1's geom first; an unnamed geom is "geom<id>"
  EXPECT_EQ(monitor.events()[0].geom1, "A_box");
  EXPECT_EQ(monitor.events()[0].geom2, "geom" + std::to_string(b_geom));
}

}  // namespace
}  // namespace odori
