// the door's half of RunInputs (core/run_inputs.hpp): the files a run's parameters name, read and
// checked against its world before anything runs
#pragma once

#include <string>

#include "core/run_inputs.hpp"
#include "core/world_def.hpp"
#include "learn/params.hpp"

namespace swarmnav {

// the robot when `with_robot` or the plan runs on the robots (plan.robot, or the built-in one),
// the transition model when the plan runs on one (plan.model, checked against the world);
// InputError naming the file and the field
RunInputs load_run_inputs(const RunPlan& plan, const WorldDef& world, const std::string& world_source,
                          bool with_robot = false);

}  // namespace swarmnav
