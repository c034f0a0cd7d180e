// The `odori retarget`, `odori render` and `odori model-info` commands (the CLI parses, these do
// the work). Errors are exceptions mapped to exit codes by the CLI.
#pragma once

#include <optional>
#include <ostream>
#include <string>

namespace odori {

struct RetargetCommandOptions {
  std::string clip;                  // a BVH file or builtin:demo
  std::string out_dir;               // created when missing
  std::optional<double> trim_s;      // lead-in dropped [s]
  std::optional<std::string> model;  // default: <source root>/models/hrp2_upper.xml
};

// Writes out_dir/reference_raw.csv and out_dir/retarget.json; returns the
// number of samples. @throws MotionInputError / ModelError (bad input).
int RunRetargetCommand(const RetargetCommandOptions& options);

struct RenderCommandOptions {
  std::string results_dir;            // a finished `odori run` directory
  std::optional<std::string> camera;  // overrides render.camera
  std::optional<int> width, height;   // override render.width/height [px]
};

// Re-renders a finished run from its config.resolved.yaml, replay.csv and
// summary.json (no refit): frames/, video.mp4, contact_sheet.png replaced.
// Returns the frame count. @throws ConfigError / CsvError (bad results
// directory), RenderError.
int RunRenderCommand(const RenderCommandOptions& options);

// Prints the joint table of the MJCF model at `model_path` (names, ranges,
// velocity and effort limits, gains) to `out`. @throws ModelError.
void RunModelInfoCommand(const std::string& model_path, std::ostream& out);

}  // namespace odori
