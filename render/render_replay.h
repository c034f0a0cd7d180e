// RenderReplay: a finished replay drawn off-screen (OSMesa + MuJoCo's
// renderer) to PNG frames, video.mp4 and contact_sheet.png.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace odori {

// Rendering failed (no OSMesa, ffmpeg failing, unknown camera). Exit 3 (or 2
// for an unknown camera, which is bad config); no half-written video is left.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RenderOptions {
  int width = 640;
  int height = 480;
  double fps = 30.0;
  std::string camera = "front";  // a named camera of the scene
  bool draw_skeleton = true;     // the retargeted human as thin capsules
  bool write_frames = true;      // frames/000000.png ...
  bool write_video = true;       // video.mp4 (H.264, yuv420p)
  double max_duration_s = -1.0;  // render only the first seconds; < 0 = all
};

struct RenderInput {
  std::string scene_path;                // scenes/stage.xml (includes the model)
  std::string clip_name;
  std::string verdict;                   // "pass" / "fail"
  std::vector<std::string> joint_names;  // columns of the matrices below
  Eigen::VectorXd time_s;                // control samples [s]
  Eigen::MatrixXd actual;                // simulated joint angles [rad]
  Eigen::MatrixXd commanded;             // the reference (ghost) [rad]
  std::optional<double> stop_time_s;     // servo stop, if any
  std::string stop_joint;
  // optional human skeleton: per sample, segment endpoints in the world [m]
  std::vector<std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>> skeleton;
};

struct RenderStats {
  int frames = 0;
  double seconds = 0.0;           // wall time
  double frames_per_second = 0.0;
};

// Writes into out_dir (which must exist). @throws RenderError.
RenderStats RenderReplay(const RenderInput& input, const RenderOptions& options, const std::string& out_dir);

}  // namespace odori
