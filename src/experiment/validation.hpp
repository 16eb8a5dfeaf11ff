// grid -> physics validation: a policy trained on the cell model (or on a calibrated model, or on
// the robots: plan.env) is executed by the robots; one policy per rollout (run k of the seed), each driven once
#pragma once

#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "core/run_inputs.hpp"
#include "core/stop.hpp"
#include "core/world_def.hpp"
#include "io/validation.hpp"
#include "learn/params.hpp"
#include "learn/q_table.hpp"

namespace swarmnav {

// what validate trains on, in words ("the cell model", "the calibrated transition model", "the robots")
std::string trained_on(EnvKind env);
// plan.algo must name one independent learner, and the robot (inputs.robot, which the door loads
// whatever plan.env is) must fit its slot: InputError
void check_validation(const WorldDef& world, const std::string& world_source, const ExperimentParams& params,
                      const RunInputs& inputs, int rollouts, int threads);

// the drives made so far in one world with one agent count, robot, seed and step cap: a
// rollout whose greedy policy makes every decision of one of them (agent, cell read, action,
// in order) goes exactly as it went (the engine is deterministic, and robots without noise
// draw nothing), so it takes that drive's outcome instead of driving again. Thread-safe.
class DriveCache {
 public:
  struct Drive;  // a drive's decisions and outcome (validation.cpp)
  DriveCache();
  ~DriveCache();
  std::shared_ptr<const Drive> find(std::span<const QTable> tables) const;
  void add(std::shared_ptr<const Drive> drive);

 private:
  mutable std::mutex lock_;
  std::vector<std::shared_ptr<const Drive>> drives_;
};

// check_validation, then the rollouts
// (with `stop` set the rollouts unwind with Interrupted; with `reuse_drives` and robots
// without noise, drives are reused through `drives`, or a cache of this call's own when it is
// null: the same report either way, tested. A sweep shares one cache among the jobs of a
// world and agent count, which differ only in the learner). With `record_scans` every lidar
// scan is kept (report.scan_trace) and no drive is reused: each rollout's sensor noise is its own
ValidationReport validate_on_robots(const WorldDef& world, const std::string& world_source,
                                    const ExperimentParams& params, const RunInputs& inputs, int rollouts, int threads,
                                    const StopFlag* stop = nullptr, bool reuse_drives = true,
                                    DriveCache* drives = nullptr, bool record_scans = false);

}  // namespace swarmnav
