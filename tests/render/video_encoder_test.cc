#include "render/video_encoder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "ffprobe.h"
#include "render/render_replay.h"
#include "test_scene.h"

namespace odori {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::ProbeVideo;
using testing::TempDir;

RgbImage Frame(int w, int h, int k) {
  RgbImage image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = image.row(y) + 3 * x;
      p[0] = static_cast<uint8_t>(x + 4 * k);
      p[1] = static_cast<uint8_t>(y);
      p[2] = 128;
    }
  return image;
}

VideoOptions Small() {
  VideoOptions options;
  options.width = 64;
  options.height = 48;
  options.fps = 30.0;
  return options;
}

TEST(VideoEncoderTest, WritesAnH264Mp4WithEveryFrame) {
  TempDir dir;
  const std::string path = dir.file("video.mp4");
  {
    VideoEncoder encoder(path, Small());
    for (int k = 0; k < 7; ++k) encoder.AddFrame(Frame(64, 48, k));
    EXPECT_FALSE(fs::exists(path));  // only the partial file while writing
    encoder.Finish();
    EXPECT_EQ(encoder.frames(), 7);
  }
  ASSERT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial"));
  const auto probe = ProbeVideo(path);
  EXPECT_EQ(probe.at("codec_name"), "h264");
  EXPECT_EQ(probe.at("pix_fmt"), "yuv420p");
  EXPECT_EQ(probe.at("width"), "64");
  EXPECT_EQ(probe.at("height"), "48");
  EXPECT_EQ(probe.at("nb_read_frames"), "7");
}

TEST(VideoEncoderTest, AbandonedEncoderLeavesNoFile) {
  TempDir dir;
  const std::string path = dir.file("video.mp4");
  {
    VideoEncoder encoder(path, Small());
    encoder.AddFrame(Frame(64, 48, 0));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial"));
}

TEST(VideoEncoderTest, MissingProgramIsOneClearError) {
  TempDir dir;
  VideoOptions options = Small();
  options.ffmpeg_program = "/nonexistent/ffmpeg";
  try {
    VideoEncoder encoder(dir.file("video.mp4"), options);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot start ffmpeg program '/nonexistent/ffmpeg'"));
    EXPECT_THAT(e.what(), HasSubstr("No such file or directory"));
    EXPECT_EQ(e.exit_status(), 3);
  }
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(VideoEncoderTest, FailingProgramIsReportedAndCleanedUp) {
  TempDir dir;
  VideoOptions options = Small();
  options.ffmpeg_program = "false";  // exits 1 at once without reading
  const std::string path = dir.file("video.mp4");
  try {
    VideoEncoder encoder(path, options);
    for (int k = 0; k < 200; ++k) encoder.AddFrame(Frame(64, 48, k));
    encoder.Finish();
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("ffmpeg program 'false'"));
    EXPECT_THAT(e.what(), HasSubstr("exit status 1"));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial"));
}

TEST(VideoEncoderTest, FfmpegErrorMessageIsPassedOn) {
  TempDir dir;
  VideoOptions options = Small();
  options.x264_preset = "no-such-preset";
  const std::string path = dir.file("video.mp4");
  try {
    VideoEncoder encoder(path, options);
    for (int k = 0; k < 200; ++k) encoder.AddFrame(Frame(64, 48, k));
    encoder.Finish();
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("ffmpeg program 'ffmpeg'"));
    EXPECT_THAT(e.what(), HasSubstr("no-such-preset"));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial"));
}

}  // namespace
}  // namespace odori
