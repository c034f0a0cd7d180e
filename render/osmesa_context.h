// OsMesaContext: one headless OpenGL context from OSMesa (Mesa's software
// rasterizer, llvmpipe), no display or GPU needed. libOSMesa only, never
// libGL: MuJoCo loads its GL entry points through OSMesaGetProcAddress when
// libOSMesa is in the process, and direct gl* calls bind to libOSMesa too.
#pragma once

#include <cstdint>
#include <vector>

struct osmesa_context;

namespace odori {

class OsMesaContext {
 public:
  // Creates an RGBA context with a 24-bit depth and 8-bit stencil buffer and
  // makes it current on the calling thread with a width x height buffer [px].
  // @throws RenderError when OSMesa cannot create or bind the context.
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  // Makes the context current on the calling thread. @throws RenderError.
  void MakeCurrent();
  // The same without throwing (destructors); false on failure.
  bool TryMakeCurrent() noexcept;

  // GL_MAX_RENDERBUFFER_SIZE of the current context [px].
  static int MaxRenderbufferSize();

 private:
  osmesa_context* context_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  std::vector<uint8_t> buffer_;  // the window buffer OSMesa binds (drawing goes to MuJoCo's FBO)
};

}  // namespace odori
