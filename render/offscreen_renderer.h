// OffscreenRenderer: draws one frame of a scene into memory. Owns one OSMesa
// context, MuJoCo's GL resources (mjrContext) and its abstract scene; used
// from one thread at a time (the thread that created it, or after
// MakeCurrent()).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "render/overlay.h"
#include "render/rgb_image.h"
#include "render/scene_model.h"
#include "render/skeleton_geoms.h"

namespace odori {

struct FrameContent {
  Eigen::VectorXd qpos;             // the simulated robot, full qpos of the scene
  Eigen::VectorXd ghost_qpos;       // the commanded pose; empty = no ghost
  std::vector<Segment> skeleton;    // human segments in the world [m]; may be empty
  std::vector<int> contact_bodies;  // body ids of the scene drawn red (a self-contact stop); may be empty
  OverlayText overlay;
};

inline constexpr int kExtraSceneGeoms = 512;  // room for skeleton capsules beyond 2x the model's geoms

class OffscreenRenderer {
 public:
  // Creates the context (current on the calling thread), checks that the
  // off-screen buffer is really in use and that width x height fits it.
  // `scene` must outlive the renderer. @throws RenderError: kBadInput for a
  // size the buffer cannot hold or an unknown camera, kInternal otherwise.
  OffscreenRenderer(const SceneModel& scene, int width, int height, int camera_id);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Binds this renderer's context to the calling thread.
  void MakeCurrent();

  // Draws `content` from the renderer's camera into `image` (resized to
  // width x height, rows top-down). @throws RenderError on a wrong qpos size.
  void Render(const FrameContent& content, RgbImage* image);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace odori
