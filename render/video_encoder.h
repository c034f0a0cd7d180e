// VideoEncoder: raw RGB frames piped to the `ffmpeg` program, written as an
// H.264 (libx264, yuv420p) MP4. The file appears only when complete.
#pragma once

#include <sys/types.h>

#include <string>

#include "render/rgb_image.h"

namespace odori {

struct VideoOptions {
  std::string ffmpeg_program = "ffmpeg";  // on PATH unless it contains '/'
  int width = 640;                        // [px], even
  int height = 480;                       // [px], even
  double fps = 30.0;                      // [frames/s], > 0
  std::string x264_preset = "veryfast";
  int x264_crf = 20;
};

class VideoEncoder {
 public:
  // Starts ffmpeg writing `path` + ".partial". @throws RenderError when the
  // program cannot be started (names it and the OS error).
  VideoEncoder(const std::string& path, const VideoOptions& options);
  // Without Finish(): stops ffmpeg and removes the partial file.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Sends one frame (width x height). @throws RenderError if ffmpeg has
  // stopped reading (carries its last error lines); the encoder is then dead.
  void AddFrame(const RgbImage& frame);
  // Closes the input, waits for ffmpeg, checks its exit status and renames
  // the partial file to `path`. @throws RenderError on any failure (nothing
  // is left at `path` or the partial name).
  void Finish();

  int frames() const { return frames_; }

 private:
  void Abort();
  std::string FailureMessage(const std::string& what);

  std::string path_;
  std::string partial_;
  std::string log_path_;
  VideoOptions options_;
  int fd_ = -1;  // our end of the socket ffmpeg reads as stdin
  pid_t pid_ = -1;
  int frames_ = 0;
};

}  // namespace odori
