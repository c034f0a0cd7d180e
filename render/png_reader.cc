#include "render/png_reader.h"

#include <png.h>

#include <cstdio>
#include <memory>

#include "render/render_error.h"

namespace odori {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

RgbImage ReadPng(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw RenderError(RenderErrorKind::kBadInput, "cannot read " + path + ": no such file");

  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  RgbImage image;
  std::string problem = "not a PNG file";
  if (png && info && setjmp(png_jmpbuf(png)) == 0) {
    png_init_io(png, file.get());
    png_read_info(png, info);
    const int bit_depth = png_get_bit_depth(png, info);
    const int color_type = png_get_color_type(png, info);
    if (bit_depth != 8 || (color_type != PNG_COLOR_TYPE_RGB && color_type != PNG_COLOR_TYPE_RGBA)) {
      problem = "bit depth " + std::to_string(bit_depth) + ", colour type " + std::to_string(color_type) +
                "; expected 8-bit RGB or RGBA";
    } else {
      // read rows, dropping alpha
      if (color_type == PNG_COLOR_TYPE_RGBA) png_set_strip_alpha(png);
      png_read_update_info(png, info);
      image = RgbImage(static_cast<int>(png_get_image_width(png, info)),
                       static_cast<int>(png_get_image_height(png, info)));
      for (int y = 0; y < image.height; ++y) png_read_row(png, image.row(y), nullptr);
      png_read_end(png, nullptr);
      problem.clear();
    }
  }
  png_destroy_read_struct(png ? &png : nullptr, info ? &info : nullptr, nullptr);
  if (!problem.empty()) throw RenderError(RenderErrorKind::kBadInput, "cannot read " + path + ": " + problem);
  return image;
}

}  // namespace odori
