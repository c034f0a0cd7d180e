#include "render/offscreen_renderer.h"

#include <mujoco/mujoco.h>

#include <cstring>
#include <mutex>
#include <string>

#include "render/contact_highlight.h"
#include "render/ghost_geoms.h"
#include "render/osmesa_context.h"
#include "render/render_error.h"

namespace odori {
namespace {

// MuJoCo loads its GL function pointers when the first context is made;
// creating contexts one at a time keeps that single-threaded.
std::mutex& ContextCreationMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

struct OffscreenRenderer::Impl {
  const mjModel* m = nullptr;
  mjData* data = nullptr;
  mjData* ghost = nullptr;
  mjvScene scene;
  mjvOption option;
  mjvCamera camera;
  mjrContext context;
  std::unique_ptr<OsMesaContext> gl;
  std::vector<uint8_t> bottom_up;  // mjr_readPixels output, rows bottom-up
  bool context_made = false;

  ~Impl() {
    // GL resources are freed in their own context
    if (context_made && gl && gl->TryMakeCurrent()) mjr_freeContext(&context);
    mjv_freeScene(&scene);
    if (ghost) mj_deleteData(ghost);
    if (data) mj_deleteData(data);
  }
};

OffscreenRenderer::OffscreenRenderer(const SceneModel& scene, int width, int height, int camera_id)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  Impl& r = *impl_;
  r.m = scene.model();
  mjv_defaultScene(&r.scene);
  mjv_defaultOption(&r.option);
  mjv_defaultCamera(&r.camera);
  mjr_defaultContext(&r.context);
  if (camera_id < 0 || camera_id >= r.m->ncam) {
    throw RenderError(RenderErrorKind::kBadInput,
                      "camera id " + std::to_string(camera_id) + " is not a camera of " + scene.origin());
  }
  r.camera.type = mjCAMERA_FIXED;
  r.camera.fixedcamid = camera_id;
  r.data = mj_makeData(r.m);
  r.ghost = mj_makeData(r.m);
  if (r.data == nullptr || r.ghost == nullptr)
    throw RenderError("cannot allocate mjData for " + scene.origin());
  mjv_makeScene(r.m, &r.scene, 2 * r.m->ngeom + kExtraSceneGeoms);
  r.scene.flags[mjRND_SHADOW] = scene.settings().shadows ? 1 : 0;
  r.scene.flags[mjRND_REFLECTION] = scene.settings().reflections ? 1 : 0;
  r.scene.flags[mjRND_SKYBOX] = scene.settings().skybox ? 1 : 0;

  std::lock_guard<std::mutex> lock(ContextCreationMutex());
  // GL context first, then check the size against its limit (a bigger
  // off-screen buffer would make mjr_makeContext abort the process)
  r.gl = std::make_unique<OsMesaContext>(width, height);
  const int max_size = OsMesaContext::MaxRenderbufferSize();
  if (width < 1 || height < 1 || width > max_size || height > max_size ||
      r.m->vis.global.offwidth > max_size || r.m->vis.global.offheight > max_size) {
    throw RenderError(RenderErrorKind::kBadInput, "render.width x render.height = " + std::to_string(width) +
                                                      "x" + std::to_string(height) + " (off-screen buffer " +
                                                      std::to_string(r.m->vis.global.offwidth) + "x" +
                                                      std::to_string(r.m->vis.global.offheight) +
                                                      ") must be within 1.." + std::to_string(max_size) +
                                                      " px per side (OSMesa's limit)");
  }
  mjr_makeContext(r.m, &r.context, mjFONTSCALE_150);
  r.context_made = true;

  // draw into MuJoCo's off-screen framebuffer, and make sure it is really used
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  if (r.context.currentBuffer != mjFB_OFFSCREEN) {
    throw RenderError(
        "MuJoCo's off-screen framebuffer is not in use after mjr_setBuffer(mjFB_OFFSCREEN) "
        "(OSMesa without framebuffer objects?)");
  }
  if (r.context.offWidth < width || r.context.offHeight < height) {
    throw RenderError("MuJoCo's off-screen buffer is " + std::to_string(r.context.offWidth) + "x" +
                      std::to_string(r.context.offHeight) + " px, smaller than the frame " +
                      std::to_string(width) + "x" + std::to_string(height));
  }
  r.bottom_up.resize(static_cast<size_t>(width) * height * 3);
}

OffscreenRenderer::~OffscreenRenderer() = default;

void OffscreenRenderer::MakeCurrent() {
  impl_->gl->MakeCurrent();
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->context);
}

void OffscreenRenderer::Render(const FrameContent& content, RgbImage* image) {
  Impl& r = *impl_;
  const mjModel* m = r.m;
  if (content.qpos.size() != m->nq ||
      (content.ghost_qpos.size() != 0 && content.ghost_qpos.size() != m->nq)) {
    throw RenderError("frame qpos has " + std::to_string(content.qpos.size()) + " values (ghost " +
                      std::to_string(content.ghost_qpos.size()) +
                      "), the scene needs nq = " + std::to_string(m->nq));
  }

  // the simulated robot: positions, cameras and lights
  std::memcpy(r.data->qpos, content.qpos.data(), sizeof(mjtNum) * m->nq);
  mj_kinematics(m, r.data);
  mj_camlight(m, r.data);
  mjv_updateScene(m, r.data, &r.option, nullptr, &r.camera, mjCAT_ALL, &r.scene);
  // the links of a self-contact, before the ghost copies are added
  HighlightBodies(m, content.contact_bodies, &r.scene);

  // the commanded pose as a translucent ghost
  if (content.ghost_qpos.size() != 0) {
    std::memcpy(r.ghost->qpos, content.ghost_qpos.data(), sizeof(mjtNum) * m->nq);
    mj_kinematics(m, r.ghost);
    AddGhostGeoms(m, r.data, r.ghost, &r.option, &r.scene);
  }
  // the human skeleton
  AddSkeletonGeoms(content.skeleton, &r.scene);

  // draw, write the text, read back
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &r.scene, &r.context);
  DrawOverlay(content.overlay, width_, height_, &r.context);
  mjr_readPixels(r.bottom_up.data(), nullptr, viewport, &r.context);

  // OpenGL rows are bottom-up
  if (image->width != width_ || image->height != height_) *image = RgbImage(width_, height_);
  const size_t row_bytes = static_cast<size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y) {
    std::memcpy(image->row(y), r.bottom_up.data() + static_cast<size_t>(height_ - 1 - y) * row_bytes,
                row_bytes);
  }
}

}  // namespace odori
