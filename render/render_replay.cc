#include "render/render_replay.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>

#include "render/contact_sheet.h"
#include "render/frame_schedule.h"
#include "render/offscreen_renderer.h"
#include "render/overlay.h"
#include "render/png_writer.h"
#include "render/scene_model.h"
#include "render/video_encoder.h"

namespace odori {
namespace {

namespace fs = std::filesystem;

constexpr int kMinSidePx = 16;     // smallest frame side [px]
constexpr int kMaxSidePx = 16384;  // OSMesa's largest buffer side [px]
constexpr int kMaxThreads = 16;
constexpr int kFramesInFlight = 8;  // rendered frames waiting for the encoder, at most
// A context costs about as much to set up (textures, fonts, shader
// compilation: ~0.35 s of CPU on llvmpipe) as drawing ~20 frames, so each
// extra render thread needs this many frames to pay off.
constexpr int kMinFramesPerThread = 30;
constexpr int kContactSheetCompression = 6;

RenderError BadInput(const std::string& message) { return RenderError(RenderErrorKind::kBadInput, message); }

// Every rule on options and input, checked before any file is touched.
void Validate(const RenderInput& input, const RenderOptions& options, const std::string& out_dir) {
  const auto side_ok = [](int v) { return v >= kMinSidePx && v <= kMaxSidePx && v % 2 == 0; };
  if (!side_ok(options.width) || !side_ok(options.height)) {
    throw BadInput("render.width x render.height = " + std::to_string(options.width) + "x" +
                   std::to_string(options.height) + " must be even and within " + std::to_string(kMinSidePx) +
                   ".." + std::to_string(kMaxSidePx) + " px (H.264 yuv420p needs even sides)");
  }
  if (!(options.fps > 0.0) || !std::isfinite(options.fps)) {
    throw BadInput("render.fps = " + std::to_string(options.fps) + " must be a positive number");
  }
  if (options.threads < 1 || options.threads > kMaxThreads) {
    throw BadInput("render.threads = " + std::to_string(options.threads) + " must be in 1.." +
                   std::to_string(kMaxThreads));
  }
  if (options.png_compression < 0 || options.png_compression > 9) {
    throw BadInput("render.png_compression = " + std::to_string(options.png_compression) +
                   " must be in 0..9");
  }
  if (options.x264_crf < 0 || options.x264_crf > 51) {
    throw BadInput("render.x264_crf = " + std::to_string(options.x264_crf) + " must be in 0..51");
  }
  if (options.offscreen_samples < 0 || options.shadow_size < 1) {
    throw BadInput("render.offscreen_samples = " + std::to_string(options.offscreen_samples) +
                   " must be >= 0 and render.shadow_size = " + std::to_string(options.shadow_size) + " >= 1");
  }
  if (!fs::is_directory(out_dir)) throw BadInput("render output directory " + out_dir + " does not exist");

  // the replay's matrices agree with its time axis and joint names
  const Eigen::Index n = input.time_s.size();
  if (n == 0)
    throw BadInput("render input of clip '" + input.clip_name + "' has no samples (time_s is empty)");
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(input.time_s(i)) || (i > 0 && !(input.time_s(i) > input.time_s(i - 1)))) {
      throw BadInput("render input time_s(" + std::to_string(i) + ") = " + std::to_string(input.time_s(i)) +
                     " must be finite and greater than the sample before");
    }
  }
  const auto check_matrix = [&](const Eigen::MatrixXd& mat, const std::string& name) {
    if (mat.rows() != n || mat.cols() != static_cast<Eigen::Index>(input.joint_names.size())) {
      throw BadInput("render input " + name + " is " + std::to_string(mat.rows()) + "x" +
                     std::to_string(mat.cols()) + ", expected " + std::to_string(n) + " samples x " +
                     std::to_string(input.joint_names.size()) + " joints");
    }
    if (!mat.allFinite()) throw BadInput("render input " + name + " has a non-finite angle");
  };
  check_matrix(input.actual, "actual");
  if (input.commanded.size() != 0) check_matrix(input.commanded, "commanded");
  if (!input.skeleton.empty() && static_cast<Eigen::Index>(input.skeleton.size()) != n) {
    throw BadInput("render input skeleton has " + std::to_string(input.skeleton.size()) +
                   " samples, expected " + std::to_string(n) + " (one per time_s) or none");
  }
  if (input.stop_time_s && !std::isfinite(*input.stop_time_s))
    throw BadInput("render input stop_time_s is not finite");
  if (input.stop_body1.empty() != input.stop_body2.empty() ||
      (!input.stop_body1.empty() && !input.stop_time_s))
    throw BadInput("render input self-contact '" + input.stop_body1 + "'-'" + input.stop_body2 +
                   "' needs both bodies and a stop_time_s");
}

