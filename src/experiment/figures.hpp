// the figures of a run or a validation (docs/rendering.md "Figures"): path snapshots per algorithm,
// the learning-curve plot, pheromone maps, and for robots their trajectories and a 3-D view.
// Reads result files with io, draws with render; PNG bytes out, written by the caller.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/pose_trace.hpp"
#include "core/robot_def.hpp"
#include "core/world_def.hpp"
#include "io/curves_csv.hpp"
#include "render/mesh.hpp"
#include "render/plot.hpp"

namespace swarmnav {

struct Figure {
  std::string name;  // file name, e.g. snapshot-q.png
  std::vector<std::uint8_t> png;
};

struct FigureOptions {
  int size = 1024;  // pixels: square snapshots and 3-D views; plots are size x 3/4 size
};

// one curve as a plot line, its band the 95 % interval of the mean (mean ± 1.96 se inside
// [min, max]; an evaluation curve, without min and max, has none)
render::PlotSeries curve_series(const CurveData& curve);
// the learning curves of a run (curves.csv read back), `width` pixels wide; for a goal band
// moving per attempt, the search optimum beside them as a flat line
render::PlotDef curves_plot(const WorldDef& world, const std::vector<CurveData>& curves, int width);

// from a run directory (paths.csv, curves.csv, evaluation.csv and pheromone.csv when present):
// snapshot-<algo>.png for every algorithm, curves.png, evaluation.png, pheromone-<algo>-<attempt>.png
// for every recorded field;
// throws InputError naming a malformed file
std::vector<Figure> run_figures(const WorldDef& world, const std::string& results_dir,
                                const FigureOptions& options = {});
// the snapshots alone (what a sweep's report shows of each job)
std::vector<Figure> path_snapshots(const WorldDef& world, const std::string& results_dir,
                                   const FigureOptions& options = {});

// a robot as the figures and the glTF export draw it: its model, and its drawing mesh (its
// URDF visuals, or the mesh its model file names) when it can be found (loaded at the door:
// cli/robot_drawing.hpp)
struct RobotDrawing {
  RobotDef def;
  std::optional<render::Mesh> mesh;
  std::string note;  // how the robots are drawn, for a printed line
};

// from a validation's pose trace (rollout 0): trajectories.png, the robots' real paths over
// their cell paths, and view3d.png with the robot's drawing mesh (or footprint boxes)
// (with scans, also scans.png: the lidar's returns and the believed paths)
std::vector<Figure> validation_figures(const WorldDef& world, const PoseTrace& trace, const RobotDrawing& robot,
                                       const std::string& title, const FigureOptions& options = {},
                                       const ScanTrace& scans = {});

// InputError naming `source` (a pose trace) when a pose lies outside the world's arena by more
// than half a cell (a robot's centre never does): a trace of another, larger world
void refuse_off_arena(const WorldDef& world, const PoseTrace& trace, const std::string& source);

// the smallest image side the figures take: a plot is side x 3/4 side, at least 100 x 100
inline constexpr int kMinFigureSize = 134;

// the names run_figures and validation_figures may write, for output-directory checks
bool is_figure_name(const std::string& name);

}  // namespace swarmnav
