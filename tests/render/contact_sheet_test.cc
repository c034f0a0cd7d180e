#include "render/contact_sheet.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "render/render_replay.h"

namespace odori {
namespace {

using ::testing::HasSubstr;

RgbImage Flat(int w, int h, uint8_t value) {
  RgbImage image(w, h);
  std::fill(image.pixels.begin(), image.pixels.end(), value);
  return image;
}

TEST(ContactSheetTest, TilesFramesInRowsWithGaps) {
  std::vector<RgbImage> frames;
  for (int i = 0; i < 6; ++i) frames.push_back(Flat(40, 20, static_cast<uint8_t>(10 + 40 * i)));
  const RgbImage sheet = MakeContactSheet(frames, 4, 2);
  // 4 columns of 20 px and 2 rows of 10 px, gaps around each
  EXPECT_EQ(sheet.width, 4 * 20 + 5 * kContactSheetGapPx);
  EXPECT_EQ(sheet.height, 2 * 10 + 3 * kContactSheetGapPx);
  // the centre of tile i has frame i's value; the gap and empty cells are black
  for (int i = 0; i < 6; ++i) {
    const int x = kContactSheetGapPx + (i % 4) * (20 + kContactSheetGapPx) + 10;
    const int y = kContactSheetGapPx + (i / 4) * (10 + kContactSheetGapPx) + 5;
    EXPECT_EQ(sheet.at(x, y)[0], 10 + 40 * i) << "tile " << i;
  }
  EXPECT_EQ(sheet.at(0, 0)[0], 0);
  EXPECT_EQ(sheet.at(sheet.width - 10, sheet.height - 8)[1], 0);
}

TEST(ContactSheetTest, ShrinksWithTheMeanOfEachBlock) {
  RgbImage frame(2, 2);
  const uint8_t values[4] = {0, 100, 200, 100};
  for (int i = 0; i < 4; ++i) frame.pixels[3 * i] = values[i];
  const RgbImage sheet = MakeContactSheet({frame}, 1, 2);
  EXPECT_EQ(sheet.at(kContactSheetGapPx, kContactSheetGapPx)[0], 100);
}

TEST(ContactSheetTest, RejectsMixedSizes) {
  try {
    MakeContactSheet({Flat(4, 4, 0), Flat(6, 4, 0)}, 2, 2);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("6x4 px differs from the first, 4x4"));
  }
  EXPECT_THROW(MakeContactSheet({}, 2, 2), RenderError);
}

}  // namespace
}  // namespace odori
