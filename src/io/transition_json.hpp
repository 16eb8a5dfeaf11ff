// transition-model files written by `swarmnav calibrate` (format in docs/formats.md "Transition
// transition model"): one JSON object with what was calibrated and one line per pair
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/robot_def.hpp"
#include "core/transition_model.hpp"
#include "core/world_def.hpp"

namespace swarmnav {

// a model with what it was measured on
struct TransitionFile {
  std::string world;  // the world's name
  std::string robot;  // the robot model's name
  std::uint64_t seed = 1;
  RobotNoise noise;
  TransitionModel model;
  int walks = 0, walk_length = 0;  // the walks along the robot's paths that added samples
  friend bool operator==(const TransitionFile&, const TransitionFile&);
};

std::string transition_json(const TransitionFile& file);
// written atomically (a temporary beside it, renamed into place)
void write_transition_model(const std::string& path, const TransitionFile& file);

// strict reading: unknown or missing keys, cells outside the grid, probabilities outside
// [0, 1] or not summing to 1 (within 1e-9), a pair given twice: InputError naming the field
TransitionFile parse_transition_model(std::string_view text, const std::string& source);
TransitionFile load_transition_model(const std::string& path);

// a model used with a world must be for it: the same size and goal, every free non-goal
// cell modelled, no pair or outcome on an obstacle; InputError naming `source` and the field
void check_model_for_world(const TransitionFile& file, const std::string& source, const WorldDef& world,
                           const std::string& world_source);
// both: what `run --env model` reads
TransitionFile load_transition_model(const std::string& path, const WorldDef& world, const std::string& world_source);

}  // namespace swarmnav
