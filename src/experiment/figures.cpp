#include "experiment/figures.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include "core/search_optimum.hpp"
#include "io/curves_csv.hpp"
#include "io/input_error.hpp"
#include "io/results.hpp"
#include "render/arena_scene.hpp"
#include "render/gl_draw.hpp"
#include "render/heat_map.hpp"
#include "render/plot.hpp"
#include "render/snapshot.hpp"
#include "render/view3d.hpp"

namespace swarmnav {

namespace {
namespace fs = std::filesystem;

render::SnapshotDef snapshot_of(const std::string& title, const std::vector<const PathData*>& walks, int size) {
  render::SnapshotDef def;
  def.title = title;
  def.size = size;
  for (const PathData* p : walks) {
    render::AgentPath path{p->agent - 1, {}};
    for (const auto& [x, y] : p->cells) path.cells.push_back({x, y});
    def.paths.push_back(std::move(path));
  }
  return def;
}

std::string steps_text(const std::vector<const PathData*>& walks) {
  std::size_t longest = 0;
  for (const PathData* p : walks) longest = std::max(longest, p->cells.size() - 1);
  return std::to_string(longest) + " steps";
}

// snapshot-<algo>.png of each algorithm's greedy paths
std::vector<Figure> draw_snapshots(const WorldDef& world, const std::vector<PathData>& paths,
                                   const FigureOptions& options) {
  std::vector<Figure> out;
  // one GL context serves every snapshot of the run
  render::OsmesaContext gl(options.size, options.size);
  std::map<std::string, std::vector<const PathData*>> by_algorithm;
  std::vector<std::string> order;
  for (const PathData& p : paths) {
    if (!by_algorithm.count(p.algorithm)) order.push_back(p.algorithm);
    by_algorithm[p.algorithm].push_back(&p);
  }
  for (const std::string& algo : order) {
    const auto& walks = by_algorithm[algo];
    const std::string title = world.name + " · " + algo + " · greedy path " + steps_text(walks) + " (run 0)";
    out.push_back({"snapshot-" + algo + ".png",
                   render::encode_png(render::draw_picture(
                       gl, render::snapshot_draw_list(world, snapshot_of(title, walks, options.size))))});
  }
  return out;
}

// every cell of the walks on the grid, every field the grid's size (refuse_foreign_results has
// checked the name; these catch a file edited or copied from another grid)
void refuse_off_grid(const WorldDef& world, const std::vector<PathData>& paths, const std::vector<FieldData>& fields,
                     const std::string& dir) {
  for (const PathData& p : paths)
    for (const auto& [x, y] : p.cells)
      if (!world.grid().contains({x, y}))
        throw InputError(dir + "/paths.csv", p.algorithm + " agent " + std::to_string(p.agent),
                         "cell (" + std::to_string(x) + ", " + std::to_string(y) + ") is off the " +
                             std::to_string(world.size) + "x" + std::to_string(world.size) + " grid of " + world.name);
  for (const FieldData& f : fields)
    if (f.n != world.size)
      throw InputError(dir + "/pheromone.csv", f.algorithm + " attempt " + std::to_string(f.attempt),
                       "a field of " + std::to_string(f.n) + "x" + std::to_string(f.n) + " cells on the " +
                           std::to_string(world.size) + "x" + std::to_string(world.size) + " grid of " + world.name);
}

}  // namespace

render::PlotSeries curve_series(const CurveData& c) {
  render::PlotSeries s{c.algorithm, {}, c.mean, {}, {}, render::algorithm_colour(c.algorithm)};
  // an evaluation curve (no min or max) has no band: a walk that fails counts as the cap, so
  // its points are heavy-tailed and mean ± 1.96 se would reach below zero
  const bool band = !c.min.empty();
  for (std::size_t k = 0; k < c.attempt.size(); ++k) {
    s.x.push_back(c.attempt[k]);
    if (!band) continue;
    // the 95 % interval of the mean, or (a file from before the se column) the spread
    const double half = c.se.empty() ? c.std[k] : 1.96 * c.se[k];
    double low = c.mean[k] - half, high = c.mean[k] + half;
    if (!c.min.empty()) low = std::max<double>(low, c.min[k]), high = std::min<double>(high, c.max[k]);
    s.low.push_back(low);
    s.high.push_back(high);
  }
  return s;
}

// the learning curves: mean over runs and its 95 % band; a log axis when the curves span more
// than a factor of 20 (the first attempts of the thesis's runs take thousands of steps, the
// last ones tens)
render::PlotDef curves_plot(const WorldDef& world, const std::vector<CurveData>& curves, int width) {
  render::PlotDef plot;
  plot.width = width;
  plot.height = width * 3 / 4;
  const bool interval = !curves.empty() && !curves.front().se.empty();
  plot.title = world.name + ": steps to reach the goal per attempt (mean over runs, " +
               (interval ? "95 % interval)" : "band ± 1 std)");
  double low = 1e300, high = 0;
  for (const CurveData& c : curves) {
    plot.series.push_back(curve_series(c));
    for (double m : c.mean) low = std::min(low, m), high = std::max(high, m);
  }
  // a goal band moving per attempt: the search optimum (docs/semantics.md §1), the floor no
  // policy that does not observe the goal goes below
  if (const auto search = search_optimum_of(GridModel::build(world), 1); search && !curves.empty()) {
    const double last = curves.front().attempt.empty() ? 1.0 : curves.front().attempt.back();
    const std::string name = std::string("search optimum") + (search->exact ? "" : " (bound)");
    plot.series.push_back({name, {1.0, last}, {search->expected, search->expected}, {}, {}, render::Rgb{200, 30, 30}});
    low = std::min(low, search->expected);
  }
  plot.log_y = low > 0 && high > 20 * low;
  return plot;
}

std::vector<Figure> path_snapshots(const WorldDef& world, const std::string& dir, const FigureOptions& options) {
  const std::vector<PathData> paths = read_paths_csv(dir + "/paths.csv");
  refuse_foreign_results(dir + "/summary.json", world);
  refuse_off_grid(world, paths, {}, dir);
  return draw_snapshots(world, paths, options);
}

std::vector<Figure> run_figures(const WorldDef& world, const std::string& dir, const FigureOptions& options) {
  // every input read and checked against the world before anything is drawn
  const std::vector<PathData> paths = read_paths_csv(dir + "/paths.csv");
  refuse_foreign_results(dir + "/summary.json", world);
  const std::vector<CurveData> curves = read_curves_csv(dir + "/curves.csv");
  const bool fields = fs::exists(dir + "/pheromone.csv");
  const std::vector<FieldData> pheromone =
      fields ? read_pheromone_csv(dir + "/pheromone.csv") : std::vector<FieldData>{};
  const bool evaluated = fs::exists(dir + "/evaluation.csv");
  const std::vector<CurveData> evaluation =
      evaluated ? read_evaluation_csv(dir + "/evaluation.csv") : std::vector<CurveData>{};
  refuse_off_grid(world, paths, pheromone, dir);
  std::vector<Figure> out = draw_snapshots(world, paths, options);
  out.push_back({"curves.png", render::encode_png(render::plot_curves(curves_plot(world, curves, options.size)))});
  if (!evaluation.empty()) {
    render::PlotDef plot = curves_plot(world, evaluation, options.size);
    plot.title = world.name + ": greedy makespan every few attempts (mean over runs)";
    plot.y_label = "greedy makespan (steps)";
    out.push_back({"evaluation.png", render::encode_png(render::plot_curves(plot))});
  }
  // pheromone fields over the grid, obstacles black
  const Grid grid = world.grid();
  std::vector<int> blocked;
  for (Cell c : world.obstacles) blocked.push_back(grid.index(c));
  for (const FieldData& f : pheromone) {
    render::HeatMapDef map{
        f.n,          f.level,
        blocked,      world.name + " · " + f.algorithm + " · pheromone after attempt " + std::to_string(f.attempt),
        options.size, options.size};
    out.push_back({"pheromone-" + f.algorithm + "-" + std::to_string(f.attempt) + ".png",
                   render::encode_png(render::heat_map(map))});
  }
  return out;
}

std::vector<Figure> validation_figures(const WorldDef& world, const PoseTrace& trace, const RobotDrawing& robot,
                                       const std::string& title, const FigureOptions& options, const ScanTrace& scans) {
  render::OsmesaContext gl(options.size, options.size);
  // the cells the robots were read in, as their paths; their poses drawn over them
  render::SnapshotDef def;
  def.title = title;
  def.size = options.size;
  def.trace = trace;
  // (a trace starts with the start poses, step 0: the first cell read is the start)
  std::map<int, render::AgentPath> paths;
  for (const PoseSample& s : trace) {
    if (s.rollout != 0) continue;
    render::AgentPath& p = paths.try_emplace(s.agent, render::AgentPath{s.agent, {}}).first->second;
    const Cell c = cell_at(world.grid(), s.x, s.y, world.cell_size);
    if (p.cells.empty() || !(p.cells.back() == c)) p.cells.push_back(c);
  }
  for (auto& [agent, p] : paths) def.paths.push_back(std::move(p));
  std::vector<Figure> out;
  out.push_back(
      {"trajectories.png", render::encode_png(render::draw_picture(gl, render::snapshot_draw_list(world, def)))});
  if (!scans.empty()) {
    render::SnapshotDef with_scans = def;
    with_scans.title = title + " · lidar";
    with_scans.scans = scans;
    out.push_back(
        {"scans.png", render::encode_png(render::draw_picture(gl, render::snapshot_draw_list(world, with_scans)))});
  }
  // the 3-D view: the drawing mesh, or footprint boxes
  const render::ArenaScene scene = render::arena_scene(world, trace, 0);
  const RobotDef& r = robot.def;
  const render::Vec3 half{r.chassis_length / 2, r.chassis_width / 2, (r.clearance + r.chassis_height) / 2};
  out.push_back({"view3d.png", render::encode_png(render::draw_arena(gl, scene, robot.mesh ? &*robot.mesh : nullptr,
                                                                     render::default_camera(scene), half))});
  return out;
}

void refuse_off_arena(const WorldDef& world, const PoseTrace& trace, const std::string& source) {
  const double side = world.size * world.cell_size, slack = world.cell_size / 2;
  for (const PoseSample& s : trace)
    if (!(s.x >= -slack && s.x <= side + slack && s.y >= -slack && s.y <= side + slack))
      throw InputError(source,
                       "rollout " + std::to_string(s.rollout) + " agent " + std::to_string(s.agent) + " step " +
                           std::to_string(s.step),
                       "pose (" + std::to_string(s.x) + ", " + std::to_string(s.y) + ") is outside the " +
                           std::to_string(side) + " m arena of " + world.name);
}

bool is_figure_name(const std::string& name) {
  const bool png = name.size() > 4 && name.ends_with(".png");
  return png && (name.starts_with("snapshot-") || name.starts_with("pheromone-") || name == "curves.png" ||
                 name == "evaluation.png" || name == "trajectories.png" || name == "view3d.png" || name == "scans.png");
}

}  // namespace swarmnav
