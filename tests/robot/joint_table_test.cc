// The joint table read from models/hrp2_upper.xml equals
// ../shared/hrp2/PARAMETERS.md for all 18 joints (table-driven), and the
// report prints it.
#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <mujoco/mujoco.h>

#include "robot/joint_table_report.h"
#include "robot/mujoco_test_fixture.h"
#include "robot/robot_model.h"

namespace odori {
namespace {

using ::testing::HasSubstr;

constexpr double kTableTolerance = 1e-12;  // values are copied digit for digit

// One row of PARAMETERS.md (joints, [PD] gains, [H4C] armature by role) plus
// the documented deviations of models/README.md (hand servo 200/5, armature of
// chest/head/hand by role).
struct ExpectedJoint {
  const char* name;
  double lower, upper;    // [rad]
  double velocity;        // [rad/s]
  double effort;          // [N m]
  double kp, kd;          // [N m/rad], [N m s/rad]
  double armature;        // [kg m^2]
  double axis[3];
};

constexpr double kShoulderPitchArmature = 1.5525;
constexpr double kShoulderRollArmature = 0.15625;
constexpr double kShoulderYawArmature = 0.01628;
constexpr double kElbowArmature = 0.225;
constexpr double kWristArmature = 0.027625;

const std::vector<ExpectedJoint>& ExpectedTable() {
  static const std::vector<ExpectedJoint> table = {
      {"CHEST_JOINT0", -0.785398, 0.785398, 4.40217, 151.8, 8000, 500, kShoulderPitchArmature, {0, 0, 1}},
      {"CHEST_JOINT1", -0.0872665, 1.0472, 2.3963, 278.9, 13080, 500, kShoulderPitchArmature, {0, 1, 0}},
      {"HEAD_JOINT0", -0.785398, 0.785398, 6.87679, 9.6, 1320, 100, kWristArmature, {0, 0, 1}},
      {"HEAD_JOINT1", -0.523599, 0.785398, 6.87679, 9.6, 1320, 100, kWristArmature, {0, 1, 0}},
      {"RARM_JOINT0", -3.14159, 1.0472, 4.17044, 160.3, 5400, 100, kShoulderPitchArmature, {0, 1, 0}},
      {"RARM_JOINT1", -1.65806, 0.174533, 2.4192, 100.4, 5550, 100, kShoulderRollArmature, {1, 0, 0}},
      {"RARM_JOINT2", -1.6057, 1.6057, 4.15699, 48.7, 430, 100, kShoulderYawArmature, {0, 0, 1}},
      {"RARM_JOINT3", -2.3911, 0.0349066, 2.23776, 108.5, 8700, 100, kElbowArmature, {0, 1, 0}},
      {"RARM_JOINT4", -1.6057, 1.6057, 4.72794, 13.9, 1400, 100, kWristArmature, {0, 0, 1}},
      {"RARM_JOINT5", -1.6057, 1.6057, 2.77088, 16.02, 1870, 100, kWristArmature, {0, 1, 0}},
      {"RARM_JOINT6", -1.0, 1.0, 4.72794, 13.9, 200, 5, kWristArmature, {1, 0, 0}},
      {"LARM_JOINT0", -3.14159, 1.0472, 4.17044, 160.3, 5400, 100, kShoulderPitchArmature, {0, 1, 0}},
      {"LARM_JOINT1", -0.174533, 1.65806, 2.4192, 100.4, 5550, 100, kShoulderRollArmature, {1, 0, 0}},
      {"LARM_JOINT2", -1.6057, 1.6057, 4.15699, 48.7, 430, 100, kShoulderYawArmature, {0, 0, 1}},
      {"LARM_JOINT3", -2.3911, 0.0349066, 2.23776, 108.5, 8700, 100, kElbowArmature, {0, 1, 0}},
      {"LARM_JOINT4", -1.6057, 1.6057, 4.72794, 13.9, 1400, 100, kWristArmature, {0, 0, 1}},
      {"LARM_JOINT5", -1.6057, 1.6057, 2.77088, 16.02, 1870, 100, kWristArmature, {0, 1, 0}},
      {"LARM_JOINT6", -1.0, 1.0, 4.72794, 13.9, 200, 5, kWristArmature, {1, 0, 0}},
  };
  return table;
}

class JointTableTest : public testing::MujocoTest {};
class JointTableRowTest : public testing::MujocoTest, public ::testing::WithParamInterface<int> {};

TEST_F(JointTableTest, HasEighteenJointsInHrp2Order) {
  const RobotModel robot = RobotModel::Load(kDefaultModelPath);
  ASSERT_EQ(robot.num_joints(), 18);
  std::vector<std::string> expected;
  for (const ExpectedJoint& e : ExpectedTable()) expected.push_back(e.name);
  EXPECT_EQ(robot.JointNames(), expected);
  EXPECT_EQ(robot.model()->nu, 18);
  EXPECT_DOUBLE_EQ(robot.model()->opt.timestep, 0.001);
  // the waist is welded: every dof is one of the 18 hinges
  EXPECT_EQ(robot.model()->nq, 18);
  EXPECT_EQ(robot.model()->nv, 18);
}

TEST_P(JointTableRowTest, RowEqualsParameters) {
  const ExpectedJoint& e = ExpectedTable()[GetParam()];
  const RobotModel robot = RobotModel::Load(kDefaultModelPath);
  const JointInfo& j = robot.Joint(e.name);
  const mjModel* m = robot.model();
  EXPECT_EQ(robot.JointIndex(e.name), GetParam());
  EXPECT_NEAR(j.range_lower, e.lower, kTableTolerance);
  EXPECT_NEAR(j.range_upper, e.upper, kTableTolerance);
  EXPECT_NEAR(j.velocity_limit, e.velocity, kTableTolerance);
  EXPECT_NEAR(j.effort_limit, e.effort, kTableTolerance);
  EXPECT_NEAR(j.kp, e.kp, kTableTolerance);
  EXPECT_NEAR(j.kd, e.kd, kTableTolerance);
  EXPECT_NEAR(j.armature, e.armature, kTableTolerance);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(m->jnt_axis[3 * j.joint_id + k], e.axis[k], kTableTolerance);

  // addresses and the servo: one position actuator, ctrlrange = joint range,
  // force range = effort limit
  EXPECT_EQ(j.qpos_adr, m->jnt_qposadr[j.joint_id]);
  EXPECT_EQ(j.dof_adr, m->jnt_dofadr[j.joint_id]);
  ASSERT_GE(j.actuator_id, 0);
  EXPECT_STREQ(mj_id2name(m, mjOBJ_ACTUATOR, j.actuator_id), e.name);
  EXPECT_TRUE(m->actuator_ctrllimited[j.actuator_id]);
  EXPECT_NEAR(m->actuator_ctrlrange[2 * j.actuator_id], e.lower, kTableTolerance);
  EXPECT_NEAR(m->actuator_ctrlrange[2 * j.actuator_id + 1], e.upper, kTableTolerance);
  EXPECT_TRUE(m->actuator_forcelimited[j.actuator_id]);
  EXPECT_NEAR(m->actuator_forcerange[2 * j.actuator_id], -e.effort, kTableTolerance);
  EXPECT_NEAR(m->actuator_forcerange[2 * j.actuator_id + 1], e.effort, kTableTolerance);
  EXPECT_NEAR(j.range(), e.upper - e.lower, kTableTolerance);
}

std::string RowName(const ::testing::TestParamInfo<int>& row) { return ExpectedTable()[row.param].name; }
INSTANTIATE_TEST_SUITE_P(AllJoints, JointTableRowTest, ::testing::Range(0, 18), RowName);

TEST_F(JointTableTest, UnknownJointNameIsOutOfRange) {
  const RobotModel robot = RobotModel::Load(kDefaultModelPath);
  EXPECT_EQ(robot.JointIndex("RARM_JOINT7"), -1);
  try {
    robot.Joint("RARM_JOINT7");
    FAIL() << "expected std::out_of_range";
  } catch (const std::out_of_range& e) {
    EXPECT_THAT(e.what(), HasSubstr("RARM_JOINT7"));
    EXPECT_THAT(e.what(), HasSubstr("models/hrp2_upper.xml"));
  }
}

TEST_F(JointTableTest, ReportPrintsEveryJointWithLimits) {
  const RobotModel robot = RobotModel::Load(kDefaultModelPath);
  std::ostringstream out;
  PrintJointTable(robot, out);
  const std::string text = out.str();
  EXPECT_THAT(text, HasSubstr("model: models/hrp2_upper.xml"));
  EXPECT_THAT(text, HasSubstr("joints: 18"));
  for (const ExpectedJoint& e : ExpectedTable()) EXPECT_THAT(text, HasSubstr(e.name));
  EXPECT_THAT(text, HasSubstr("RARM_JOINT3       7    7  -2.391100   0.034907    2.23776     108.50"));
  EXPECT_THAT(text, HasSubstr("moving mass: 26.9392 kg"));
  // 1 model line, 1 count line, 2 header lines, 18 rows, 1 mass line
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 23);
}

}  // namespace
}  // namespace odori
