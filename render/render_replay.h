// RenderReplay: a finished replay drawn off-screen (OSMesa + MuJoCo's
// renderer) to PNG frames, video.mp4 and contact_sheet.png.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "render/render_error.h"

namespace odori {

struct RenderOptions {
  int width = 640;
  int height = 480;
  double fps = 30.0;
  std::string camera = "front";  // a named camera of the scene
  bool draw_skeleton = true;     // the retargeted human as thin capsules
  bool write_frames = true;      // frames/000000.png ...
  bool write_video = true;       // video.mp4 (H.264, yuv420p)
  double max_duration_s = -1.0;  // render only the first seconds; < 0 = all
  // Added by render/: speed and encoding settings (render/README.md).
  bool write_contact_sheet = true;  // contact_sheet.png, a grid of evenly spaced frames
  int offscreen_samples = 0;        // multisampling of the off-screen buffer (MuJoCo default 4)
  int shadow_size = 1024;           // shadow map size [px] (MuJoCo default 4096)
  // Off by default for speed (render/README.md has the measurements): on
  // llvmpipe shadows cost about +20 ms of CPU per 640x480 frame, the floor's
  // reflection about +6 ms.
  bool shadows = false;      // shadow-casting lights of the scene
  bool reflections = false;  // reflective materials (the stage floor)
  int threads = 2;           // render contexts at most (one per 30 frames), each draws every threads-th frame
  std::string ffmpeg_program = "ffmpeg";  // looked up on PATH unless it has a '/'
  std::string x264_preset = "veryfast";   // libx264 speed/size trade-off
  int x264_crf = 20;                      // libx264 constant quality (0 lossless .. 51)
  int png_compression = 1;                // zlib level of the frame PNGs (0..9)
};

struct RenderInput {
  std::string scene_path;  // scenes/stage.xml (includes the model)
  std::string clip_name;
  std::string verdict;                   // "pass" / "fail"
  std::vector<std::string> joint_names;  // columns of the matrices below
  Eigen::VectorXd time_s;                // control samples [s]
  Eigen::MatrixXd actual;                // simulated joint angles [rad]
  Eigen::MatrixXd commanded;             // the reference (ghost) [rad]; empty = no ghost
  std::optional<double> stop_time_s;     // servo or self-contact stop, if any
  std::string stop_joint;
  // a self-contact stop: the two bodies that touched, drawn red from the stop
  // on (names of the scene's bodies); empty for a servo stop
  std::string stop_body1, stop_body2;
  // optional human skeleton: per sample, segment endpoints in the world [m]
  std::vector<std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>> skeleton;
};

struct RenderStats {
  int frames = 0;
  double seconds = 0.0;  // wall time
  double frames_per_second = 0.0;
  int threads = 0;  // render threads used
};

// Draws each frame at t = t0 + k / fps (t0 = input.time_s(0)) up to the last
// sample, or, after a stop, up to stop_time_s + 1 s (the pose at the stop held).
// From a self-contact stop on (stop_body1/2 set), the geoms of those two
// bodies are drawn red (render/contact_highlight.h) and the banner names them.
// Then writes into out_dir (which must exist): frames/000000.png ... (the
// folder is replaced as a whole), video.mp4 and contact_sheet.png. Each file
// appears only when complete (temporary names, then rename). Deterministic:
// the same input and options give byte-identical PNGs, whatever `threads`.
// @throws RenderError (kind() says bad input or internal); nothing partial is
// left behind.
RenderStats RenderReplay(const RenderInput& input, const RenderOptions& options, const std::string& out_dir);

}  // namespace odori
