#include "io/run_inputs.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "core/grid_model.hpp"
#include "io/input_error.hpp"
#include "io/robot_json.hpp"
#include "io/transition_json.hpp"
#include "io/world_json.hpp"

using namespace swarmnav;
using ::testing::HasSubstr;
using ::testing::StartsWith;

namespace {
WorldDef ring() { return parse_world(R"({"name": "ring", "size": 3, "obstacles": [[1, 1]]})", "ring.json"); }

// a model file of `world` written for one test, removed after it
struct ModelFile {
  ModelFile(const WorldDef& world, const std::string& name)
      : path((std::filesystem::temp_directory_path() / name).string()) {
    const GridModel g = GridModel::build(world);
    write_transition_model(path, TransitionFile{world.name, "exact", 1, {}, deterministic_model(g, g.goal_cells[0])});
  }
  ~ModelFile() { std::filesystem::remove(path); }
  std::string path;
};
}  // namespace

TEST(RunInputs, TheCellModelReadsNothingUnlessTheRobotIsAsked) {
  RunPlan plan;
  plan.robot = "no-such-robot.json";  // never opened: the plan runs on the cell model
  const RunInputs none = load_run_inputs(plan, ring(), "ring.json");
  EXPECT_FALSE(none.robot.has_value());
  EXPECT_FALSE(none.transitions.has_value());
  plan.robot.clear();
  const RunInputs asked = load_run_inputs(plan, ring(), "ring.json", true);
  ASSERT_TRUE(asked.robot.has_value());
  EXPECT_EQ(asked.robot_source, kEmbeddedRobotSource);
  EXPECT_EQ(asked.robot->name, robot_for("").name);
}

TEST(RunInputs, ThePhysicsEnvReadsTheNamedRobotAndNamesItsFile) {
  RunPlan plan;
  plan.env = EnvKind::physics;
  plan.robot = std::string(SWARMNAV_MODELS_DIR) + "/turtlebot3-waffle-pi.json";
  const RunInputs in = load_run_inputs(plan, ring(), "ring.json");
  ASSERT_TRUE(in.robot.has_value());
  EXPECT_EQ(in.robot_source, plan.robot);
  EXPECT_EQ(in.robot->name, load_robot(plan.robot).name);
  plan.robot = std::string(SWARMNAV_MODELS_DIR) + "/no-such-robot.json";
  EXPECT_THROW(load_run_inputs(plan, ring(), "ring.json"), InputError);
}

TEST(RunInputs, TheModelEnvReadsAModelForTheWorld) {
  const ModelFile file(ring(), "swarmnav-run-inputs-ring.json");
  RunPlan plan;
  plan.env = EnvKind::model;
  plan.model = file.path;
  const RunInputs in = load_run_inputs(plan, ring(), "ring.json");
  ASSERT_TRUE(in.transitions.has_value());
  EXPECT_FALSE(in.robot.has_value());
  const GridModel g = GridModel::build(ring());
  const TransitionFile written{"ring", "exact", 1, {}, deterministic_model(g, g.goal_cells[0])};
  EXPECT_EQ(transition_json(TransitionFile{"ring", "exact", 1, {}, *in.transitions}), transition_json(written));
}

TEST(RunInputs, AModelOfAnotherWorldIsRefusedNamingTheModelFile) {
  const ModelFile file(ring(), "swarmnav-run-inputs-ring-for-1a.json");
  RunPlan plan;
  plan.env = EnvKind::model;
  plan.model = file.path;
  const WorldDef ten = parse_world(R"({"name": "ten", "size": 10})", "ten.json");
  try {
    load_run_inputs(plan, ten, "ten.json");
    ADD_FAILURE() << "a 3×3 model was accepted for a 10×10 world";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), StartsWith(file.path));
    EXPECT_THAT(e.what(), HasSubstr(": size: the model is for a 3×3 grid"));
  }
}
