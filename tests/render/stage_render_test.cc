// The demo on the real scene (scenes/stage.xml with models/hrp2_upper.xml):
// a three-frame render shows the robot and its ghost.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "ffprobe.h"
#include "render/png_reader.h"
#include "render/render_replay.h"
#include "test_scene.h"

namespace odori {
namespace {

namespace fs = std::filesystem;
using testing::CountPixels;
using testing::IsGreenish;
using testing::ProbeVideo;
using testing::TempDir;

constexpr char kStage[] = "scenes/stage.xml";
constexpr int kMinDistinctColours = 1000;  // lit, textured, shaded
constexpr int kMinRobotPixels = 5000;      // the white shell covers much of the 640x480 view
constexpr int kMinGhostPixels = 500;
constexpr int kMinHandRedPixels = 100;  // both hands at 320x240 from the front camera
constexpr int kMaxStrayRedPixels = 5;

// The robot's shell and stand are near white; the sky and floor never are.
bool IsWhitish(const uint8_t* p) {
  const int lo = std::min({p[0], p[1], p[2]});
  const int hi = std::max({p[0], p[1], p[2]});
  return lo > 180 && hi - lo < 40;
}

int DistinctColours(const RgbImage& image) {
  std::vector<uint8_t> seen(1 << 24, 0);
  int count = 0;
  for (size_t i = 0; i + 2 < image.pixels.size(); i += 3) {
    const int key = (image.pixels[i] << 16) | (image.pixels[i + 1] << 8) | image.pixels[i + 2];
    if (!seen[key]) {
      seen[key] = 1;
      ++count;
    }
  }
  return count;
}

// The model's hinge joints, the arms raised and swinging; the command
// (ghost) differs from the actual pose by `lead` [rad] on every arm joint.
RenderInput Demo(double lead) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(kStage, nullptr, error, sizeof(error));
  EXPECT_NE(m, nullptr) << kStage << ": " << error;
  RenderInput input;
  if (m == nullptr) return input;
  input.scene_path = kStage;
  input.clip_name = "demo";
  input.verdict = "pass";
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_type[j] == mjJNT_HINGE) input.joint_names.push_back(mj_id2name(m, mjOBJ_JOINT, j));
  const int n = 41;  // 0.2 s at 200 Hz
  const int nj = static_cast<int>(input.joint_names.size());
  input.time_s = Eigen::VectorXd::LinSpaced(n, 0.0, 0.2);
  input.actual = Eigen::MatrixXd::Zero(n, nj);
  input.commanded = Eigen::MatrixXd::Zero(n, nj);
  for (int j = 0; j < nj; ++j) {
    const bool arm = input.joint_names[j].find("ARM") != std::string::npos;
    const int id = mj_name2id(m, mjOBJ_JOINT, input.joint_names[j].c_str());
    const double lo = m->jnt_range[2 * id], hi = m->jnt_range[2 * id + 1];
    for (int i = 0; i < n; ++i) {
      const double q = std::clamp(0.3 * std::sin(10.0 * input.time_s(i) + j), lo, hi);
      input.actual(i, j) = q;
      input.commanded(i, j) = arm ? std::clamp(q + lead, lo, hi) : q;
    }
  }
  mj_deleteModel(m);
  return input;
}

TEST(StageRenderTest, ThreeFrameDemoShowsRobotAndGhost) {
  ASSERT_TRUE(fs::exists(kStage)) << "run from the repository root; " << kStage << " is the robot's scene";
  TempDir dir;
  RenderOptions options;  // 640x480, camera "front"
  options.max_duration_s = 2.0 / 30.0;
  fs::create_directory(dir.path() / "apart");
  fs::create_directory(dir.path() / "same");
  EXPECT_EQ(RenderReplay(Demo(-0.8), options, dir.file("apart")).frames, 3);
  EXPECT_EQ(RenderReplay(Demo(0.0), options, dir.file("same")).frames, 3);
  for (const char* frame : {"000000.png", "000001.png", "000002.png"}) {
    const RgbImage apart = ReadPng((dir.path() / "apart" / "frames" / frame).string());
    const RgbImage same = ReadPng((dir.path() / "same" / "frames" / frame).string());
    EXPECT_GT(DistinctColours(apart), kMinDistinctColours) << frame;
    EXPECT_GT(CountPixels(same, IsWhitish), kMinRobotPixels) << frame;
    // the ghost away from the robot shows as green where the robot is not
    int ghost_outside = 0;
    for (int y = 0; y < same.height; ++y)
      for (int x = 0; x < same.width; ++x)
        ghost_outside +=
            !IsWhitish(same.at(x, y)) && !IsGreenish(same.at(x, y)) && IsGreenish(apart.at(x, y));
    EXPECT_GT(ghost_outside, kMinGhostPixels) << frame;
  }
  EXPECT_EQ(ProbeVideo(dir.file("apart/video.mp4")).at("nb_read_frames"), "3");
}

