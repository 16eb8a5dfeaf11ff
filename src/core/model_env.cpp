#include "core/model_env.hpp"

#include <stdexcept>

namespace swarmnav {

ModelEnv::ModelEnv(const GridModel& model, const TransitionModel& transitions, int agents, std::uint64_t seed,
                   std::uint64_t run)
    : ShadowedEnv(model, agents, seed, run), transitions_(&transitions) {
  if (transitions.grid.n != model.grid.n) throw std::invalid_argument("the transition model is for another grid size");
  if (model.has_movers() || model.goal_motion != GoalMotion::fixed || (model.agents_block && agents > 1))
    throw std::invalid_argument("a transition model cannot carry moving obstacles, a moving goal or blocking agents");
  for (int i = 0; i < agents; ++i) rngs_.push_back(stream_rng(seed, run, stream::model_agent(i)));
  cells_.resize(agents);
  arrived_.resize(agents);
}

const Outcome& draw_outcome(const PairModel& pair, double u) {
  double cumulative = 0.0;
  for (const Outcome& o : pair.outcomes) {
    cumulative += o.probability;
    if (u < cumulative) return o;
  }
  return pair.outcomes.back();
}

void ModelEnv::step(std::span<const Action> actions, std::span<AgentStep> out) {
  // every searching agent draws its own outcome: agents do not interact (shared cells)
  for (int i = 0; i < agent_count(); ++i) {
    cells_[i] = shadow_.cell(i);
    arrived_[i] = 0;
    if (!shadow_.searching(i)) continue;
    const Outcome& o = draw_outcome(transitions_->at(cells_[i], actions[i]), rngs_[i].uniform01());
    AgentStep& s = out[i];
    s.cell = cells_[i] = o.cell;
    s.reward = o.reward;
    s.arrived = o.cell == shadow_.goal_of(i);
    // a transition file records an outcome by its cell and reward: a collision is its reward
    s.collided = o.reward == shadow_.model().rewards.collision;
    arrived_[i] = s.arrived ? 1 : 0;
  }
  shadow_.place_agents(cells_, arrived_);
  shadow_.advance_world();
}

}  // namespace swarmnav