Eigen::VectorXd Interpolate(const Eigen::MatrixXd& rows, const FrameSample& f) {
  if (f.next == f.sample || f.weight == 0.0) return rows.row(f.sample).transpose();
  return ((1.0 - f.weight) * rows.row(f.sample) + f.weight * rows.row(f.next)).transpose();
}

// Everything one frame shows, from the replay at the frame's instant.
FrameContent MakeFrameContent(const RenderInput& input, const RenderOptions& options, const SceneModel& scene,
                              const std::vector<int>& addresses, const std::vector<int>& contact_bodies,
                              const FrameSample& f) {
  FrameContent content;
  content.qpos = scene.Qpos(addresses, Interpolate(input.actual, f));
  if (input.commanded.size() != 0)
    content.ghost_qpos = scene.Qpos(addresses, Interpolate(input.commanded, f));
  if (options.draw_skeleton && !input.skeleton.empty()) {
    const auto& a = input.skeleton[f.sample];
    const auto& b = input.skeleton[f.next];
    const bool blend = f.next != f.sample && a.size() == b.size();
    for (size_t s = 0; s < a.size(); ++s) {
      content.skeleton.push_back(blend ? Segment((1.0 - f.weight) * a[s].first + f.weight * b[s].first,
                                                 (1.0 - f.weight) * a[s].second + f.weight * b[s].second)
                                       : a[s]);
    }
  }
  if (f.after_stop) content.contact_bodies = contact_bodies;
  content.overlay = MakeOverlayText(f.time_s, input.clip_name, input.verdict, input.stop_time_s,
                                    input.stop_joint, input.stop_body1, input.stop_body2);
  return content;
}

std::string FrameFileName(int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.png", index);
  return name;
}

// Frames handed from the render threads to the encoding thread, in order.
struct FrameQueue {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<RgbImage> slots = std::vector<RgbImage>(kFramesInFlight);
  std::vector<int> slot_frame = std::vector<int>(kFramesInFlight, -1);
  int next_to_consume = 0;
  bool abort = false;
  std::exception_ptr error;

  void Fail(std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!error) error = e;
    abort = true;
    changed.notify_all();
  }
};

}  // namespace

