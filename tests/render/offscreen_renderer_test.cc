#include "render/offscreen_renderer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <set>
#include <tuple>

#include "render/render_replay.h"
#include "test_scene.h"

namespace odori {
namespace {

using testing::CountPixels;
using ::testing::HasSubstr;
using testing::IsGreenish;
using testing::IsRed;

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kMinDistinctColours = 200;   // a lit, shaded scene, not a flat fill
constexpr int kMinRobotPixels = 1000;      // the red robot covers a good part of the view
constexpr int kMinGhostPixels = 300;       // the ghost's forearm swung out of the robot
constexpr int kMaxGhostPixelsHidden = 20;  // a ghost inside the robot shows (almost) no blue

int DistinctColours(const RgbImage& image) {
  std::set<std::tuple<uint8_t, uint8_t, uint8_t>> colours;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = image.at(x, y);
      colours.emplace(p[0], p[1], p[2]);
    }
  return static_cast<int>(colours.size());
}

bool IsOrange(const uint8_t* p) { return p[0] > 120 && p[1] > 40 && p[1] < p[0] - 40 && p[2] < p[1] - 20; }

class OffscreenRendererTest : public ::testing::Test {
 protected:
  OffscreenRendererTest()
      : scene_(SceneModel::FromXmlString(testing::kTestSceneXml, "test scene", Settings())) {}
  static SceneSettings Settings() {
    SceneSettings s;
    s.width = kWidth;
    s.height = kHeight;
    return s;
  }
  // the robot's qpos with the elbow at `elbow` [rad]
  Eigen::VectorXd Pose(double shoulder, double elbow) const {
    Eigen::VectorXd q(2);
    q << shoulder, elbow;
    return scene_.Qpos(scene_.QposAddresses({"SHOULDER", "ELBOW"}), q);
  }
  SceneModel scene_;
};

TEST_F(OffscreenRendererTest, RobotIsInTheCameraView) {
  OffscreenRenderer renderer(scene_, kWidth, kHeight, scene_.CameraId("front"));
  FrameContent content;
  content.qpos = Pose(0.0, 0.0);
  RgbImage image;
  renderer.Render(content, &image);
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  EXPECT_GT(DistinctColours(image), kMinDistinctColours);
  EXPECT_GT(CountPixels(image, IsRed), kMinRobotPixels);
  // the robot stands in the middle: red in the centre column, none at the borders
  int centre_red = 0;
  for (int y = 0; y < kHeight; ++y) centre_red += IsRed(image.at(kWidth / 2, y)) ? 1 : 0;
  EXPECT_GT(centre_red, kHeight / 4);
  for (int y = 0; y < kHeight; ++y) {
    EXPECT_FALSE(IsRed(image.at(0, y)));
    EXPECT_FALSE(IsRed(image.at(kWidth - 1, y)));
  }
}

TEST_F(OffscreenRendererTest, RowsAreTopDown) {
  // the floor is at the bottom of the picture, the dark sky at the top
  OffscreenRenderer renderer(scene_, kWidth, kHeight, scene_.CameraId("front"));
  FrameContent content;
  content.qpos = Pose(0.0, 0.0);
  RgbImage image;
  renderer.Render(content, &image);
  const uint8_t* top = image.at(5, 5);
  const uint8_t* bottom = image.at(5, kHeight - 5);
  EXPECT_GT(bottom[0] + bottom[1] + bottom[2], top[0] + top[1] + top[2]);
}

TEST_F(OffscreenRendererTest, GhostDiffersFromRobotWhenCommandDiffers) {
  OffscreenRenderer renderer(scene_, kWidth, kHeight, scene_.CameraId("side"));
  FrameContent same;
  same.qpos = Pose(0.0, 0.0);
  same.ghost_qpos = Pose(0.0, 0.0);
  FrameContent apart = same;
  apart.ghost_qpos = Pose(0.0, -1.4);  // forearm swung forward
  FrameContent no_ghost = same;
  no_ghost.ghost_qpos.resize(0);
  RgbImage image_same, image_apart, image_none;
  renderer.Render(same, &image_same);
  renderer.Render(apart, &image_apart);
  renderer.Render(no_ghost, &image_none);
  // ghost pixels outside the robot's silhouette (from the render without ghost)
  const auto ghost_outside = [&](const RgbImage& image) {
    int count = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x)
        count += !IsRed(image_none.at(x, y)) && IsGreenish(image.at(x, y)) ? 1 : 0;
    return count;
  };
  EXPECT_LT(CountPixels(image_none, IsGreenish), kMaxGhostPixelsHidden);
  // a ghost that coincides with the robot is not drawn at all
  EXPECT_EQ(image_same.pixels, image_none.pixels);
  EXPECT_GT(ghost_outside(image_apart), kMinGhostPixels);
  EXPECT_NE(image_same.pixels, image_apart.pixels);
  // only the moved forearm is ghosted, and it is translucent: the robot stays red
  const int robot = CountPixels(image_none, IsRed);
  EXPECT_GT(robot, kMinRobotPixels);
  EXPECT_GT(CountPixels(image_apart, IsRed), robot * 8 / 10);
}

