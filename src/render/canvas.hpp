// Canvas: a cairo RGB24 image surface behind a small drawing vocabulary (rects, lines,
// translucent polygons, circles, text in the DejaVu Sans toy face); no plot logic, so the
// snapshot renderer can also write titles and legends over its GL images. Antialiasing,
// hinting and the font are set explicitly: the same calls give the same pixels on one machine
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "render/draw_list.hpp"
#include "render/image.hpp"
#include "render/palette.hpp"

typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;

namespace swarmnav::render {

struct Stroke {
  Rgb colour{0, 0, 0};
  double width = 1.0;
  std::vector<double> dash = {};  // on/off lengths in pixels; empty: solid
  double alpha = 1.0;
};

enum class Baseline { alphabetic, middle, top };  // vertical anchor of the text

struct TextStyle {
  double size = 14.0;  // font size in pixels
  Rgb colour{0, 0, 0};
  Align align = Align::left;
  Baseline baseline = Baseline::alphabetic;
  double rotation = 0.0;  // degrees counter-clockwise about the anchor (90: a y-axis label)
  bool bold = false;
};

class Canvas {
 public:
  Canvas(int width, int height, Rgb background = palette::background);
  explicit Canvas(const Image& image);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;
  Canvas(Canvas&& other) noexcept;
  Canvas& operator=(Canvas&& other) noexcept;

  int width() const { return width_; }
  int height() const { return height_; }

  void fill_rect(double x, double y, double w, double h, Rgb colour, double alpha = 1.0);
  void stroke_rect(double x, double y, double w, double h, const Stroke& stroke);
  void line(Point a, Point b, const Stroke& stroke);
  void polyline(std::span<const Point> points, const Stroke& stroke);
  void fill_polygon(std::span<const Point> points, Rgb colour, double alpha = 1.0);
  void circle(Point centre, double radius, Rgb fill, double alpha = 1.0);
  void stroke_circle(Point centre, double radius, const Stroke& stroke);
  void text(Point anchor, std::string_view text, const TextStyle& style);
  double text_width(std::string_view text, double size, bool bold = false) const;
  // the height above the baseline of capital letters (for centring by hand)
  double cap_height(double size, bool bold = false) const;

  // later drawing stays inside the rectangle until reset_clip()
  void clip(double x, double y, double w, double h);
  void reset_clip();

  Image image() const;

 private:
  void set_font(double size, bool bold) const;
  void apply(const Stroke& stroke);

  int width_ = 0, height_ = 0;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

}  // namespace swarmnav::render
