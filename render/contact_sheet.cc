#include "render/contact_sheet.h"

#include <algorithm>
#include <string>

#include "render/render_error.h"

namespace odori {

RgbImage MakeContactSheet(const std::vector<RgbImage>& frames, int columns, int shrink) {
  if (frames.empty()) throw RenderError("contact sheet: no frames");
  if (columns < 1 || shrink < 1) {
    throw RenderError("contact sheet: columns = " + std::to_string(columns) +
                      ", shrink = " + std::to_string(shrink) + " must be >= 1");
  }
  const int w = frames[0].width;
  const int h = frames[0].height;
  for (const RgbImage& f : frames) {
    if (f.width != w || f.height != h) {
      throw RenderError("contact sheet: frame of " + std::to_string(f.width) + "x" +
                        std::to_string(f.height) + " px differs from the first, " + std::to_string(w) + "x" +
                        std::to_string(h));
    }
  }
  const int tile_w = w / shrink;
  const int tile_h = h / shrink;
  const int cols = std::min(columns, static_cast<int>(frames.size()));
  const int rows = (static_cast<int>(frames.size()) + cols - 1) / cols;
  RgbImage sheet(cols * tile_w + (cols + 1) * kContactSheetGapPx,
                 rows * tile_h + (rows + 1) * kContactSheetGapPx);

  // each tile pixel is the mean of a shrink x shrink block
  const int area = shrink * shrink;
  for (size_t i = 0; i < frames.size(); ++i) {
    const int x0 = kContactSheetGapPx + static_cast<int>(i % cols) * (tile_w + kContactSheetGapPx);
    const int y0 = kContactSheetGapPx + static_cast<int>(i / cols) * (tile_h + kContactSheetGapPx);
    for (int y = 0; y < tile_h; ++y) {
      uint8_t* out = sheet.row(y0 + y) + 3 * x0;
      for (int x = 0; x < tile_w; ++x) {
        for (int c = 0; c < 3; ++c) {
          int sum = 0;
          for (int dy = 0; dy < shrink; ++dy)
            for (int dx = 0; dx < shrink; ++dx) sum += frames[i].at(x * shrink + dx, y * shrink + dy)[c];
          out[3 * x + c] = static_cast<uint8_t>((sum + area / 2) / area);
        }
      }
    }
  }
  return sheet;
}

}  // namespace odori
