// ContactSheet: a grid of evenly spaced frames, shrunk, for a quick look.
#pragma once

#include <vector>

#include "render/rgb_image.h"

namespace odori {

inline constexpr int kContactSheetColumns = 4;
inline constexpr int kContactSheetRows = 3;
inline constexpr int kContactSheetShrink = 2;  // each tile is the frame / 2 per side
inline constexpr int kContactSheetGapPx = 4;   // dark gap between tiles [px]

// Tiles `frames` (all of one size) left to right, top to bottom, `columns`
// per row, each shrunk by `shrink` per side with a box filter; empty cells
// stay dark. @throws RenderError when frames is empty or sizes differ.
RgbImage MakeContactSheet(const std::vector<RgbImage>& frames, int columns, int shrink);

}  // namespace odori
