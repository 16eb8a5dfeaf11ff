// CellEnv: one world and its agents behind the flat reset/step contract the Python module
// exposes (Gymnasium and PettingZoo style), on the exact cell model or on robots in Bullet.
// The learner sees what the thesis's learners see: each agent's cell, its reward, whether it
// arrived; its observation is the cell, or with the setting `observation` the state a built-in
// learner would read (the cell with the goal's cell, or with the agent's previous action);
// the env owns the seeding (a reset with a seed starts the streams of run 0 of that
// seed, as `swarmnav run --seed` does) and the step cap (truncation).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/grid_env.hpp"
#include "core/grid_model.hpp"
#include "core/robot_def.hpp"
#include "core/run_inputs.hpp"
#include "core/world_def.hpp"
#include "learn/observation.hpp"
#include "learn/params.hpp"
#include "render/image.hpp"

namespace swarmnav::physics {
class PhysicsEnv;
}
namespace swarmnav::render {
class OsmesaContext;
}

namespace swarmnav::python {

struct CellEnvDef {
  std::string world;  // a world file; empty: the built-in case I(a)
  int agents = 1;
  std::string env = "grid";           // grid | physics
  int max_steps = 5000;               // an episode is truncated at this step
  std::vector<std::string> settings;  // name=value, as `swarmnav run --set` (robot, wheel_noise, ...)
};

// the world and parameters of an env, read and checked as `swarmnav run` checks them
// (InputError naming the file or the setting); the settings may not hold what belongs to
// an experiment or to reset() (algo, agents, runs, attempts, seed, env, max_steps)
struct EnvInputs {
  WorldDef world;
  std::string source;
  ExperimentParams params;
  RunInputs files;  // the robot, for an env on the robots
};
EnvInputs read_env_inputs(const CellEnvDef& def);

class CellEnv {
 public:
  // reads and checks everything (InputError naming the file or the setting)
  explicit CellEnv(const CellEnvDef& def);
  ~CellEnv();
  CellEnv(const CellEnv&) = delete;
  CellEnv& operator=(const CellEnv&) = delete;

  // a new episode; with a seed, the random streams restart from it (goal draws, moving
  // obstacles, robot noise), without one they go on
  void reset(std::optional<std::uint64_t> seed = {});
  // actions[i] of every agent (those no longer searching are ignored); std::invalid_argument
  // for an action outside 0..3 or a step after the episode ended
  void step(std::span<const int> actions);

  int agents() const { return static_cast<int>(outcome_.size()); }
  int side() const { return model_.grid.n; }
  int cell(int agent) const;
  // the state the built-in learners would read (learn/observation.hpp), in [0, states())
  int observation(int agent) const;
  int states() const { return observer_.states(); }
  bool searching(int agent) const;
  bool done() const;       // every agent arrived, or the cap was reached
  bool truncated() const;  // the cap reached with an agent still searching
  int steps() const;
  int goal() const;
  int max_steps() const { return in_.params.plan.max_steps; }
  const AgentStep& outcome(int agent) const { return outcome_[agent]; }
  bool collided(int agent) const { return outcome_[agent].collided; }
  const WorldDef& world() const { return in_.world; }
  const std::string& world_source() const { return in_.source; }
  bool physical() const { return physical_; }

  // a top-down picture of the moment: obstacles where they are now, the goal, each agent's
  // cells since the reset (OSMesa off-screen, `size` pixels square)
  render::Image render(int size);

 private:
  template <class F>
  decltype(auto) with_env(F&& f) const;
  void rebuild(std::uint64_t seed);

  EnvInputs in_;
  GridModel model_;
  bool physical_ = false;
  std::unique_ptr<GridEnv> grid_;
  std::unique_ptr<physics::PhysicsEnv> physics_;
  std::vector<AgentStep> outcome_;
  std::vector<Action> actions_;
  std::vector<std::uint8_t> was_searching_;
  std::vector<std::vector<int>> paths_;  // per agent, its cells since the reset
  Observer observer_;
  std::vector<int> previous_;  // per agent, its memory of its previous action
  std::unique_ptr<render::OsmesaContext> gl_;
  bool started_ = false;
};

}  // namespace swarmnav::python