RenderStats RenderReplay(const RenderInput& input, const RenderOptions& options, const std::string& out_dir) {
  const auto start = std::chrono::steady_clock::now();
  Validate(input, options, out_dir);

  // the scene, its camera and joints: bad config fails before any output
  SceneSettings settings;
  settings.width = options.width;
  settings.height = options.height;
  settings.offscreen_samples = options.offscreen_samples;
  settings.shadow_size = options.shadow_size;
  settings.shadows = options.shadows;
  settings.reflections = options.reflections;
  const SceneModel scene = SceneModel::Load(input.scene_path, settings);
  const int camera_id = scene.CameraId(options.camera);
  const std::vector<int> addresses = scene.QposAddresses(input.joint_names);
  std::vector<int> contact_bodies;
  if (!input.stop_body1.empty())
    contact_bodies = {scene.BodyId(input.stop_body1), scene.BodyId(input.stop_body2)};

  const FrameSchedule schedule =
      MakeFrameSchedule(input.time_s, input.stop_time_s, options.fps, options.max_duration_s);
  const int num_frames = static_cast<int>(schedule.frames.size());
  if (num_frames < 1) {
    throw BadInput("render.max_duration_s = " + std::to_string(options.max_duration_s) +
                   " leaves no frame to draw");
  }
  const std::vector<int> sheet_frames =
      options.write_contact_sheet ? EvenlySpacedFrames(num_frames, kContactSheetColumns * kContactSheetRows)
                                  : std::vector<int>();

  // outputs go to temporary names until complete
  const fs::path out(out_dir);
  const fs::path frames_dir = out / "frames";
  const fs::path frames_partial = out / "frames.partial";
  std::error_code ignored;
  struct Cleanup {
    fs::path dir;
    bool armed = false;
    ~Cleanup() {
      std::error_code e;
      if (armed) fs::remove_all(dir, e);
    }
  } frames_cleanup{frames_partial, false};
  if (options.write_frames) {
    fs::remove_all(frames_partial, ignored);
    if (!fs::create_directory(frames_partial, ignored)) {
      throw RenderError("cannot create " + frames_partial.string() + ": " + ignored.message());
    }
    frames_cleanup.armed = true;
  }
  std::unique_ptr<VideoEncoder> encoder;
  if (options.write_video) {
    VideoOptions video;
    video.ffmpeg_program = options.ffmpeg_program;
    video.width = options.width;
    video.height = options.height;
    video.fps = options.fps;
    video.x264_preset = options.x264_preset;
    video.x264_crf = options.x264_crf;
    encoder = std::make_unique<VideoEncoder>((out / "video.mp4").string(), video);
  }

  // render threads: thread w draws frames w, w + threads, ... with its own context
  FrameQueue queue;
  const int num_threads = std::clamp(num_frames / kMinFramesPerThread, 1, options.threads);
  std::vector<std::thread> workers;
  struct Joiner {
    FrameQueue& queue;
    std::vector<std::thread>& threads;
    ~Joiner() {
      {
        std::lock_guard<std::mutex> lock(queue.mutex);
        queue.abort = true;
        queue.changed.notify_all();
      }
      for (std::thread& t : threads)
        if (t.joinable()) t.join();
    }
  } joiner{queue, workers};
  for (int w = 0; w < num_threads; ++w) {
    workers.emplace_back([&, w] {
      try {
        OffscreenRenderer renderer(scene, options.width, options.height, camera_id);
        RgbImage image;
        for (int k = w; k < num_frames; k += num_threads) {
          {
            // wait for a free slot
            std::unique_lock<std::mutex> lock(queue.mutex);
            queue.changed.wait(lock,
                               [&] { return queue.abort || k < queue.next_to_consume + kFramesInFlight; });
            if (queue.abort) return;
          }
          renderer.Render(
              MakeFrameContent(input, options, scene, addresses, contact_bodies, schedule.frames[k]), &image);
          if (options.write_frames)
            WritePng((frames_partial / FrameFileName(k)).string(), image, options.png_compression);
          std::lock_guard<std::mutex> lock(queue.mutex);
          std::swap(queue.slots[k % kFramesInFlight], image);
          queue.slot_frame[k % kFramesInFlight] = k;
          queue.changed.notify_all();
        }
      } catch (...) {
        queue.Fail(std::current_exception());
      }
    });
  }

  // this thread: frames in order to the encoder and the contact sheet
  std::vector<RgbImage> sheet;
  size_t next_sheet = 0;
  RgbImage frame;
  for (int k = 0; k < num_frames; ++k) {
    {
      std::unique_lock<std::mutex> lock(queue.mutex);
      queue.changed.wait(lock, [&] { return queue.error || queue.slot_frame[k % kFramesInFlight] == k; });
      if (queue.error) std::rethrow_exception(queue.error);
      std::swap(frame, queue.slots[k % kFramesInFlight]);
      queue.next_to_consume = k + 1;
      queue.changed.notify_all();
    }
    if (encoder) encoder->AddFrame(frame);
    if (next_sheet < sheet_frames.size() && sheet_frames[next_sheet] == k) {
      sheet.push_back(frame);
      ++next_sheet;
    }
  }
  for (std::thread& t : workers) t.join();
  if (queue.error) std::rethrow_exception(queue.error);

  // finish: the video, the frames folder, the contact sheet
  if (encoder) encoder->Finish();
  if (options.write_frames) {
    fs::remove_all(frames_dir, ignored);
    fs::rename(frames_partial, frames_dir, ignored);
    if (ignored)
      throw RenderError("cannot rename " + frames_partial.string() + " to " + frames_dir.string() + ": " +
                        ignored.message());
    frames_cleanup.armed = false;
  }
  if (!sheet.empty()) {
    WritePng((out / "contact_sheet.png").string(),
             MakeContactSheet(sheet, kContactSheetColumns, kContactSheetShrink), kContactSheetCompression);
  }

  RenderStats stats;
  stats.frames = num_frames;
  stats.threads = num_threads;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stats.frames_per_second = stats.seconds > 0.0 ? num_frames / stats.seconds : 0.0;
  return stats;
}

}  // namespace odori
