// RunInputs: the definitions a run reads beside its world and parameters, loaded at the door (the
// CLI, the Python module, a sweep's spec: io/run_inputs.hpp). The experiment takes these and never
// opens the files the parameters name (docs/architecture.md "Inputs at the door")
#pragma once

#include <optional>
#include <string>

#include "core/robot_def.hpp"
#include "core/transition_model.hpp"

namespace swarmnav {

struct RunInputs {
  std::optional<RobotDef> robot;               // runs on the robots and the twin: the named model, or the built-in one
  std::string robot_source;                    // the robot's file, or the built-in robot's name, for messages
  std::optional<TransitionModel> transitions;  // env model: the calibrated model, checked against the world
};

}  // namespace swarmnav
