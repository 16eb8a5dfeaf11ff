// OsmesaContext: an off-screen GL context and its colour buffer (no display, no GPU). RAII:
// the context lives as long as the object. Link OSMesa alone: with libGL beside it every GL
// call silently becomes a no-op. The driver is pinned to llvmpipe (softpipe draws other bytes).
#pragma once

#include <cstdint>
#include <vector>

#include "render/image.hpp"

struct osmesa_context;

namespace swarmnav::render {

class OsmesaContext {
 public:
  // a context drawing into a width x height RGBA buffer, with a depth buffer; throws
  // std::runtime_error if OSMesa cannot make one
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // makes this context current on the calling thread (every draw call needs it)
  void make_current();
  int width() const { return width_; }
  int height() const { return height_; }
  // the finished frame, row 0 on top (OSMesa's row 0 is the bottom row: flipped here)
  Image read();

 private:
  int width_, height_;
  std::vector<std::uint8_t> buffer_;
  osmesa_context* context_ = nullptr;
};

}  // namespace swarmnav::render
