// pheromone maps: a field over the cell grid as a heat map, drawn top down as the thesis
// draws its worlds (x to the right, y up: row y = n-1 on top), obstacles black, a colour
// bar with the range's labels and a title
#pragma once

#include <string>
#include <vector>

#include "render/image.hpp"

namespace swarmnav::render {

struct HeatMapDef {
  int n = 0;                 // the grid is n x n cells
  std::vector<float> level;  // n*n, cell index y*n+x (y up)
  std::vector<int> blocked;  // cell indices drawn black (obstacles)
  std::string title;
  int width = 1024, height = 1024;
};

// where the grid and the colour bar lie (pixels, row 0 on top); cells are whole pixels
struct HeatMapFrame {
  int n = 0;
  int left = 0, top = 0, cell = 0;  // the grid's top-left corner and a cell's side
  int bar_left = 0, bar_top = 0, bar_width = 0, bar_height = 0;
  double lo = 0, hi = 1;  // the levels at the bar's bottom and top

  // the pixel rectangle of cell (x, y): left column, top row (inclusive)
  int cell_left(int x) const { return left + x * cell; }
  int cell_top(int y) const { return top + (n - 1 - y) * cell; }
  // the pixel at the centre of cell (x, y)
  int centre_x(int x) const { return cell_left(x) + cell / 2; }
  int centre_y(int y) const { return cell_top(y) + cell / 2; }
};

// the perceptual colour map (viridis): t in [0, 1], dark purple (0) to yellow (1)
Rgb colour_map(double t);

// the frame heat_map uses (throws std::invalid_argument if level is not n*n long or a blocked
// index is off the grid); lo = min(0, lowest level), hi = the highest level
HeatMapFrame heat_map_frame(const HeatMapDef& def);
Image heat_map(const HeatMapDef& def);

}  // namespace swarmnav::render
