#include "render/render_replay.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "ffprobe.h"
#include "render/png_reader.h"
#include "test_scene.h"

namespace odori {
namespace {

namespace fs = std::filesystem;
using testing::CountPixels;
using ::testing::HasSubstr;
using testing::IsRed;
using testing::ProbeVideo;
using testing::ReadBytes;
using testing::TempDir;

constexpr double kRateHz = 200.0;
constexpr int kMinRobotPixels = 1000;
constexpr int kMinDistinctColours = 200;

// A two-joint swing of `seconds` at 200 Hz; the command leads the actual pose.
RenderInput SwingInput(const std::string& scene_path, double seconds) {
  RenderInput input;
  input.scene_path = scene_path;
  input.clip_name = "swing";
  input.verdict = "pass";
  input.joint_names = {"SHOULDER", "ELBOW"};
  const int n = static_cast<int>(std::lround(seconds * kRateHz)) + 1;
  input.time_s.resize(n);
  input.actual.resize(n, 2);
  input.commanded.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    const double t = i / kRateHz;
    input.time_s(i) = t;
    input.actual(i, 0) = 0.8 * std::sin(2.0 * t);
    input.actual(i, 1) = -0.6 - 0.5 * std::sin(3.0 * t);
    input.commanded(i, 0) = 0.8 * std::sin(2.0 * t + 0.4);
    input.commanded(i, 1) = -0.6 - 0.5 * std::sin(3.0 * t + 0.6);
  }
  return input;
}

RenderOptions SmallOptions() {
  RenderOptions options;
  options.width = 320;
  options.height = 240;
  options.fps = 30.0;
  options.camera = "side";
  return options;
}

int DistinctColours(const RgbImage& image) {
  std::vector<int> seen(1 << 24, 0);
  int count = 0;
  for (size_t i = 0; i + 2 < image.pixels.size(); i += 3) {
    const int key = (image.pixels[i] << 16) | (image.pixels[i + 1] << 8) | image.pixels[i + 2];
    if (!seen[key]++) ++count;
  }
  return count;
}

std::vector<std::string> FrameFiles(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir / "frames"))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(RenderReplayTest, ThreeFrameRenderShowsTheRobot) {
  TempDir dir;
  const RenderInput input = SwingInput(testing::WriteTestScene(dir), 1.0);
  RenderOptions options = SmallOptions();
  options.max_duration_s = 2.0 / 30.0;
  fs::create_directory(dir.path() / "out");
  const RenderStats stats = RenderReplay(input, options, dir.file("out"));
  EXPECT_EQ(stats.frames, 3);
  EXPECT_EQ(stats.threads, 1);  // too few frames to pay for a second context
  EXPECT_GT(stats.frames_per_second, 0.0);

  const fs::path out = dir.path() / "out";
  EXPECT_THAT(FrameFiles(out), ::testing::ElementsAre("000000.png", "000001.png", "000002.png"));
  for (const std::string& name : FrameFiles(out)) {
    const RgbImage frame = ReadPng((out / "frames" / name).string());
    EXPECT_EQ(frame.width, 320);
    EXPECT_EQ(frame.height, 240);
    EXPECT_GT(DistinctColours(frame), kMinDistinctColours) << name;
    EXPECT_GT(CountPixels(frame, IsRed), kMinRobotPixels) << name;
  }
  // the video decodes with every frame at the configured size
  const auto probe = ProbeVideo((out / "video.mp4").string());
  EXPECT_EQ(probe.at("codec_name"), "h264");
  EXPECT_EQ(probe.at("pix_fmt"), "yuv420p");
  EXPECT_EQ(probe.at("width"), "320");
  EXPECT_EQ(probe.at("height"), "240");
  EXPECT_EQ(probe.at("nb_read_frames"), "3");
  // the contact sheet tiles the three frames at half size
  const RgbImage sheet = ReadPng((out / "contact_sheet.png").string());
  EXPECT_EQ(sheet.width, 3 * 160 + 4 * 4);
  EXPECT_EQ(sheet.height, 120 + 2 * 4);
  // nothing temporary is left
  EXPECT_FALSE(fs::exists(out / "frames.partial"));
  EXPECT_FALSE(fs::exists(out / "video.mp4.partial"));
}

