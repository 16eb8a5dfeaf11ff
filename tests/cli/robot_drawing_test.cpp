#include "cli/robot_drawing.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "io/input_error.hpp"

using namespace swarmnav;

namespace {
// the working directory for a block, restored after it
struct InDirectory {
  explicit InDirectory(const std::filesystem::path& dir) : saved(std::filesystem::current_path()) {
    std::filesystem::current_path(dir);
  }
  ~InDirectory() { std::filesystem::current_path(saved); }
  std::filesystem::path saved;
};
}  // namespace

TEST(RobotDrawing, AModelFileIsDrawnWithItsUrdfVisuals) {
  const RobotDrawing r = cli::robot_drawing(std::string(SWARMNAV_MODELS_DIR) + "/turtlebot3-burger.json");
  ASSERT_TRUE(r.mesh.has_value());
  EXPECT_FALSE(r.mesh->indices.empty());
  EXPECT_EQ(r.note.rfind("robots drawn with the model's visuals (", 0), 0u) << r.note;
  EXPECT_NE(r.note.find("turtlebot3-burger.obj"), std::string::npos) << r.note;
}

TEST(RobotDrawing, TheBuiltInRobotFindsItsMeshesOnlyBesideTheSourceTree) {
  {
    const InDirectory beside(std::filesystem::path(SWARMNAV_MODELS_DIR).parent_path());
    EXPECT_TRUE(cli::robot_drawing("").mesh.has_value());
  }
  const InDirectory elsewhere(std::filesystem::temp_directory_path());
  const RobotDrawing r = cli::robot_drawing("");
  EXPECT_FALSE(r.mesh.has_value());
  EXPECT_EQ(r.note.rfind("robots as chassis boxes (the built-in robot's ", 0), 0u) << r.note;
}

TEST(RobotDrawing, AnUnreadableModelIsAnInputError) {
  EXPECT_THROW(cli::robot_drawing(std::string(SWARMNAV_MODELS_DIR) + "/no-such-robot.json"), InputError);
}
