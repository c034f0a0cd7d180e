#include "render/overlay.h"

#include <mujoco/mujoco.h>

#include <cstdio>

namespace odori {

OverlayText MakeOverlayText(double time_s, const std::string& clip_name, const std::string& verdict,
                            std::optional<double> stop_time_s, const std::string& stop_joint,
                            const std::string& contact_body1, const std::string& contact_body2) {
  OverlayText text;
  char time_text[32];
  std::snprintf(time_text, sizeof(time_text), "%.2f s", time_s);
  text.labels = "time\nclip\nverdict";
  text.values = std::string(time_text) + "\n" + (clip_name.empty() ? "-" : clip_name) + "\n" +
                (verdict.empty() ? "-" : verdict);
  // from the stop on, say what stopped it and when
  if (stop_time_s && time_s >= *stop_time_s) {
    char stop_text[256];
    if (!contact_body1.empty()) {
      // two short lines: the banner must fit 320 px frames (--quick)
      std::snprintf(stop_text, sizeof(stop_text), "SELF-CONTACT at %.3f s\n%s-%s", *stop_time_s,
                    contact_body1.c_str(), contact_body2.c_str());
    } else {
      std::snprintf(stop_text, sizeof(stop_text), "SERVO STOP: %s at %.3f s",
                    stop_joint.empty() ? "simulator failure" : stop_joint.c_str(), *stop_time_s);
    }
    text.stop_banner = stop_text;
  }
  return text;
}

void DrawOverlay(const OverlayText& text, int width, int height, const mjrContext* context) {
  const mjrRect viewport = {0, 0, width, height};
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, text.labels.c_str(), text.values.c_str(), context);
  if (!text.stop_banner.empty()) {
    mjr_overlay(mjFONT_SHADOW, mjGRID_BOTTOMLEFT, viewport, text.stop_banner.c_str(), nullptr, context);
  }
}

}  // namespace odori
