// The links of a self-contact drawn red: only the named bodies' model geoms
// are recoloured, the ghost and the rest of the robot keep their colours.
#include "render/contact_highlight.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>

#include "render/ghost_geoms.h"
#include "render/offscreen_renderer.h"
#include "render/render_replay.h"
#include "test_scene.h"

namespace odori {
namespace {

using testing::CountPixels;
using testing::IsRed;

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kMinRedPixels = 500;  // the highlighted arm covers a good part of the view
constexpr int kMaxStrayRedPixels = 5;

// A white torso and a white arm with a blue band, on a grey floor: nothing red.
constexpr char kWhiteRobotXml[] = R"(
<mujoco model="highlight_test">
  <visual>
    <global offwidth="320" offheight="240"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.5 0.5 0.5"/>
  </visual>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba="0.5 0.5 0.5 1"/>
    <camera name="front" pos="2.2 0 1.0" xyaxes="0 1 0 -0.35 0 1"/>
    <body name="torso" pos="0 0 0.9">
      <geom name="torso" type="box" size="0.12 0.18 0.25" rgba="0.9 0.9 0.9 1"/>
      <body name="arm" pos="0 -0.3 0.2">
        <joint name="SHOULDER" type="hinge" axis="0 1 0"/>
        <geom name="arm" type="capsule" fromto="0 0 0 0 0 -0.4" size="0.05" rgba="0.9 0.9 0.9 1"/>
        <geom name="band" type="cylinder" size="0.055 0.01" pos="0 0 -0.2" rgba="0.2 0.3 0.8 1"/>
      </body>
    </body>
  </worldbody>
</mujoco>
)";

class ContactHighlightTest : public ::testing::Test {
 protected:
  ContactHighlightTest() : scene_(SceneModel::FromXmlString(kWhiteRobotXml, "white robot", Settings())) {}
  static SceneSettings Settings() {
    SceneSettings s;
    s.width = kWidth;
    s.height = kHeight;
    return s;
  }
  Eigen::VectorXd Pose(double shoulder) const {
    return scene_.Qpos(scene_.QposAddresses({"SHOULDER"}), Eigen::VectorXd::Constant(1, shoulder));
  }
  SceneModel scene_;
};

TEST_F(ContactHighlightTest, RecoloursOnlyTheModelGeomsOfTheNamedBodies) {
  const mjModel* m = scene_.model();
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  mjvOption option;
  mjvCamera camera;
  mjvScene scene;
  mjv_defaultOption(&option);
  mjv_defaultCamera(&camera);
  mjv_defaultScene(&scene);
  mjv_makeScene(m, &scene, 100);
  mjv_updateScene(m, d, &option, nullptr, &camera, mjCAT_ALL, &scene);
  const int model_geoms = scene.ngeom;

  // the arm has two geoms (capsule and band); the ghost copies come after
  EXPECT_EQ(HighlightBodies(m, {scene_.BodyId("arm")}, &scene), 2);
  mjData* ghost = mj_makeData(m);
  ghost->qpos[0] = 1.0;
  mj_kinematics(m, ghost);
  ASSERT_GT(AddGhostGeoms(m, d, ghost, &option, &scene), 0);
  for (int i = 0; i < scene.ngeom; ++i) {
    const mjvGeom& g = scene.geoms[i];
    const bool arm =
        i < model_geoms && g.objtype == mjOBJ_GEOM && m->geom_bodyid[g.objid] == scene_.BodyId("arm");
    EXPECT_EQ(std::equal(g.rgba, g.rgba + 4, kContactRgba), arm) << "geom " << i;
    if (i >= model_geoms) {
      EXPECT_EQ(g.rgba[1], kGhostRgba[1]) << "ghost geom " << i;
    }
  }
  // nothing named: nothing changes
  EXPECT_EQ(HighlightBodies(m, {}, &scene), 0);
  mjv_freeScene(&scene);
  mj_deleteData(ghost);
  mj_deleteData(d);
}

TEST_F(ContactHighlightTest, TheTouchingLinksAreDrawnRed) {
  OffscreenRenderer renderer(scene_, kWidth, kHeight, scene_.CameraId("front"));
  FrameContent content;
  content.qpos = Pose(0.0);
  RgbImage plain, highlighted, torso_only;
  renderer.Render(content, &plain);
  content.contact_bodies = {scene_.BodyId("arm"), scene_.BodyId("torso")};
  renderer.Render(content, &highlighted);
  content.contact_bodies = {scene_.BodyId("torso")};
  renderer.Render(content, &torso_only);
  EXPECT_LT(CountPixels(plain, IsRed), kMaxStrayRedPixels);
  EXPECT_GT(CountPixels(highlighted, IsRed), kMinRedPixels);
  // one body red is less red than two
  EXPECT_GT(CountPixels(torso_only, IsRed), kMinRedPixels / 2);
  EXPECT_LT(CountPixels(torso_only, IsRed), CountPixels(highlighted, IsRed));
}

TEST(SceneModelTest, UnknownContactBodyIsABadInput) {
  const SceneModel scene = SceneModel::FromXmlString(kWhiteRobotXml, "white robot", SceneSettings());
  EXPECT_EQ(scene.BodyId("torso"), 1);
  try {
    scene.BodyId("RARM_LINK5");
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_EQ(e.kind(), RenderErrorKind::kBadInput);
    EXPECT_STREQ(
        e.what(),
        "body 'RARM_LINK5' of the replay's self-contact is not a body of the render scene white robot");
  }
}

}  // namespace
}  // namespace odori
