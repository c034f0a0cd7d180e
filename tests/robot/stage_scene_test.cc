// scenes/stage.xml: the model plus floor, lights and the named cameras, with
// an off-screen buffer of at least 1280x720.
#include <gmock/gmock.h>
#include <mujoco/mujoco.h>

#include "robot/mujoco_test_fixture.h"
#include "robot/robot_model.h"

namespace odori {
namespace {

constexpr const char kStagePath[] = "scenes/stage.xml";
constexpr int kMinOffscreenWidth = 1280;
constexpr int kMinOffscreenHeight = 720;

class StageSceneTest : public testing::MujocoTest {};

TEST_F(StageSceneTest, IncludesTheRobotWithTheSameJointTable) {
  const RobotModel stage = RobotModel::Load(kStagePath);
  const RobotModel robot = RobotModel::Load(kDefaultModelPath);
  ASSERT_EQ(stage.num_joints(), robot.num_joints());
  for (int i = 0; i < robot.num_joints(); ++i) {
    EXPECT_EQ(stage.joints()[i].name, robot.joints()[i].name);
    EXPECT_EQ(stage.joints()[i].range_lower, robot.joints()[i].range_lower);
    EXPECT_EQ(stage.joints()[i].effort_limit, robot.joints()[i].effort_limit);
  }
  EXPECT_DOUBLE_EQ(mj_getTotalmass(stage.model()), mj_getTotalmass(robot.model()));
}

TEST_F(StageSceneTest, HasFloorLightsAndNamedCameras) {
  const RobotModel stage = RobotModel::Load(kStagePath);
  const mjModel* m = stage.model();
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  ASSERT_GE(floor, 0);
  EXPECT_EQ(m->geom_type[floor], mjGEOM_PLANE);
  EXPECT_GE(m->nlight, 1);
  for (const char* camera : {"front", "side", "three_quarter"}) {
    EXPECT_GE(mj_name2id(m, mjOBJ_CAMERA, camera), 0) << camera;
  }
  EXPECT_GE(m->vis.global.offwidth, kMinOffscreenWidth);
  EXPECT_GE(m->vis.global.offheight, kMinOffscreenHeight);
}

TEST_F(StageSceneTest, RobotModelAloneHasTheOffscreenBufferToo) {
  const RobotModel robot = RobotModel::Load(kDefaultModelPath);
  EXPECT_GE(robot.model()->vis.global.offwidth, kMinOffscreenWidth);
  EXPECT_GE(robot.model()->vis.global.offheight, kMinOffscreenHeight);
}

TEST_F(StageSceneTest, NothingTouchesTheFloorOrTheRobotAtRest) {
  const RobotModel stage = RobotModel::Load(kStagePath);
  mjData* d = mj_makeData(stage.model());
  mj_forward(stage.model(), d);
  EXPECT_EQ(d->ncon, 0);
  ExpectNoDataWarnings(d);
  mj_deleteData(d);
}

TEST_F(StageSceneTest, CamerasLookAtTheRobot) {
  // every camera's viewing direction (-z of its frame) points at the chest
  const RobotModel stage = RobotModel::Load(kStagePath);
  const mjModel* m = stage.model();
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  const int chest = mj_name2id(m, mjOBJ_BODY, "CHEST_LINK1");
  for (const char* camera : {"front", "side", "three_quarter"}) {
    const int c = mj_name2id(m, mjOBJ_CAMERA, camera);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rot(d->cam_xmat + 9 * c);
    const Eigen::Vector3d view = -rot.col(2);
    const Eigen::Vector3d to_chest =
        (Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * chest) - Eigen::Map<const Eigen::Vector3d>(d->cam_xpos + 3 * c))
            .normalized();
    EXPECT_GT(view.dot(to_chest), 0.99) << camera;
  }
  mj_deleteData(d);
}

}  // namespace
}  // namespace odori