TEST(RenderReplayTest, TwoRendersAreByteIdentical) {
  TempDir dir;
  const RenderInput input = SwingInput(testing::WriteTestScene(dir), 0.5);
  RenderOptions two_threads = SmallOptions();
  two_threads.fps = 120.0;  // 61 frames: enough for two render threads
  RenderOptions one_thread = two_threads;
  one_thread.threads = 1;
  for (const char* name : {"a", "b", "c"}) fs::create_directory(dir.path() / name);
  EXPECT_EQ(RenderReplay(input, two_threads, dir.file("a")).threads, 2);
  EXPECT_EQ(RenderReplay(input, two_threads, dir.file("b")).threads, 2);
  EXPECT_EQ(RenderReplay(input, one_thread, dir.file("c")).threads, 1);

  const std::vector<std::string> files = FrameFiles(dir.path() / "a");
  ASSERT_EQ(files.size(), 61u);  // 0 .. 0.5 s at 120 fps
  EXPECT_EQ(FrameFiles(dir.path() / "b"), files);
  EXPECT_EQ(FrameFiles(dir.path() / "c"), files);
  for (const std::string& f : files) {
    const std::string a = ReadBytes((dir.path() / "a" / "frames" / f).string());
    EXPECT_EQ(a, ReadBytes((dir.path() / "b" / "frames" / f).string())) << f;
    EXPECT_EQ(a, ReadBytes((dir.path() / "c" / "frames" / f).string())) << f << " (one thread)";
  }
  // consecutive frames move
  EXPECT_NE(ReadBytes((dir.path() / "a" / "frames" / files[0]).string()),
            ReadBytes((dir.path() / "a" / "frames" / files[60]).string()));
  // 12 of the 61 frames on the contact sheet, 4 x 3 tiles of 160 x 120 px
  const RgbImage sheet = ReadPng(dir.file("a/contact_sheet.png"));
  EXPECT_EQ(sheet.width, 4 * 160 + 5 * 4);
  EXPECT_EQ(sheet.height, 3 * 120 + 4 * 4);
  EXPECT_EQ(ReadBytes(dir.file("a/contact_sheet.png")), ReadBytes(dir.file("c/contact_sheet.png")));
  EXPECT_EQ(ReadBytes(dir.file("a/video.mp4")), ReadBytes(dir.file("b/video.mp4")));
}

TEST(RenderReplayTest, VideoEndsOneSecondAfterAServoStop) {
  TempDir dir;
  RenderInput input = SwingInput(testing::WriteTestScene(dir), 0.2);
  input.verdict = "fail";
  input.stop_time_s = 0.2;
  input.stop_joint = "ELBOW";
  RenderOptions options = SmallOptions();
  options.fps = 10.0;
  const RenderStats stats = RenderReplay(input, options, dir.path().string());
  EXPECT_EQ(stats.frames, 13);  // 0, 0.1, ..., 1.2 s
  EXPECT_EQ(ProbeVideo(dir.file("video.mp4")).at("nb_read_frames"), "13");
  // the pose is held after the stop; only the banner appears at the stop
  const RgbImage before = ReadPng(dir.file("frames/000001.png"));
  const RgbImage at_stop = ReadPng(dir.file("frames/000002.png"));
  const RgbImage last = ReadPng(dir.file("frames/000012.png"));
  int changed_bottom = 0;
  for (int y = 120; y < 240; ++y)
    for (int x = 0; x < 320; ++x)
      changed_bottom += std::equal(before.at(x, y), before.at(x, y) + 3, at_stop.at(x, y)) ? 0 : 1;
  EXPECT_GT(changed_bottom, 100);
  // from the stop on only the time text changes (top-left), the rest is frozen
  int changed_below_text = 0;
  for (int y = 80; y < 240; ++y)
    for (int x = 0; x < 320; ++x)
      changed_below_text += std::equal(at_stop.at(x, y), at_stop.at(x, y) + 3, last.at(x, y)) ? 0 : 1;
  EXPECT_EQ(changed_below_text, 0);
}

bool IsOrange(const uint8_t* p) { return p[0] > 120 && p[1] > 40 && p[1] < p[0] - 40 && p[2] < p[1] - 20; }

TEST(RenderReplayTest, SkeletonIsDrawnUnlessSwitchedOff) {
  TempDir dir;
  RenderInput input = SwingInput(testing::WriteTestScene(dir), 0.1);
  // a vertical segment beside the robot, rising by 0.3 m over the clip
  for (Eigen::Index i = 0; i < input.time_s.size(); ++i) {
    const double z = 0.6 + 3.0 * input.time_s(i);
    input.skeleton.push_back({{Eigen::Vector3d(0.5, 0.0, z), Eigen::Vector3d(0.5, 0.0, z + 0.5)}});
  }
  RenderOptions options = SmallOptions();
  options.write_video = false;
  options.max_duration_s = 0.0;
  fs::create_directory(dir.path() / "on");
  fs::create_directory(dir.path() / "off");
  RenderReplay(input, options, dir.file("on"));
  options.draw_skeleton = false;
  RenderReplay(input, options, dir.file("off"));
  EXPECT_GT(CountPixels(ReadPng(dir.file("on/frames/000000.png")), IsOrange), 200);
  EXPECT_EQ(CountPixels(ReadPng(dir.file("off/frames/000000.png")), IsOrange), 0);
}