TEST_F(OffscreenRendererTest, SkeletonCapsulesAreDrawn) {
  OffscreenRenderer renderer(scene_, kWidth, kHeight, scene_.CameraId("front"));
  FrameContent content;
  content.qpos = Pose(0.0, 0.0);
  RgbImage without, with;
  renderer.Render(content, &without);
  content.skeleton = {{Eigen::Vector3d(0.3, 0.3, 0.5), Eigen::Vector3d(0.3, 0.3, 1.4)},
                      {Eigen::Vector3d(0.3, 0.3, 1.4), Eigen::Vector3d(0.3, -0.3, 1.4)}};
  renderer.Render(content, &with);
  EXPECT_LT(CountPixels(without, IsOrange), kMaxGhostPixelsHidden);
  EXPECT_GT(CountPixels(with, IsOrange), kMinGhostPixels);
}

TEST_F(OffscreenRendererTest, StopBannerIsWritten) {
  OffscreenRenderer renderer(scene_, kWidth, kHeight, scene_.CameraId("front"));
  FrameContent content;
  content.qpos = Pose(0.0, 0.0);
  content.overlay = MakeOverlayText(1.0, "clip", "fail", std::nullopt, "");
  RgbImage running, stopped;
  renderer.Render(content, &running);
  content.overlay = MakeOverlayText(1.0, "clip", "fail", 0.5, "ELBOW");
  renderer.Render(content, &stopped);
  // only the bottom-left text area changes
  int changed_bottom = 0, changed_top = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const bool changed = !std::equal(running.at(x, y), running.at(x, y) + 3, stopped.at(x, y));
      (y > kHeight / 2 ? changed_bottom : changed_top) += changed ? 1 : 0;
    }
  EXPECT_GT(changed_bottom, 100);
  EXPECT_EQ(changed_top, 0);
}

TEST_F(OffscreenRendererTest, SameContentGivesSamePixels) {
  FrameContent content;
  content.qpos = Pose(0.3, -0.7);
  content.ghost_qpos = Pose(0.1, -1.0);
  content.overlay = MakeOverlayText(0.5, "clip", "pass", std::nullopt, "");
  RgbImage a, b, c;
  {
    OffscreenRenderer first(scene_, kWidth, kHeight, scene_.CameraId("front"));
    first.Render(content, &a);
    first.Render(content, &b);
  }
  OffscreenRenderer second(scene_, kWidth, kHeight, scene_.CameraId("front"));
  second.Render(content, &c);
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_EQ(a.pixels, c.pixels);
}

