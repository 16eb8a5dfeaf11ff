// the algorithm registry: an algorithm is a TD target composed with optional mechanisms
// (the pheromone belief and the swarm exchange arrive with the hybrid-learner issue)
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

struct AlgorithmDef {
  std::string_view name;
  std::string_view title;  // for tables and legends
  TdTarget target = TdTarget::q_max;
  int min_agents = 1;
};

// every registered algorithm, in the order tables list them
std::span<const AlgorithmDef> all_algorithms();
const AlgorithmDef* find_algorithm(std::string_view name);

// "all", one name or a comma-separated list -> the algorithms to run for `agents` agents;
// an unknown name or one that needs more agents is an error on field "algo"
std::optional<FieldError> resolve_algorithms(std::string_view spec, int agents, std::vector<const AlgorithmDef*>& out);

}  // namespace swarmnav
