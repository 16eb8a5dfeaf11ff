// learning-curve plots (the thesis's figures 6.x): one line per series over attempts, an
// optional translucent band for the spread, axes with 1-2-5 (or decade) ticks, labels, a
// title and a legend, drawn through Canvas (cairo)
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "render/image.hpp"

namespace swarmnav::render {

struct PlotSeries {
  std::string name;
  std::vector<double> x, mean;
  std::vector<double> low, high;  // the band; both empty: no band
  Rgb colour{0, 0, 0};
};

struct PlotDef {
  std::string title;
  std::string x_label = "attempt";
  std::string y_label = "steps to reach the goal";
  std::vector<PlotSeries> series;
  bool log_y = false;
  std::optional<double> y_max;  // cut the y axis here (lines above it are clipped)
  int width = 1024, height = 768;
};

// one axis: its data range and tick positions (ticks lie inside [lo, hi])
struct PlotAxis {
  double lo = 0, hi = 1;
  bool log = false;
  std::vector<double> ticks;        // labelled
  std::vector<double> minor_ticks;  // log axes: 2..9 within each decade
};

// where the plot area lies and how data maps onto it (pixels, row 0 on top)
struct PlotFrame {
  double left = 0, top = 0, right = 0, bottom = 0;  // the plot area
  PlotAxis x, y;
  double legend_left = 0, legend_top = 0, legend_width = 0, legend_height = 0;

  double x_to_px(double v) const;
  double y_to_px(double v) const;  // log axes: values <= 0 map below the area
};

// the ticks of a linear axis: 1, 2 or 5 times a power of ten, about `target` of them in [lo, hi]
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
// the tick step nice_ticks chooses
double nice_step(double lo, double hi, int target = 6);
// "1", "0.5", "2500", "1e+06": the shortest text that shows a tick at the given step
std::string tick_label(double value, double step);

// the frame plot_curves uses for `def` (throws std::invalid_argument on a malformed series)
PlotFrame plot_frame(const PlotDef& def);
Image plot_curves(const PlotDef& def);

// fixed distinct colours for the registry's algorithms (q, sarsa, phe-q, ..., ffq, foe-q);
// an unknown name gets a stable colour from its hash
Rgb algorithm_colour(std::string_view name);
// agent i (0-based) in the thesis's colours (palette::agent)
Rgb agent_colour(int i);

}  // namespace swarmnav::render
