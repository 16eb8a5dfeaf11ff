// the 3-D view (stage two for an ArenaScene): a perspective camera over the lit arena, the
// obstacle boxes, each robot's mesh at its pose, trajectories as lines on the floor
#pragma once

#include "render/arena_scene.hpp"
#include "render/draw_list.hpp"
#include "render/mesh.hpp"
#include "render/osmesa_context.hpp"

namespace swarmnav::render {

struct Camera {
  Vec3 eye{0, 0, 1}, target{0, 0, 0}, up{0, 0, 1};
  double fov_y_deg = 40.0;
};

// from the south-west corner, above, looking at the arena's centre
Camera default_camera(const ArenaScene& scene);

// draws `scene` into the context's frame; robots use `robot_mesh`, or a box of the given
// footprint when it is null
Image draw_arena(OsmesaContext& context, const ArenaScene& scene, const Mesh* robot_mesh, const Camera& camera,
                 Vec3 footprint_half = {0.07, 0.09, 0.1});

// where a world point lands in a width x height picture of `camera` (row 0 on top)
Point project(const Camera& camera, int width, int height, Vec3 point);

}  // namespace swarmnav::render
