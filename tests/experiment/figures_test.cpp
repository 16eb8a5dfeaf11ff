// the figures of a run directory, end to end: names, sizes, and the same bytes twice
#include "experiment/figures.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../core/test_worlds.hpp"
#include "experiment/experiment.hpp"
#include "io/input_error.hpp"
#include "io/robot_json.hpp"
#include "render/robot_mesh.hpp"

using namespace swarmnav;
namespace fs = std::filesystem;

namespace {
std::vector<std::string> names_of(const std::vector<Figure>& figures) {
  std::vector<std::string> out;
  for (const Figure& f : figures) out.push_back(f.name);
  return out;
}
}  // namespace

TEST(Figures, ARunDirectoryGivesSnapshotsCurvesAndPheromoneMaps) {
  const WorldDef w = fixtures::thesis_world("case-1b");
  ExperimentParams p;
  p.plan.algo = "q,phe-q";
  p.plan.runs = 2;
  p.plan.attempts = 100;
  const fs::path dir = fs::temp_directory_path() / "swarmnav-figures-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_results(dir.string(), run_experiment(w, "case-1b", p, {}, 1, RecordOptions{50}));
  const FigureOptions small{256};
  const std::vector<Figure> a = run_figures(w, dir.string(), small);
  EXPECT_EQ(names_of(a),
            (std::vector<std::string>{"snapshot-q.png", "snapshot-phe-q.png", "curves.png", "evaluation.png",
                                      "pheromone-phe-q-50.png", "pheromone-phe-q-100.png"}));
  for (const Figure& f : a) {
    EXPECT_TRUE(is_figure_name(f.name)) << f.name;
    ASSERT_GT(f.png.size(), 24u);
    // the PNG header's width: 256 for the snapshots and maps, 256 for the plot too
    const std::uint32_t width =
        std::uint32_t{f.png[16]} << 24 | std::uint32_t{f.png[17]} << 16 | std::uint32_t{f.png[18]} << 8 | f.png[19];
    EXPECT_EQ(width, 256u) << f.name;
  }
  // same files, same bytes
  const std::vector<Figure> b = run_figures(w, dir.string(), small);
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].png, b[k].png) << a[k].name;
  // the snapshots alone (a sweep report's) are the same two files
  const std::vector<Figure> snapshots = path_snapshots(w, dir.string(), small);
  ASSERT_EQ(names_of(snapshots), (std::vector<std::string>{"snapshot-q.png", "snapshot-phe-q.png"}));
  for (std::size_t k = 0; k < snapshots.size(); ++k) EXPECT_EQ(snapshots[k].png, a[k].png) << a[k].name;
  // a damaged paths.csv is named, nothing drawn
  std::ofstream(dir / "paths.csv") << "algorithm,agent,step,x,y\nq,1,0,0,0\nq,1,5,0,0\n";
  try {
    run_figures(w, dir.string(), small);
    ADD_FAILURE() << "a damaged paths.csv was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("paths.csv: line 3, step"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(Figures, AValidationTraceGivesTrajectoriesAndTheThreeDView) {
  const WorldDef w = fixtures::thesis_world("case-1a");
  const PoseTrace trace = {
      {0, 0, 0, 0.0, 0.25, 0.25, 0.0}, {0, 0, 1, 3.0, 0.75, 0.25, 0.0}, {0, 0, 2, 6.0, 0.75, 0.75, 1.57}};
  const RobotDef burger = load_robot(std::string(SWARMNAV_MODELS_DIR) + "/turtlebot3-burger.json");
  const RobotDrawing robot{burger, render::visuals_mesh(burger.visuals), ""};
  const std::vector<Figure> f = validation_figures(w, trace, robot, "t", FigureOptions{200});
  EXPECT_EQ(names_of(f), (std::vector<std::string>{"trajectories.png", "view3d.png"}));
  EXPECT_EQ(f[1].png, validation_figures(w, trace, robot, "t", FigureOptions{200})[1].png);
}

TEST(Figures, AGoalBandsCurvesShowTheSearchOptimum) {
  const CurveData q{"q", 0, {1, 2, 3}, {400.0, 90.0, 30.0}, {0.0, 0.0, 0.0}, {400, 90, 30}, {400, 90, 30}, {}};
  const render::PlotDef band = curves_plot(fixtures::thesis_world("case-3a"), {q}, 400);
  ASSERT_EQ(band.series.size(), 2u);
  EXPECT_EQ(band.series[1].name, "search optimum");
  EXPECT_EQ(band.series[1].x, (std::vector<double>{1.0, 3.0}));
  EXPECT_EQ(band.series[1].mean, (std::vector<double>{17.5, 17.5}));
  // a fixed goal: the curves alone
  EXPECT_EQ(curves_plot(fixtures::thesis_world("case-1a"), {q}, 400).series.size(), 1u);
}
