#include "render/png_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "render/png_reader.h"
#include "render/render_replay.h"
#include "test_scene.h"

namespace odori {
namespace {

using ::testing::HasSubstr;
using testing::ReadBytes;
using testing::TempDir;

RgbImage Gradient(int w, int h) {
  RgbImage image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = image.row(y) + 3 * x;
      p[0] = static_cast<uint8_t>(x * 7);
      p[1] = static_cast<uint8_t>(y * 5);
      p[2] = static_cast<uint8_t>((x * y) % 251);
    }
  return image;
}

TEST(PngWriterTest, RoundTripsPixelsExactly) {
  TempDir dir;
  const RgbImage image = Gradient(37, 23);
  WritePng(dir.file("a.png"), image, 1);
  const RgbImage back = ReadPng(dir.file("a.png"));
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.pixels, image.pixels);
  EXPECT_FALSE(std::filesystem::exists(dir.file("a.png.partial")));
}

TEST(PngWriterTest, SamePixelsGiveSameBytes) {
  TempDir dir;
  WritePng(dir.file("a.png"), Gradient(64, 48), 6);
  WritePng(dir.file("b.png"), Gradient(64, 48), 6);
  const std::string a = ReadBytes(dir.file("a.png"));
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, ReadBytes(dir.file("b.png")));
  EXPECT_EQ(a.find("tIME"), std::string::npos);
}

TEST(PngWriterTest, UnwritablePathNamesIt) {
  try {
    WritePng("/nonexistent-dir/x.png", Gradient(4, 4), 1);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent-dir/x.png"));
  }
}

TEST(PngReaderTest, MissingOrBadFileNamesIt) {
  TempDir dir;
  try {
    ReadPng(dir.file("missing.png"));
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("missing.png: no such file"));
  }
  std::ofstream(dir.file("text.png")) << "not a png";
  try {
    ReadPng(dir.file("text.png"));
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("text.png: not a PNG file"));
  }
}

}  // namespace
}  // namespace odori
