#include "render/view3d.hpp"

#include <gtest/gtest.h>

#include <set>

#include "../core/test_worlds.hpp"
#include "render/palette.hpp"

using namespace swarmnav;
using namespace swarmnav::render;

TEST(View3d, ShowsTheArenaAndEachRobotWhereItStands) {
  const WorldDef w = fixtures::thesis_world("case-1a");
  // two robots of the first two agents: green at (1.25, 1.25), red at (3.75, 2.25)
  const PoseTrace trace = {{0, 0, 1, 1.0, 1.25, 1.25, 0.3}, {0, 1, 1, 1.0, 3.75, 2.25, -1.0}};
  const ArenaScene scene = arena_scene(w, trace);
  const Mesh robot = load_mesh(std::string(SWARMNAV_MODELS_DIR) + "/turtlebot3-burger.obj");
  const Camera camera = default_camera(scene);
  OsmesaContext gl(640, 640);
  const Image im = draw_arena(gl, scene, &robot, camera);
  // not blank: the floor, walls, robots and sky give many colours, and the floor fills much
  std::set<std::uint32_t> colours;
  int sky = 0;
  const Rgb sky_colour = im.at(0, 0);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const Rgb c = im.at(x, y);
      colours.insert(std::uint32_t{c.r} << 16 | std::uint32_t{c.g} << 8 | c.b);
      sky += c == sky_colour;
    }
  EXPECT_GT(colours.size(), 20u);
  EXPECT_LT(sky, im.width * im.height * 3 / 4);
  // each robot's body, projected with the same camera, has its agent's hue
  auto hue_at = [&](double x, double y) {
    const Point p = project(camera, im.width, im.height, {x, y, 0.08});
    return im.at(static_cast<int>(p.x), static_cast<int>(p.y));
  };
  const Rgb green = hue_at(1.25, 1.25), red = hue_at(3.75, 2.25);
  EXPECT_GT(green.g, green.r + 40);
  EXPECT_GT(green.g, green.b + 40);
  EXPECT_GT(red.r, red.g + 40);
  EXPECT_GT(red.r, red.b + 40);
  // an empty floor cell far from both is the floor's (lit) grey, neither hue
  const Rgb floor = hue_at(0.25, 4.25);
  EXPECT_LT(std::abs(int(floor.r) - int(floor.g)), 20);
  // same input, same pixels
  EXPECT_EQ(encode_png(im), encode_png(draw_arena(gl, scene, &robot, camera)));
}
