#include "render/image.hpp"

#include <gtest/gtest.h>

#include "render/arena_scene.hpp"
#include "render/mesh.hpp"

using namespace swarmnav;
using namespace swarmnav::render;

TEST(Image, PngBytesStartWithTheSignatureAndRepeat) {
  Image a(4, 3, {10, 20, 30});
  a.set(1, 2, {255, 0, 0});
  EXPECT_EQ(a.at(1, 2), (Rgb{255, 0, 0}));
  EXPECT_EQ(a.at(0, 0), (Rgb{10, 20, 30}));
  const std::vector<std::uint8_t> png = encode_png(a);
  ASSERT_GT(png.size(), 8u);
  const std::uint8_t signature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_TRUE(std::equal(signature, signature + 8, png.begin()));
  EXPECT_EQ(png, encode_png(a));
  Image b = a;
  b.set(0, 0, {0, 0, 0});
  EXPECT_NE(png, encode_png(b));
}

TEST(Mesh, TheShippedRobotMeshLoadsWithItsParts) {
  const Mesh m = load_mesh(std::string(SWARMNAV_MODELS_DIR) + "/turtlebot3-burger.obj");
  // scripts/robot_mesh.py writes five groups: chassis, plates, lidar, wheels, caster
  EXPECT_EQ(m.parts.size(), 5u);
  EXPECT_EQ(m.indices.size() % 3, 0u);
  EXPECT_EQ(m.normals.size(), m.positions.size());
  // it stands on the floor and reaches the model's height (0.01 + 0.143 m)
  float low = 1, high = -1;
  for (const auto& p : m.positions) low = std::min(low, p[2]), high = std::max(high, p[2]);
  EXPECT_NEAR(low, 0.0, 1e-4);
  EXPECT_NEAR(high, 0.153, 1e-4);
  EXPECT_THROW(load_mesh("/nonexistent/robot.obj"), std::runtime_error);
}

TEST(ArenaScene, BoxesAndTrajectoriesFollowTheWorld) {
  WorldDef w;
  w.name = "t";
  w.size = 4;
  w.cell_size = 0.5;
  w.start = {0, 0};
  w.goal.cell = {3, 3};
  w.obstacles = {{1, 2}};
  const PoseTrace trace = {{0, 0, 1, 1.0, 0.25, 0.75, 1.57}, {0, 0, 2, 2.0, 0.75, 0.75, 0.0}, {1, 0, 1, 1.0, 9, 9, 0}};
  const ArenaScene s = arena_scene(w, trace, 0);
  EXPECT_DOUBLE_EQ(s.extent, 2.0);
  ASSERT_EQ(s.boxes.size(), 6u);  // floor, four walls, one obstacle
  EXPECT_EQ(s.boxes.back().name, "obstacle-1-2");
  EXPECT_DOUBLE_EQ(s.boxes.back().centre[0], 0.75);
  EXPECT_DOUBLE_EQ(s.boxes.back().centre[1], 1.25);
  ASSERT_EQ(s.robots.size(), 1u);  // rollout 1 is not drawn
  EXPECT_DOUBLE_EQ(s.robots[0].x, 0.75);
  ASSERT_EQ(s.trajectories.size(), 1u);
  EXPECT_EQ(s.trajectories[0].points.size(), 2u);
}
