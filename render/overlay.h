// Overlay: the text drawn over each frame (time, clip, verdict and, from the
// stop on, which joint stopped), as plain strings and drawn by mjr_overlay.
#pragma once

#include <optional>
#include <string>

struct mjrContext_;
typedef struct mjrContext_ mjrContext;

namespace odori {

struct OverlayText {
  std::string labels;       // left column, one item per line
  std::string values;       // right column, same lines
  std::string stop_banner;  // bottom-left alert after a stop (may be two lines), else empty
};

// Text for a frame at `time_s` [s]. When `stop_time_s` is set and time_s is
// at or after it, the banner names the stop and its time: the two links of a
// self-contact when `contact_body1` is not empty, else `stop_joint` (a
// simulator failure when that is empty too).
OverlayText MakeOverlayText(double time_s, const std::string& clip_name, const std::string& verdict,
                            std::optional<double> stop_time_s, const std::string& stop_joint,
                            const std::string& contact_body1 = "", const std::string& contact_body2 = "");

// Draws `text` into the current buffer (the off-screen one) of `context`,
// over a viewport of width x height px.
void DrawOverlay(const OverlayText& text, int width, int height, const mjrContext* context);

}  // namespace odori
