#include "io/run_inputs.hpp"

#include "io/robot_json.hpp"
#include "io/transition_json.hpp"

namespace swarmnav {

RunInputs load_run_inputs(const RunPlan& plan, const WorldDef& world, const std::string& world_source,
                          bool with_robot) {
  RunInputs in;
  if (with_robot || plan.env == EnvKind::physics) {
    in.robot = robot_for(plan.robot);
    in.robot_source = plan.robot.empty() ? kEmbeddedRobotSource : plan.robot;
  }
  if (plan.env == EnvKind::model) {
    in.transitions = load_transition_model(plan.model, world, world_source).model;
  }
  return in;
}

}  // namespace swarmnav
