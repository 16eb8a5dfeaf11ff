#include "python/cell_env.hpp"

#include <stdexcept>

#include "experiment/experiment.hpp"
#include "io/input_error.hpp"
#include "io/run_inputs.hpp"
#include "io/spec_json.hpp"
#include "io/world_json.hpp"
#include "physics/physics_env.hpp"
#include "render/gl_draw.hpp"
#include "render/osmesa_context.hpp"
#include "render/snapshot.hpp"

namespace swarmnav::python {

EnvInputs read_env_inputs(const CellEnvDef& def) {
  LoadedWorld loaded = load_world_or_default(def.world);
  ParamSet set;
  for (const std::string& s : def.settings) {
    const std::string name = s.substr(0, s.find('='));
    for (const char* own : {"algo", "agents", "runs", "attempts", "seed", "env", "max_steps"})
      if (name == own)
        throw InputError(
            "settings", name,
            "is not a setting of an env (seeds go to reset(seed=...); agents, env, max_steps are arguments)");
    set.apply_setting(s, "settings");
  }
  set.apply_setting("agents=" + std::to_string(def.agents), "agents");
  set.apply_setting("env=" + def.env, "env");
  set.apply_setting("max_steps=" + std::to_string(def.max_steps), "max_steps");
  set.check();
  if (set.params.plan.env == EnvKind::model) throw InputError("env", "", "must be grid or physics (got model)");
  // what `swarmnav run` refuses for a world and its agents (room, own goals, robot size)
  RunInputs files = load_run_inputs(set.params.plan, loaded.world, loaded.source);
  check_experiment(loaded.world, loaded.source, set.params, files, 1, {});
  return {std::move(loaded.world), std::move(loaded.source), set.params, std::move(files)};
}

CellEnv::CellEnv(const CellEnvDef& def) : in_(read_env_inputs(def)) {
  model_ = run_model(in_.world, in_.params.plan);
  observer_ = Observer(in_.params.learn.observation, model_);
  previous_.assign(static_cast<std::size_t>(def.agents), kNoPreviousAction);
  physical_ = in_.params.plan.env == EnvKind::physics;
  outcome_.resize(def.agents);
  actions_.resize(def.agents);
  was_searching_.resize(def.agents);
  paths_.resize(def.agents);
  rebuild(0);
}

CellEnv::~CellEnv() = default;

// the one place that chooses between the cell model and the robots
template <class F>
decltype(auto) CellEnv::with_env(F&& f) const {
  return physical_ ? f(*physics_) : f(*grid_);
}

void CellEnv::rebuild(std::uint64_t seed) {
  // run 0 of `seed`: the streams `swarmnav run --seed` gives its first run
  if (physical_)
    physics_ = std::make_unique<physics::PhysicsEnv>(in_.world, model_, robot_of(in_.files), agents(), seed, 0,
                                                     physics::PrimitiveParams{}, in_.params.plan.noise);
  else
    grid_ = std::make_unique<GridEnv>(model_, agents(), seed, 0);
}

void CellEnv::reset(std::optional<std::uint64_t> seed) {
  if (seed) rebuild(*seed);
  if (physical_)
    physics_->reset();
  else
    grid_->reset();
  for (int i = 0; i < agents(); ++i) {
    outcome_[i] = {cell(i), 0.0, false};
    paths_[i].assign(1, cell(i));
    previous_[i] = kNoPreviousAction;
  }
  started_ = true;
}

void CellEnv::step(std::span<const int> actions) {
  if (!started_) throw std::invalid_argument("step() before reset(): call reset() first");
  if (done()) throw std::invalid_argument("the episode has ended: call reset() first");
  if (static_cast<int>(actions.size()) != agents())
    throw std::invalid_argument("expected " + std::to_string(agents()) + " actions (got " +
                                std::to_string(actions.size()) + ")");
  for (int i = 0; i < agents(); ++i) {
    if (actions[i] < 0 || actions[i] >= kActionCount)
      throw std::invalid_argument("action must be 0 (up), 1 (down), 2 (left) or 3 (right) (got " +
                                  std::to_string(actions[i]) + ")");
    actions_[i] = static_cast<Action>(actions[i]);
  }
  // the outcomes of agents that arrived earlier stay as they were: no reward, no move
  for (int i = 0; i < agents(); ++i) was_searching_[i] = searching(i);
  if (physical_)
    physics_->step(actions_, outcome_);
  else
    grid_->step(actions_, outcome_);
  for (int i = 0; i < agents(); ++i) {
    if (!was_searching_[i]) {
      outcome_[i] = {outcome_[i].cell, 0.0, false};
    } else {
      paths_[i].push_back(outcome_[i].cell);
      previous_[i] = remembered(actions_[i]);
    }
  }
}

int CellEnv::observation(int agent) const {
  const int goal = with_env([&](const auto& e) { return e.goal_of(agent); });
  return observer_.state(cell(agent), goal, previous_[agent]);
}

int CellEnv::cell(int agent) const {
  return with_env([&](const auto& e) { return e.cell(agent); });
}
bool CellEnv::searching(int agent) const {
  return with_env([&](const auto& e) { return e.searching(agent); });
}
int CellEnv::steps() const {
  return with_env([](const auto& e) { return e.steps(); });
}
int CellEnv::goal() const {
  return with_env([](const auto& e) { return e.goal(); });
}
bool CellEnv::done() const {
  return with_env([&](const auto& e) { return e.searching_count() == 0 || e.steps() >= max_steps(); });
}
bool CellEnv::truncated() const {
  return with_env([&](const auto& e) { return e.searching_count() > 0 && e.steps() >= max_steps(); });
}

render::Image CellEnv::render(int size) {
  if (size < 64 || size > 4096)
    throw std::invalid_argument("render size must be in 64..4096 (got " + std::to_string(size) + ")");
  // the world as it is now: moving obstacles on their current cells, the current goal
  WorldDef now = in_.world;
  const std::vector<int>& movers =
      with_env([](const auto& e) -> const std::vector<int>& { return e.obstacle_cells(); });
  for (std::size_t j = 0; j < movers.size() && j < now.moving_obstacles.size(); ++j)
    now.moving_obstacles[j].start = model_.grid.cell(movers[j]);
  if (in_.world.goal_moves() && !in_.world.own_goals()) {
    now.goal.motion = GoalMotion::fixed;  // drawn as one goal cell, the band still shaded
    now.goal.cell = model_.grid.cell(goal());
  }
  render::SnapshotDef def;
  def.title = in_.world.name + ", step " + std::to_string(steps());
  def.size = size;
  for (int i = 0; i < agents(); ++i) {
    render::AgentPath path{i, {}};
    for (int c : paths_[i]) path.cells.push_back(model_.grid.cell(c));
    def.paths.push_back(std::move(path));
  }
  const render::DrawList list = render::snapshot_draw_list(now, def);
  if (!gl_ || gl_->width() != list.width || gl_->height() != list.height)
    gl_ = std::make_unique<render::OsmesaContext>(list.width, list.height);
  return render::draw_picture(*gl_, list);
}

}  // namespace swarmnav::python