// Red-dominant pixels: the highlighted links (nothing else on the stage is red).
bool IsRedDominant(const uint8_t* p) { return p[0] > 100 && p[0] > 2 * p[1] && p[0] > 2 * p[2]; }

TEST(StageRenderTest, ASelfContactStopDrawsBothHandsRedFromTheStopOn) {
  TempDir dir;
  RenderOptions options;
  options.width = 320;
  options.height = 240;
  options.fps = 10.0;
  options.write_video = false;
  options.write_contact_sheet = false;
  options.max_duration_s = 0.3;  // frames at 0, 0.1, 0.2, 0.3 s
  RenderInput contact = Demo(0.0);
  contact.verdict = "fail";
  contact.stop_time_s = 0.1;
  contact.stop_body1 = "RARM_LINK5";
  contact.stop_body2 = "LARM_LINK5";
  RenderInput servo = contact;  // the same stop, but a joint's
  servo.stop_body1.clear();
  servo.stop_body2.clear();
  servo.stop_joint = "RARM_JOINT3";
  fs::create_directory(dir.path() / "contact");
  fs::create_directory(dir.path() / "servo");
  EXPECT_EQ(RenderReplay(contact, options, dir.file("contact")).frames, 4);
  EXPECT_EQ(RenderReplay(servo, options, dir.file("servo")).frames, 4);
  const auto frame = [&](const char* run, const char* name) {
    return ReadPng((dir.path() / run / "frames" / name).string());
  };
  // before the stop: no red anywhere; from the stop on: both hands red
  EXPECT_LT(CountPixels(frame("contact", "000000.png"), IsRedDominant), kMaxStrayRedPixels);
  for (const char* name : {"000001.png", "000003.png"}) {
    EXPECT_GT(CountPixels(frame("contact", name), IsRedDominant), kMinHandRedPixels) << name;
    EXPECT_LT(CountPixels(frame("servo", name), IsRedDominant), kMaxStrayRedPixels) << name;
  }
  // the red is both hands: one on each side of the image centre
  const RgbImage at_stop = frame("contact", "000001.png");
  int left = 0, right = 0;
  for (int y = 0; y < at_stop.height; ++y)
    for (int x = 0; x < at_stop.width; ++x)
      (x < at_stop.width / 2 ? left : right) += IsRedDominant(at_stop.at(x, y)) ? 1 : 0;
  EXPECT_GT(left, kMinHandRedPixels / 4);
  EXPECT_GT(right, kMinHandRedPixels / 4);
  // an unknown link is a bad input, before any output
  RenderInput unknown = contact;
  unknown.stop_body2 = "LARM_LINK9";
  fs::create_directory(dir.path() / "unknown");
  try {
    RenderReplay(unknown, options, dir.file("unknown"));
    ADD_FAILURE() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_EQ(e.exit_status(), 2);
    EXPECT_THAT(e.what(), ::testing::HasSubstr("body 'LARM_LINK9'"));
  }
  EXPECT_TRUE(fs::is_empty(dir.path() / "unknown"));
}

TEST(StageRenderTest, AllNamedCamerasExist) {
  TempDir dir;
  RenderOptions options;
  options.max_duration_s = 0.0;
  options.write_video = false;
  options.width = 160;
  options.height = 120;
  for (const char* camera : {"front", "side", "three_quarter"}) {
    options.camera = camera;
    EXPECT_EQ(RenderReplay(Demo(0.0), options, dir.path().string()).frames, 1) << camera;
  }
}

}  // namespace
}  // namespace odori