TEST(RenderReplayTest, RerenderReplacesTheFramesFolder) {
  TempDir dir;
  const RenderInput input = SwingInput(testing::WriteTestScene(dir), 0.3);
  RenderOptions options = SmallOptions();
  RenderReplay(input, options, dir.path().string());
  EXPECT_EQ(FrameFiles(dir.path()).size(), 10u);
  options.max_duration_s = 0.1;
  options.write_video = false;
  RenderReplay(input, options, dir.path().string());
  EXPECT_EQ(FrameFiles(dir.path()).size(), 4u);
}

TEST(RenderReplayTest, UnknownCameraFailsBeforeAnyOutput) {
  TempDir dir;
  const RenderInput input = SwingInput(testing::WriteTestScene(dir), 0.2);
  RenderOptions options = SmallOptions();
  options.camera = "three_quarter";
  fs::create_directory(dir.path() / "out");
  try {
    RenderReplay(input, options, dir.file("out"));
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("render.camera = 'three_quarter'"));
    EXPECT_EQ(e.exit_status(), 2);
  }
  EXPECT_TRUE(fs::is_empty(dir.path() / "out"));
}

TEST(RenderReplayTest, FailingFfmpegLeavesNoHalfWrittenOutput) {
  TempDir dir;
  const RenderInput input = SwingInput(testing::WriteTestScene(dir), 1.0);
  RenderOptions options = SmallOptions();
  options.ffmpeg_program = "false";
  fs::create_directory(dir.path() / "out");
  try {
    RenderReplay(input, options, dir.file("out"));
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("ffmpeg program 'false'"));
    EXPECT_EQ(e.exit_status(), 3);
  }
  EXPECT_TRUE(fs::is_empty(dir.path() / "out"));
}

TEST(RenderReplayTest, MissingFfmpegIsOneClearError) {
  TempDir dir;
  const RenderInput input = SwingInput(testing::WriteTestScene(dir), 0.2);
  RenderOptions options = SmallOptions();
  options.ffmpeg_program = "odori-no-such-ffmpeg";
  fs::create_directory(dir.path() / "out");
  try {
    RenderReplay(input, options, dir.file("out"));
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot start ffmpeg program 'odori-no-such-ffmpeg'"));
  }
  EXPECT_TRUE(fs::is_empty(dir.path() / "out"));
}

TEST(RenderReplayTest, BadInputIsNamed) {
  TempDir dir;
  const std::string scene = testing::WriteTestScene(dir);
  const auto message = [&](RenderInput input, RenderOptions options) -> std::string {
    try {
      RenderReplay(input, options, dir.path().string());
    } catch (const RenderError& e) {
      EXPECT_EQ(e.exit_status(), 2) << e.what();
      return e.what();
    }
    return "no error";
  };
  RenderOptions odd = SmallOptions();
  odd.width = 321;
  EXPECT_THAT(message(SwingInput(scene, 0.1), odd),
              HasSubstr("render.width x render.height = 321x240 must be even"));
  RenderOptions no_fps = SmallOptions();
  no_fps.fps = 0.0;
  EXPECT_THAT(message(SwingInput(scene, 0.1), no_fps),
              HasSubstr("render.fps = 0.000000 must be a positive number"));
  RenderInput wide = SwingInput(scene, 0.1);
  wide.actual.conservativeResize(Eigen::NoChange, 3);
  EXPECT_THAT(message(wide, SmallOptions()),
              HasSubstr("render input actual is 21x3, expected 21 samples x 2 joints"));
  RenderInput unknown = SwingInput(scene, 0.1);
  unknown.joint_names[1] = "LARM_JOINT3";
  EXPECT_THAT(message(unknown, SmallOptions()),
              HasSubstr("joint 'LARM_JOINT3' of the replay is not a joint"));
  RenderInput skeleton = SwingInput(scene, 0.1);
  skeleton.skeleton.resize(3);
  EXPECT_THAT(message(skeleton, SmallOptions()), HasSubstr("skeleton has 3 samples, expected 21"));
  RenderInput missing = SwingInput(dir.file("missing.xml"), 0.1);
  EXPECT_THAT(message(missing, SmallOptions()), HasSubstr("missing.xml cannot be loaded"));
  EXPECT_THAT(message(SwingInput(scene, 0.1), SmallOptions()), HasSubstr("no error"));
}

}  // namespace
}  // namespace odori
