// the world parser and validator; a world they accept must also build its cell model and
// its optimal paths (what every run does next)
#include "core/grid_model.hpp"
#include "core/optimum.hpp"
#include "fuzz_target.hpp"
#include "io/input_error.hpp"
#include "io/world_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarmnav;
  WorldDef world;
  try {
    world = parse_world(fuzz::text_of(data, size), "fuzz.json");
  } catch (const InputError&) {
    return 0;  // refused with a message: fine
  }
  // keep each input cheap: the model of a 1000x1000 grid is valid but slow to fuzz, and the
  // joint search of two blocking agents grows with the square of the cells
  if (world.size > 32) return 0;
  const GridModel model = GridModel::build(world);
  for (int agents : {1, 2}) {
    if (agents == 2 && world.size > 8) break;
    if (model.start_cells(agents).empty()) continue;
    if (world.own_goals() && static_cast<int>(world.agents.size()) != agents) continue;
    (void)optimal_makespans(model, agents);
  }
  return 0;
}
