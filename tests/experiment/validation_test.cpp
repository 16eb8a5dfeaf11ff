#include "experiment/validation.hpp"

#include <gtest/gtest.h>

#include "core/grid_model.hpp"
#include "core/transition_model.hpp"
#include "io/robot_json.hpp"
#include "io/transition_json.hpp"
#include "io/world_json.hpp"

using namespace swarmnav;

namespace {
// 3 x 3 around one obstacle: start (0, 0), goal (2, 2), two shortest routes (over the top
// left or the bottom right), so that of four converged policies at least two share a route
WorldDef ring() { return parse_world(R"({"name": "ring", "size": 3, "obstacles": [[1, 1]]})", "ring.json"); }

ExperimentParams q_learning(int agents) {
  ExperimentParams p;
  p.plan.algo = "q";
  p.plan.agents = agents;
  p.plan.attempts = 300;
  return p;
}

// what the door loads for validate: the built-in robot
const RunInputs& burger() {
  static const RunInputs inputs{robot_for(""), kEmbeddedRobotSource, {}};
  return inputs;
}

void expect_same_report(const WorldDef& w, const ExperimentParams& p, const ValidationReport& a,
                        const ValidationReport& b) {
  EXPECT_EQ(validation_json(w, p, a), validation_json(w, p, b));
  EXPECT_EQ(poses_csv(a), poses_csv(b));
}
}  // namespace

TEST(Validation, AnEarlierDriveRepeatedIsTakenNotDrivenAndTheReportIsTheSame) {
  const WorldDef w = ring();
  for (int agents : {1, 2}) {
    const ExperimentParams p = q_learning(agents);
    const ValidationReport reused = validate_on_robots(w, "ring.json", p, burger(), 4, 1, nullptr, true);
    const ValidationReport driven = validate_on_robots(w, "ring.json", p, burger(), 4, 1, nullptr, false);
    EXPECT_EQ(driven.drives, 4);
    EXPECT_LE(reused.drives, 3) << agents << " agents: four policies over two routes, none repeated";
    EXPECT_GE(reused.drives, 1);
    expect_same_report(w, p, reused, driven);
    // and with two threads (a rollout may then find an earlier one still driving)
    expect_same_report(w, p, validate_on_robots(w, "ring.json", p, burger(), 4, 2, nullptr, true), driven);
  }
}

TEST(Validation, RobotsWithNoiseAreDrivenEveryTime) {
  const WorldDef w = ring();
  ExperimentParams p = q_learning(1);
  p.plan.noise.wheel_noise = 0.01;  // draws from each run's own stream: no drive repeats another
  const ValidationReport r = validate_on_robots(w, "ring.json", p, burger(), 4, 1, nullptr, true);
  EXPECT_EQ(r.drives, 4);
}

TEST(Validation, ACacheSharedByTwoLearnersReusesTheFirstOnesDrivesWithTheSameReports) {
  // Q-learning and SARSA converge to the same two routes: SARSA's rollouts find Q's drives
  const WorldDef w = ring();
  const ExperimentParams q = q_learning(1);
  ExperimentParams sarsa = q;
  sarsa.plan.algo = "sarsa";
  const ValidationReport alone = validate_on_robots(w, "ring.json", sarsa, burger(), 4, 1, nullptr, false);
  DriveCache shared;
  const ValidationReport first = validate_on_robots(w, "ring.json", q, burger(), 4, 2, nullptr, true, &shared);
  const ValidationReport second = validate_on_robots(w, "ring.json", sarsa, burger(), 4, 2, nullptr, true, &shared);
  EXPECT_GE(first.drives, 1);
  EXPECT_EQ(second.drives, 0) << "every route SARSA takes, Q drove first";
  expect_same_report(w, sarsa, second, alone);
  expect_same_report(w, q, first, validate_on_robots(w, "ring.json", q, burger(), 4, 1, nullptr, false));
}

TEST(Validation, FourRobotsSharingTheFloorGiveTheSameBytesOnOneAndTwoThreads) {
  // the execution layer plans and drives deterministically: the same poses to the bit
  const WorldDef w = ring();
  const ExperimentParams p = q_learning(4);
  const ValidationReport one = validate_on_robots(w, "ring.json", p, burger(), 3, 1, nullptr, false);
  expect_same_report(w, p, one, validate_on_robots(w, "ring.json", p, burger(), 3, 2, nullptr, false));
  EXPECT_EQ(one.robot_contact_events, 0);
  EXPECT_EQ(one.collisions, 0);
}

TEST(Validation, EnvModelTrainsOnTheCalibratedModel) {
  // a calibrated model in which "right" from the start bumps (stays, -100) where the world is
  // open: trained on it, every policy leaves the start upwards; trained on the cell model,
  // some take the route to the right
  const WorldDef w = ring();
  const GridModel m = GridModel::build(w);
  TransitionFile file;
  file.world = w.name;
  file.robot = "turtlebot3-burger";
  file.model = deterministic_model(m, m.goal_cells[0]);
  file.model.at(m.start, Action::right).outcomes = {{m.start, 1.0, -100.0}};
  const auto first_moves_right = [](const ValidationReport& r) {
    int right = 0;
    for (const PoseRow& p : r.poses) right += p.step == 1 && p.x > p.y + 0.1;
    return right;
  };
  ExperimentParams p = q_learning(1);
  const ValidationReport grid = validate_on_robots(w, "ring.json", p, burger(), 6, 1, nullptr, false);
  EXPECT_GT(first_moves_right(grid), 0);
  p.plan.env = EnvKind::model;
  RunInputs calibrated = burger();
  calibrated.transitions = file.model;
  const ValidationReport model = validate_on_robots(w, "ring.json", p, calibrated, 6, 1, nullptr, false);
  EXPECT_EQ(model.rollouts, 6);
  EXPECT_EQ(first_moves_right(model), 0);
}
