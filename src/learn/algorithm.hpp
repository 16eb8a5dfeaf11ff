// the algorithm registry: an algorithm is a TD target composed with two optional mechanisms,
// the pheromone belief (Phe-*) and the swarm exchange (*-Swarm); the learners of trainers of
// their own (Friend-Q, Foe-Q alias Minimax-Q, Nash-Q, WoLF-PHC) are registered beside them and
// run by name only
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/field_error.hpp"

namespace swarmnav {

enum class TdTarget {
  q_max,  // r + gamma max_a' Q(s', a')            (Q-learning, thesis 3.21)
  sarsa,  // r + gamma Q(s', a'), a' taken next    (SARSA, thesis 3.24)
};

// who trains it: Trainer (the table learners, the thesis's chapter 5), or a trainer of its own
enum class Learner { table, friend_q, foe_q, nash_q, wolf_phc };

struct AlgorithmDef {
  std::string_view name;
  std::string_view title;  // for tables and legends
  TdTarget target = TdTarget::q_max;
  bool pheromone = false;  // the belief term xi B(s', a') in the target
  bool swarm = false;      // the PSO exchange of Q tables between agents
  int min_agents = 1;
  int max_agents = 1 << 30;
  Learner learner = Learner::table;  // any other: not part of "all"
};

// every registered algorithm, in the order tables list them
std::span<const AlgorithmDef> all_algorithms();
const AlgorithmDef* find_algorithm(std::string_view name);

// "all", one name or a comma-separated list -> the algorithms to run for `agents` agents;
// "all" is every independent learner that fits; an unknown name or one that does not fit
// the agent count is an error on field "algo"
std::optional<FieldError> resolve_algorithms(std::string_view spec, int agents, std::vector<const AlgorithmDef*>& out);

}  // namespace swarmnav
