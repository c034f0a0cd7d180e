// ReadPng: a PNG file back into an RgbImage (tests, re-rendering checks).
#pragma once

#include <string>

#include "render/rgb_image.h"

namespace odori {

// Reads an 8-bit RGB or RGBA PNG (alpha dropped). @throws RenderError naming
// `path` when the file is missing or not such a PNG.
RgbImage ReadPng(const std::string& path);

}  // namespace odori
