// RobotModel's errors: every failure is one ModelError whose message names
// the file (and the joint and rule where one is at fault).
#include <cstdio>
#include <string>

#include <gmock/gmock.h>

#include "robot/mujoco_test_fixture.h"
#include "robot/robot_model.h"

namespace odori {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// A one-joint arm; @JOINT@ and @ACTUATOR@ are replaced per test.
std::string OneJointModel(const std::string& joint, const std::string& actuator,
                          const std::string& size = "<size nuser_jnt=\"2\"/>") {
  return R"(<mujoco><compiler angle="radian"/>)" + size + R"(
    <worldbody><body name="link" pos="0 0 1">
      <inertial pos="0 0 -0.1" mass="1" diaginertia="0.01 0.01 0.001"/>
      )" + joint + R"(
      <geom type="capsule" size="0.02" fromto="0 0 0 0 0 -0.2"/>
    </body></worldbody>
    <actuator>)" + actuator + R"(</actuator></mujoco>)";
}

const std::string kGoodJoint =
    R"(<joint name="J" axis="0 1 0" limited="true" range="-1 1" damping="2" armature="0.1" user="3 40"/>)";
const std::string kGoodActuator =
    R"(<position name="J" joint="J" kp="50" forcelimited="true" forcerange="-40 40"/>)";

std::string LoadError(const std::string& xml, const std::string& origin) {
  try {
    RobotModel::FromXmlString(xml, origin);
  } catch (const ModelError& e) {
    return e.what();
  }
  ADD_FAILURE() << origin << " loaded without error";
  return "";
}

class ModelLoadErrorTest : public testing::MujocoTest {};

TEST_F(ModelLoadErrorTest, GoodInlineModelLoads) {
  const RobotModel robot = RobotModel::FromXmlString(OneJointModel(kGoodJoint, kGoodActuator), "inline.xml");
  ASSERT_EQ(robot.num_joints(), 1);
  const JointInfo& j = robot.joints()[0];
  EXPECT_EQ(j.name, "J");
  EXPECT_EQ(robot.path(), "inline.xml");
  EXPECT_DOUBLE_EQ(j.velocity_limit, 3.0);
  EXPECT_DOUBLE_EQ(j.effort_limit, 40.0);
  EXPECT_DOUBLE_EQ(j.kp, 50.0);
  EXPECT_DOUBLE_EQ(j.kd, 2.0);
  EXPECT_DOUBLE_EQ(j.armature, 0.1);
  EXPECT_EQ(j.actuator_id, 0);
}

TEST_F(ModelLoadErrorTest, MissingFileNamesTheFile) {
  try {
    RobotModel::Load("models/no_such_model.xml");
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("models/no_such_model.xml"), HasSubstr("not found")));
  }
}

TEST_F(ModelLoadErrorTest, MalformedXmlNamesTheFileAndCarriesMujocosMessage) {
  const std::string message = LoadError("<mujoco><worldbody><body></worldbody>", "broken.xml");
  EXPECT_THAT(message, AllOf(HasSubstr("broken.xml"), HasSubstr("cannot load MJCF")));
  // MuJoCo's own parser message is carried along (tinyxml reports the mismatch)
  EXPECT_THAT(message, HasSubstr("XML parse error"));
}

TEST_F(ModelLoadErrorTest, MalformedFileOnDiskNamesThePath) {
  const std::string path = ::testing::TempDir() + "odori_malformed_model.xml";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("<mujoco><worldbody><geom type=\"sphere\" size=\"-1\"/></worldbody></mujoco>", f);
    std::fclose(f);
  }
  try {
    RobotModel::Load(path);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(path), HasSubstr("cannot load MJCF")));
  }
  std::remove(path.c_str());
}

TEST_F(ModelLoadErrorTest, UnknownElementIsAMujocoError) {
  const std::string message = LoadError("<mujoco><worldbody><bogus/></worldbody></mujoco>", "bogus.xml");
  EXPECT_THAT(message, AllOf(HasSubstr("bogus.xml"), HasSubstr("bogus")));
}

TEST_F(ModelLoadErrorTest, HingeWithoutUserDataNamesFileAndJoint) {
  const std::string message = LoadError(
      OneJointModel(R"(<joint name="J" axis="0 1 0" limited="true" range="-1 1"/>)", "", ""), "nouser.xml");
  EXPECT_THAT(message, AllOf(HasSubstr("nouser.xml"), HasSubstr("joint J"), HasSubstr("nuser_jnt = 0")));
}

TEST_F(ModelLoadErrorTest, NonPositiveLimitsNameFileAndJoint) {
  const std::string message = LoadError(
      OneJointModel(R"(<joint name="J" axis="0 1 0" limited="true" range="-1 1" user="0 40"/>)", ""), "zero.xml");
  EXPECT_THAT(message, AllOf(HasSubstr("zero.xml"), HasSubstr("joint J"), HasSubstr("must both be > 0")));
}

TEST_F(ModelLoadErrorTest, UnlimitedHingeNamesFileAndJoint) {
  const std::string message =
      LoadError(OneJointModel(R"(<joint name="J" axis="0 1 0" limited="false" user="3 40"/>)", ""), "free.xml");
  EXPECT_THAT(message, AllOf(HasSubstr("free.xml"), HasSubstr("joint J"), HasSubstr("must be limited")));
}

TEST_F(ModelLoadErrorTest, ForceRangeMustEqualTheEffortLimit) {
  const std::string message = LoadError(
      OneJointModel(kGoodJoint, R"(<position joint="J" kp="50" forcelimited="true" forcerange="-30 30"/>)"),
      "force.xml");
  EXPECT_THAT(message, AllOf(HasSubstr("force.xml"), HasSubstr("joint J"), HasSubstr("forcerange -30 30")));
}

TEST_F(ModelLoadErrorTest, ActuatorMustBeAPositionServo) {
  const std::string message = LoadError(
      OneJointModel(kGoodJoint, R"(<motor joint="J" forcelimited="true" forcerange="-40 40"/>)"), "motor.xml");
  EXPECT_THAT(message, AllOf(HasSubstr("motor.xml"), HasSubstr("joint J"), HasSubstr("<position> servo")));
}

TEST_F(ModelLoadErrorTest, FreeJointIsRejected) {
  const std::string message =
      LoadError(OneJointModel(R"(<freejoint name="J"/>)", "", "<size nuser_jnt=\"2\"/>"), "floating.xml");
  EXPECT_THAT(message, AllOf(HasSubstr("floating.xml"), HasSubstr("joint J"), HasSubstr("only hinge")));
}

TEST_F(ModelLoadErrorTest, ModelWithoutHandsRefusesHandPosition) {
  const RobotModel robot = RobotModel::FromXmlString(OneJointModel(kGoodJoint, kGoodActuator), "arm.xml");
  try {
    robot.HandPosition(Side::kRight, Eigen::VectorXd::Zero(1));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("arm.xml"), HasSubstr("RARM_LINK5")));
  }
}

}  // namespace
}  // namespace odori
