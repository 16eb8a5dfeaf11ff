// small worlds built in code for the tests
#pragma once

#include <string>

#include "core/world_def.hpp"
#include "io/world_json.hpp"

namespace swarmnav::fixtures {

inline WorldDef thesis_world(const std::string& name) {
  return load_world(std::string(SWARMNAV_WORLDS_DIR) + "/" + name + ".json");
}

inline WorldDef empty_world(int size) { return default_world(size); }

}  // namespace swarmnav::fixtures
