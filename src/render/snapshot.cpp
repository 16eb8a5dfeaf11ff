#include "render/snapshot.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "render/palette.hpp"

namespace swarmnav::render {

namespace {
constexpr double kTitleBand = 70.0;   // pixels above the grid
constexpr double kLegendBand = 80.0;  // pixels below it
constexpr double kMargin = 40.0;

void legend_entry(DrawList& list, double& x, double& y, double left, Rgb colour, const std::string& label, bool line) {
  // a swatch (a square, or a short line for paths) and its label; a full row wraps
  const double needed = 44 + 10.0 * static_cast<double>(label.size()) + 24;
  if (x > left && x + needed > list.width - kMargin / 2) {
    x = left;
    y += 30;
  }
  if (line)
    list.lines.push_back({{{x, y - 6}, {x + 28, y - 6}}, colour, 6.0});
  else
    list.rects.push_back({x, y - 16, x + 20, y + 4, colour});
  list.texts.push_back({{x + 34, y}, label, 18.0, {0, 0, 0}, Align::left});
  x += needed;
}

// the believed paths of the rollout (thin, over the real ones) and the hit points of every
// `scan_stride`-th scan; the returns' colour, or nothing when there are no scans
std::optional<Rgb> draw_scans(DrawList& list, const SnapshotLayout& l, const WorldDef& world, const SnapshotDef& def) {
  constexpr double kTwoPi = 6.28318530717958647692;
  if (def.scans.empty()) return std::nullopt;
  std::map<int, DrawLine> beliefs;
  for (const PoseSample& s : def.trace) {
    if (s.rollout != def.rollout) continue;
    DrawLine& b =
        beliefs.try_emplace(s.agent, DrawLine{{}, palette::belief, std::max(1.0, l.cell * 0.015)}).first->second;
    b.points.push_back(l.metres(s.believed_x, s.believed_y, world.cell_size));
  }
  for (auto& [agent, b] : beliefs) list.lines.push_back(std::move(b));
  std::map<int, int> seen;  // scans of each agent so far
  const double dot = std::max(1.0, l.cell * 0.012);
  for (const ScanSample& s : def.scans) {
    if (s.rollout != def.rollout || seen[s.agent]++ % std::max(1, def.scan_stride) != 0) continue;
    const double n = static_cast<double>(s.ranges.size());
    for (std::size_t k = 0; k < s.ranges.size(); ++k) {
      if (!(s.ranges[k] > 0.0f)) continue;
      const double a = s.heading + kTwoPi * static_cast<double>(k) / n;
      list.discs.push_back(
          {l.metres(s.sensor_x + s.ranges[k] * std::cos(a), s.sensor_y + s.ranges[k] * std::sin(a), world.cell_size),
           dot, palette::lidar});
    }
  }
  return palette::lidar;
}
}  // namespace

DrawRect SnapshotLayout::cell_rect(Cell c, Rgb colour, double inset) const {
  const double x0 = left + c.x * cell, y0 = top + (n - 1 - c.y) * cell;
  return {x0 + inset, y0 + inset, x0 + cell - inset, y0 + cell - inset, colour};
}

Point SnapshotLayout::centre(Cell c) const { return {left + (c.x + 0.5) * cell, top + (n - 0.5 - c.y) * cell}; }

Point SnapshotLayout::metres(double x, double y, double cell_size) const {
  return {left + x / cell_size * cell, top + (n - y / cell_size) * cell};
}

SnapshotLayout snapshot_layout(const WorldDef& world, int size) {
  SnapshotLayout l;
  l.n = world.size;
  // whole pixels a cell, so that every cell is drawn the same size
  const double side = std::min(size - 2 * kMargin, size - kTitleBand - kLegendBand - kMargin);
  l.cell = std::max(1.0, std::floor(side / world.size));
  l.left = std::floor((size - l.cell * world.size) / 2);
  l.top = kTitleBand;
  return l;
}

namespace {
// the world ⇒ its cells filled: regions first (grey), then what stands on them, then starts and goals
void draw_cells(DrawList& list, const SnapshotLayout& l, const WorldDef& world) {
  for (const MovingObstacleDef& m : world.moving_obstacles)
    for (Cell c : m.region) list.rects.push_back(l.cell_rect(c, palette::region));
  for (Cell c : world.goal.band) list.rects.push_back(l.cell_rect(c, palette::region));
  for (Cell c : world.obstacles) list.rects.push_back(l.cell_rect(c, palette::obstacle));
  const double mover_inset = (1.0 - kMoverSide) / 2 * l.cell;
  for (const MovingObstacleDef& m : world.moving_obstacles)
    list.rects.push_back(l.cell_rect(m.start, palette::mover, mover_inset));
  // starts and goals: the world's, or every agent's own
  if (world.own_goals()) {
    for (const AgentDef& a : world.agents) {
      list.rects.push_back(l.cell_rect(a.start, palette::start));
      list.rects.push_back(l.cell_rect(a.goal, palette::goal));
    }
  } else {
    list.rects.push_back(l.cell_rect(world.start, palette::start));
    if (!world.goal_moves()) list.rects.push_back(l.cell_rect(world.goal.cell, palette::goal));
  }
}

// the layout ⇒ grid lines over the fills, one pixel wide
void draw_grid_lines(DrawList& list, const SnapshotLayout& l, int n) {
  for (int k = 0; k <= n; ++k) {
    const double x = l.left + k * l.cell, y = l.top + k * l.cell;
    list.rects.push_back({x - 0.5, l.top, x + 0.5, l.top + n * l.cell, palette::grid_line});
    list.rects.push_back({l.left, y - 0.5, l.left + n * l.cell, y + 0.5, palette::grid_line});
  }
}

// the agents' cell paths ⇒ lines through cell centres, each from a disc at its start; agents
// sharing cells are offset a little so each shows
void draw_cell_paths(DrawList& list, const SnapshotLayout& l, const std::vector<AgentPath>& paths) {
  const double spread = l.cell * 0.12;
  const double agents = static_cast<double>(paths.size());
  for (const AgentPath& p : paths) {
    const double off = agents > 1 ? (p.agent - 0.5 * (agents - 1)) * spread / (agents - 1) : 0.0;
    DrawLine line{{}, palette::agent(p.agent), std::max(3.0, l.cell * 0.1)};
    for (Cell c : p.cells) {
      const Point m = l.centre(c);
      line.points.push_back({m.x + off, m.y - off});
    }
    if (!line.points.empty()) {
      list.discs.push_back({line.points.front(), line.width * 1.2, line.colour});
      list.lines.push_back(std::move(line));
    }
  }
}

// the rollout's pose samples ⇒ each robot's real trajectory, thin, in a darker shade of the
// agent's colour so that it shows over its cell path (not yet drawn)
std::map<int, DrawLine> robot_traces(const SnapshotLayout& l, const WorldDef& world, const SnapshotDef& def) {
  std::map<int, DrawLine> traces;
  for (const PoseSample& s : def.trace) {
    if (s.rollout != def.rollout) continue;
    const Rgb c = palette::agent(s.agent);
    const Rgb shade{static_cast<std::uint8_t>(c.r / 2), static_cast<std::uint8_t>(c.g / 2),
                    static_cast<std::uint8_t>(c.b / 2)};
    DrawLine& t = traces.try_emplace(s.agent, DrawLine{{}, shade, std::max(1.5, l.cell * 0.025)}).first->second;
    t.points.push_back(l.metres(s.x, s.y, world.cell_size));
  }
  return traces;
}

// the robots' trajectories ⇒ drawn, each ending in the robot's last pose as a ring: its colour
// around white
void draw_traces(DrawList& list, const SnapshotLayout& l, std::map<int, DrawLine>& traces) {
  for (auto& [agent, t] : traces) {
    if (!t.points.empty()) {
      list.discs.push_back({t.points.back(), l.cell * 0.16, palette::agent(agent)});
      list.discs.push_back({t.points.back(), l.cell * 0.09, palette::background});
    }
    list.lines.push_back(std::move(t));
  }
}

// the title, and what was drawn ⇒ the title above the grid and a legend of it below
void draw_title_and_legend(DrawList& list, const SnapshotLayout& l, const WorldDef& world, const SnapshotDef& def,
                           std::optional<Rgb> trace_colour, std::optional<Rgb> scan_colour) {
  list.texts.push_back({{def.size / 2.0, kTitleBand - 24}, def.title, 26.0, {0, 0, 0}, Align::centre});
  double x = l.left, y = l.top + world.size * l.cell + 36;
  legend_entry(list, x, y, l.left, palette::start, "start", false);
  legend_entry(list, x, y, l.left, palette::goal, "goal", false);
  if (!world.obstacles.empty()) legend_entry(list, x, y, l.left, palette::obstacle, "obstacle", false);
  if (!world.moving_obstacles.empty()) legend_entry(list, x, y, l.left, palette::mover, "moving obstacle", false);
  if (!world.moving_obstacles.empty() || !world.goal.band.empty())
    legend_entry(list, x, y, l.left, palette::region, "region", false);
  for (const AgentPath& p : def.paths)
    legend_entry(list, x, y, l.left, palette::agent(p.agent), "agent " + std::to_string(p.agent + 1), true);
  if (trace_colour) legend_entry(list, x, y, l.left, *trace_colour, "robot's real path", true);
  if (scan_colour) {
    legend_entry(list, x, y, l.left, palette::belief, "believed path", true);
    legend_entry(list, x, y, l.left, *scan_colour, "lidar returns", false);
  }
}
}  // namespace

DrawList snapshot_draw_list(const WorldDef& world, const SnapshotDef& def) {
  DrawList list;
  list.width = list.height = def.size;
  list.background = palette::background;
  const SnapshotLayout l = snapshot_layout(world, def.size);
  draw_cells(list, l, world);
  draw_grid_lines(list, l, world.size);
  draw_cell_paths(list, l, def.paths);
  // the traces are drawn over the scans, and the legend names their colours
  std::map<int, DrawLine> traces = robot_traces(l, world, def);
  const std::optional<Rgb> trace_colour =
      traces.empty() ? std::nullopt : std::optional<Rgb>(traces.begin()->second.colour);
  const std::optional<Rgb> scan_colour = draw_scans(list, l, world, def);
  draw_traces(list, l, traces);
  draw_title_and_legend(list, l, world, def, trace_colour, scan_colour);
  return list;
}

}  // namespace swarmnav::render
