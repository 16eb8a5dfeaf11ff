#include "experiment/calibration.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../core/test_worlds.hpp"
#include "core/grid_model.hpp"
#include "core/optimum.hpp"
#include "experiment/experiment.hpp"
#include "io/input_error.hpp"
#include "io/results.hpp"
#include "io/robot_json.hpp"
#include "io/transition_json.hpp"

using namespace swarmnav;
using ::testing::StartsWith;

namespace {
// 3×3, one obstacle in the middle, start (0,0), goal (2,2); 0.5 m cells
WorldDef ring() { return parse_world(R"({"name": "ring", "size": 3, "obstacles": [[1, 1]]})", "ring.json"); }

const RobotDef& burger() {
  static const RobotDef r = robot_for("");
  return r;
}
}  // namespace

TEST(Calibration, NoiselessRobotsFollowTheCellModel) {
  const WorldDef w = ring();
  const GridModel g = GridModel::build(w);
  const TransitionModel m = calibrate(w, "ring.json", burger(), {}, 2, 1, 2);
  const int goal = g.grid.index({2, 2});
  int pairs = 0, collisions = 0;
  for (int s = 0; s < g.state_count(); ++s) {
    const Cell c = g.grid.cell(s);
    const bool state = s != goal && !(c == Cell{1, 1});
    EXPECT_EQ(m.modelled(s), state) << to_string(c);
    if (!state) continue;
    for (Action a : kActions) {
      // the cell model, worked out here: off the grid or into (1,1) is a collision in place
      const Cell to = moved(c, a);
      const bool hit = !g.grid.contains(to) || to == Cell{1, 1};
      const int expected = hit ? s : g.grid.index(to);
      const double reward = hit ? -100.0 : to == Cell{2, 2} ? 100.0 : -1.0;
      const PairModel& p = m.at(s, a);
      ++pairs;
      collisions += hit;
      EXPECT_EQ(p.samples, 2);
      EXPECT_EQ(most_likely(p).cell, expected) << to_string(c) << " " << action_name(a);
      EXPECT_EQ(most_likely(p).probability, 1.0) << to_string(c) << " " << action_name(a);
      EXPECT_EQ(most_likely(p).reward, reward) << to_string(c) << " " << action_name(a);
    }
  }
  // 7 cells × 4 actions = 28 pairs; collisions: the corners (0,0), (2,0), (0,2) have 2 walls
  // each, the edge cells (1,0), (0,1), (2,1), (1,2) 1 wall and the middle: 6 + 8 = 14
  EXPECT_EQ(pairs, 28);
  EXPECT_EQ(collisions, 14);
  const Agreement a = agreement(m, g);
  EXPECT_EQ(a.deterministic_fraction, 1.0);
  EXPECT_EQ(a.mean_agreement, 1.0);
}

TEST(Calibration, TheSameModelWhateverTheThreadCount) {
  // noisy wheels, so that the draws matter
  const WorldDef w = parse_world(R"({"name": "two", "size": 2})", "two.json");
  RobotNoise noise;
  noise.wheel_noise = 0.3;
  const TransitionFile one{"two", "b", 5, noise, calibrate(w, "two.json", burger(), noise, 2, 5, 1)};
  const TransitionFile three{"two", "b", 5, noise, calibrate(w, "two.json", burger(), noise, 2, 5, 3)};
  EXPECT_EQ(transition_json(one), transition_json(three));
}

TEST(Calibration, WalksAddTheirStepsToThePairsTheyTookTheSameWhateverTheThreads) {
  // noiseless robots on the ring: every walk step lands where the cell model says, so a pair's
  // samples are its 2 from rest plus the walk steps that took it, and still one outcome
  const WorldDef w = ring();
  const GridModel g = GridModel::build(w);
  const CalibrationWalks walks{3, 20};
  const TransitionModel m = calibrate(w, "ring.json", burger(), {}, 2, 1, 1, nullptr, walks);
  int walked = 0;
  for (int s = 0; s < g.state_count(); ++s)
    if (m.modelled(s))
      for (Action a : kActions) {
        walked += m.at(s, a).samples - 2;
        EXPECT_EQ(m.at(s, a).outcomes.size(), 1u);
      }
  EXPECT_GT(walked, 3);       // at least a step a walk
  EXPECT_LE(walked, 3 * 20);  // at most every step of every walk
  // every walk's first step is from the start cell
  int from_start = 0;
  for (Action a : kActions) from_start += m.at(g.start, a).samples - 2;
  EXPECT_GE(from_start, 3);
  // with noise, so that the walks' draws matter: the same model on 1 and 2 threads
  RobotNoise noise;
  noise.wheel_noise = 0.1;
  noise.localization = Localization::odometry;
  const TransitionFile one{"ring", "b", 5, noise, calibrate(w, "ring.json", burger(), noise, 1, 5, 1, nullptr, walks)};
  const TransitionFile two{"ring", "b", 5, noise, calibrate(w, "ring.json", burger(), noise, 1, 5, 2, nullptr, walks)};
  EXPECT_EQ(transition_json(one), transition_json(two));
}

TEST(Calibration, RefusesWorldsTheCellStateCannotCarry) {
  const WorldDef moving = fixtures::thesis_world("case-2a");
  try {
    calibrate(moving, "case-2a.json", burger(), {}, 1, 1, 1);
    ADD_FAILURE() << "moving obstacles were accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), StartsWith("case-2a.json: moving_obstacles: "));
  }
  try {
    check_calibration(fixtures::thesis_world("case-3a"), "case-3a.json", 1);
    ADD_FAILURE() << "a moving goal was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), StartsWith("case-3a.json: goal: "));
  }
  EXPECT_THROW(check_calibration(ring(), "ring.json", 0), InputError);
}

TEST(ModelRun, ADeterministicModelTrainsExactlyAsTheGrid) {
  // with probability-1 outcomes the model env is the cell model: the same curves, and the
  // greedy path is the BFS optimum (18 on I(a))
  const WorldDef w = fixtures::thesis_world("case-1a");
  const GridModel g = GridModel::build(w);
  ExperimentParams p;
  p.plan.algo = "q";
  p.plan.runs = 8;
  p.plan.attempts = 2500;
  const ResultsDoc grid = run_experiment(w, "case-1a", p, {}, 2);
  p.plan.env = EnvKind::model;
  const RunInputs exact{{}, "", deterministic_model(g, g.goal_cells.front())};
  const ResultsDoc model = run_experiment(w, "case-1a", p, exact, 2);
  EXPECT_EQ(optimal_makespans(g, 1).front().length, 18);
  EXPECT_EQ(model.algorithms[0].summary.greedy_length_mean, 18.0);
  EXPECT_EQ(model.algorithms[0].summary.greedy_length_mean, grid.algorithms[0].summary.greedy_length_mean);
  EXPECT_EQ(curves_csv(model), curves_csv(grid));
  // V*(start) of an 18-step path at gamma 0.99: -sum_{k<17} 0.99^k + 0.99^17 * 100
  double v = 0.0;
  for (int k = 0; k < 17; ++k) v -= std::pow(0.99, k);
  v += std::pow(0.99, 17) * 100.0;
  ASSERT_TRUE(model.model_start_value.has_value());
  EXPECT_NEAR(*model.model_start_value, v, 1e-9);
  EXPECT_FALSE(grid.model_start_value.has_value());
}
