#include "render/png_writer.h"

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

void WritePng(const std::string& path, const RgbImage& image, int compression) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<size_t>(image.width) * image.height * 3) {
    throw RenderError("cannot write " + path + ": image of " + std::to_string(image.width) + "x" +
                      std::to_string(image.height) + " px has " + std::to_string(image.pixels.size()) +
                      " bytes, expected width*height*3");
  }
  const std::string partial = path + ".partial";
  bool ok = false;
  {
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(partial.c_str(), "wb"));
    if (!file) throw RenderError("cannot write " + path + ": cannot open " + partial + " for writing");

    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (png && info && setjmp(png_jmpbuf(png)) == 0) {
      // plain 8-bit RGB, no time or text chunks: bytes depend on pixels only
      png_init_io(png, file.get());
      png_set_compression_level(png, compression);
      png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
      png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                   PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
      png_write_info(png, info);
      for (int y = 0; y < image.height; ++y) png_write_row(png, const_cast<png_bytep>(image.row(y)));
      png_write_end(png, nullptr);
      ok = std::fflush(file.get()) == 0 && !std::ferror(file.get());
    }
    png_destroy_write_struct(png ? &png : nullptr, info ? &info : nullptr);
    if (std::fclose(file.release()) != 0) ok = false;
  }
  if (!ok || std::rename(partial.c_str(), path.c_str()) != 0) {
    std::remove(partial.c_str());
    throw RenderError("cannot write " + path + ": libpng or the file system failed (disk full?)");
  }
}

}  // namespace odori