TEST_F(OffscreenRendererTest, TwoRenderersInOneThreadKeepTheirOwnContext) {
  OffscreenRenderer front(scene_, kWidth, kHeight, scene_.CameraId("front"));
  OffscreenRenderer side(scene_, kWidth, kHeight, scene_.CameraId("side"));
  FrameContent content;
  content.qpos = Pose(0.0, 0.0);
  RgbImage a, b;
  front.MakeCurrent();
  front.Render(content, &a);
  side.MakeCurrent();
  side.Render(content, &b);
  EXPECT_NE(a.pixels, b.pixels);
}

TEST_F(OffscreenRendererTest, WrongQposSizeIsAnError) {
  OffscreenRenderer renderer(scene_, kWidth, kHeight, scene_.CameraId("front"));
  FrameContent content;
  content.qpos = Eigen::VectorXd::Zero(5);
  RgbImage image;
  try {
    renderer.Render(content, &image);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("frame qpos has 5 values"));
    EXPECT_THAT(e.what(), HasSubstr("nq = 2"));
  }
}

TEST_F(OffscreenRendererTest, TooLargeFrameIsABadInput) {
  try {
    OffscreenRenderer renderer(scene_, 20000, 16, 0);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("20000x16"));
    EXPECT_THAT(e.what(), HasSubstr("OSMesa's limit"));
  }
}

TEST_F(OffscreenRendererTest, DrawsThroughOsMesaWithoutLibGl) {
  OffscreenRenderer renderer(scene_, kWidth, kHeight, scene_.CameraId("front"));
  FrameContent content;
  content.qpos = Pose(0.0, 0.0);
  RgbImage image;
  renderer.Render(content, &image);
  // MuJoCo found its GL entry points in libOSMesa; no libGL or GLX was loaded
  std::ifstream maps("/proc/self/maps");
  const std::string mapped((std::istreambuf_iterator<char>(maps)), std::istreambuf_iterator<char>());
  EXPECT_THAT(mapped, HasSubstr("libOSMesa.so"));
  EXPECT_THAT(mapped, ::testing::Not(HasSubstr("libGL.so")));
  EXPECT_THAT(mapped, ::testing::Not(HasSubstr("libGLX")));
  EXPECT_THAT(mapped, ::testing::Not(HasSubstr("libEGL")));
}

TEST(SceneModelTest, UnknownCameraListsTheCameras) {
  const SceneModel scene = SceneModel::FromXmlString(testing::kTestSceneXml, "test scene", SceneSettings());
  try {
    scene.CameraId("three_quarter");
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("render.camera = 'three_quarter' is not a camera of test scene"));
    EXPECT_THAT(e.what(), HasSubstr("front, side"));
    EXPECT_EQ(e.kind(), RenderErrorKind::kBadInput);
    EXPECT_EQ(e.exit_status(), 2);
  }
}

TEST(SceneModelTest, UnknownJointAndBadXmlAreNamed) {
  const SceneModel scene = SceneModel::FromXmlString(testing::kTestSceneXml, "test scene", SceneSettings());
  try {
    scene.QposAddresses({"ELBOW", "RARM_JOINT3"});
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("joint 'RARM_JOINT3' of the replay is not a joint of the render scene test scene"));
  }
  try {
    SceneModel::FromXmlString("<mujoco><worldbody><geom type='nonsense'/></worldbody></mujoco>",
                              "broken scene", SceneSettings());
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("render scene broken scene cannot be loaded"));
  }
  EXPECT_THROW(SceneModel::Load("/nonexistent/stage.xml", SceneSettings()), RenderError);
}

TEST(SceneModelTest, AppliesSpeedSettingsAndGrowsTheBuffer) {
  SceneSettings settings;
  settings.width = 1280;
  settings.height = 720;
  const SceneModel scene = SceneModel::FromXmlString(testing::kTestSceneXml, "test scene", settings);
  EXPECT_EQ(scene.model()->vis.quality.offsamples, 0);
  EXPECT_EQ(scene.model()->vis.quality.shadowsize, 1024);
  EXPECT_EQ(scene.model()->vis.global.offwidth, 1280);
  EXPECT_EQ(scene.model()->vis.global.offheight, 720);
}

}  // namespace
}  // namespace odori
