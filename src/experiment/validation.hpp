// grid -> physics validation (the physics issue): a policy trained on the cell model is
// executed by the robots; one policy per rollout (run k of the seed), each driven once
#pragma once

#include <string>

#include "core/stop.hpp"
#include "core/world_def.hpp"
#include "io/validation.hpp"
#include "learn/params.hpp"

namespace swarmnav {

// plan.algo must name one independent learner, and the robot must fit its slot: InputError
void check_validation(const WorldDef& world, const std::string& world_source, const ExperimentParams& params,
                      int rollouts, int threads);

// check_validation, then the rollouts
// (with `stop` set the rollouts unwind with Interrupted; with `reuse_drives` and robots
// without noise, a rollout whose policy makes every decision of an earlier drive takes that
// drive's outcome instead of driving again: the same report either way, tested)
ValidationReport validate_on_robots(const WorldDef& world, const std::string& world_source,
                                    const ExperimentParams& params, int rollouts, int threads,
                                    const StopFlag* stop = nullptr, bool reuse_drives = true);

}  // namespace swarmnav
