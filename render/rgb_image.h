// RgbImage: an 8-bit RGB picture, rows top-down, the value passed between
// the renderer, the PNG writer, the video encoder and the contact sheet.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace odori {

struct RgbImage {
  int width = 0;                // [px]
  int height = 0;               // [px]
  std::vector<uint8_t> pixels;  // width * height * 3 bytes, row 0 is the top

  RgbImage() = default;
  RgbImage(int w, int h) : width(w), height(h), pixels(static_cast<size_t>(w) * h * 3, 0) {}
  uint8_t* row(int y) { return pixels.data() + static_cast<size_t>(y) * width * 3; }
  const uint8_t* row(int y) const { return pixels.data() + static_cast<size_t>(y) * width * 3; }
  const uint8_t* at(int x, int y) const { return row(y) + 3 * x; }
};

}  // namespace odori
