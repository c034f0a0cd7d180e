#include "render/osmesa_context.h"

#include <GL/osmesa.h>

#include <string>

#include "render/render_error.h"

namespace odori {

OsMesaContext::OsMesaContext(int width, int height) : width_(width), height_(height) {
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (context_ == nullptr) {
    throw RenderError(
        "OSMesa could not create an RGBA context (24-bit depth, 8-bit stencil); is libOSMesa "
        "(Debian libosmesa6) installed and working?");
  }
  buffer_.assign(static_cast<size_t>(width) * height * 4, 0);
  MakeCurrent();
}

OsMesaContext::~OsMesaContext() {
  if (context_ != nullptr) OSMesaDestroyContext(context_);
}

bool OsMesaContext::TryMakeCurrent() noexcept {
  return OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_) == GL_TRUE;
}

void OsMesaContext::MakeCurrent() {
  if (!TryMakeCurrent()) {
    throw RenderError("OSMesa could not make its context current with a " + std::to_string(width_) + "x" +
                      std::to_string(height_) + " px buffer");
  }
}

int OsMesaContext::MaxRenderbufferSize() {
  GLint size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &size);
  return size;
}

}  // namespace odori
