// RenderError: rendering failed (no OSMesa, ffmpeg failing, unknown camera).
// kind() says which exit status applies; no half-written video is left.
#pragma once

#include <string>

#include "base/error.h"

namespace odori {

enum class RenderErrorKind {
  kInternal,  // the machine cannot render or encode (OSMesa, ffmpeg, disk): exit 3
  kBadInput,  // the config or the input is wrong (camera, size, shapes): exit 2
};

class RenderError : public Error {
 public:
  explicit RenderError(const std::string& message) : RenderError(RenderErrorKind::kInternal, message) {}
  RenderError(RenderErrorKind kind, const std::string& message)
      : Error(kind == RenderErrorKind::kBadInput ? kExitBadInput : kExitInternal,
              kind == RenderErrorKind::kBadInput ? "render config error"
                                                 : "internal error (render: the OSMesa context, ffmpeg or the disk failed)",
              message),
        kind_(kind) {}
  RenderErrorKind kind() const { return kind_; }

 private:
  RenderErrorKind kind_;
};

}  // namespace odori
