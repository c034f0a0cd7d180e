// WritePng: an RgbImage to a PNG file with libpng. No time chunk or other
// metadata, so the same pixels always give the same bytes.
#pragma once

#include <string>

#include "render/rgb_image.h"

namespace odori {

// Writes `image` (8-bit RGB) to `path` through a temporary name
// (`path` + ".partial") renamed when complete. `compression` is the zlib
// level 0..9. @throws RenderError naming `path` when the file cannot be written
// (the temporary is removed).
void WritePng(const std::string& path, const RgbImage& image, int compression);

}  // namespace odori
