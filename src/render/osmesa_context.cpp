#include "render/osmesa_context.hpp"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

namespace swarmnav::render {

OsmesaContext::OsmesaContext(int width, int height)
    : width_(width), height_(height), buffer_(static_cast<std::size_t>(width) * height * 4) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
    throw std::runtime_error("render: image size " + std::to_string(width) + "x" + std::to_string(height) +
                             " outside 1..8192");
  // llvmpipe is deterministic; Mesa reads the driver from the environment once, when the
  // first context of the process is made, so it is pinned once, before that
  static std::once_flag pinned;
  std::call_once(pinned, [] { setenv("GALLIUM_DRIVER", "llvmpipe", 1); });
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!context_) throw std::runtime_error("render: OSMesa could not create a context");
  try {
    make_current();
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (!renderer || !std::strstr(renderer, "llvmpipe"))
      throw std::runtime_error(std::string("render: OSMesa's driver is ") + (renderer ? renderer : "unknown") +
                               ", not llvmpipe (its pixels would differ)");
  } catch (...) {
    OSMesaDestroyContext(context_);
    throw;
  }
}

OsmesaContext::~OsmesaContext() { OSMesaDestroyContext(context_); }

void OsmesaContext::make_current() {
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("render: OSMesa could not make its context current");
}

Image OsmesaContext::read() {
  make_current();
  glFinish();
  Image out(width_, height_);
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* row = buffer_.data() + static_cast<std::size_t>(height_ - 1 - y) * width_ * 4;
    for (int x = 0; x < width_; ++x) out.set(x, y, {row[x * 4], row[x * 4 + 1], row[x * 4 + 2]});
  }
  return out;
}

}  // namespace swarmnav::render
