// Image: an 8-bit RGB raster, row 0 at the top (as PNG and every viewer read it); the one
// form every renderer hands out, so tests probe pixels and writers encode it the same way
#pragma once

#include <cstdint>
#include <vector>

namespace swarmnav::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(Rgb, Rgb) = default;
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3, row-major from the top row

  Image() = default;
  Image(int w, int h, Rgb fill = {255, 255, 255});
  Rgb at(int x, int y) const;
  void set(int x, int y, Rgb c);
};

// the PNG file's bytes (through cairo's encoder: same image, same bytes)
std::vector<std::uint8_t> encode_png(const Image& image);

}  // namespace swarmnav::render
