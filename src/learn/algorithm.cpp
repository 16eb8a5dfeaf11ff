#include "learn/algorithm.hpp"

#include <array>

namespace swarmnav {

namespace {
using T = TdTarget;
constexpr std::array<AlgorithmDef, 13> kAlgorithms{{
    {"q", "Q-learning", T::q_max, false, false, 1},
    {"sarsa", "SARSA", T::sarsa, false, false, 1},
    {"phe-q", "Phe-Q", T::q_max, true, false, 1},
    {"phe-sarsa", "Phe-SARSA", T::sarsa, true, false, 1},
    {"q-swarm", "Q-Swarm", T::q_max, false, true, 2},
    {"sarsa-swarm", "SARSA-Swarm", T::sarsa, false, true, 2},
    {"phe-q-swarm", "Phe-Q-Swarm", T::q_max, true, true, 2},
    {"phe-sarsa-swarm", "Phe-SARSA-Swarm", T::sarsa, true, true, 2},
    {"ffq", "Friend-Q", T::q_max, false, false, 2, 2, Learner::friend_q},
    {"foe-q", "Foe-Q", T::q_max, false, false, 2, 2, Learner::foe_q},
    // Foe-Q for two agents is Littman's Minimax-Q (thesis eq. 4.2): the same learner by its name
    {"minimax-q", "Minimax-Q", T::q_max, false, false, 2, 2, Learner::foe_q},
    {"nash-q", "Nash-Q", T::q_max, false, false, 2, 2, Learner::nash_q},
    {"wolf-phc", "WoLF-PHC", T::q_max, false, false, 1, 1 << 30, Learner::wolf_phc},
}};

std::string known_names() {
  std::string names;
  for (const auto& a : kAlgorithms) names += (names.empty() ? "" : ", ") + std::string(a.name);
  return names + ", all";
}
}  // namespace

std::span<const AlgorithmDef> all_algorithms() { return kAlgorithms; }

const AlgorithmDef* find_algorithm(std::string_view name) {
  for (const auto& a : kAlgorithms)
    if (a.name == name) return &a;
  return nullptr;
}

std::optional<FieldError> resolve_algorithms(std::string_view spec, int agents, std::vector<const AlgorithmDef*>& out) {
  out.clear();
  if (spec == "all") {
    for (const auto& a : kAlgorithms)
      if (a.learner == Learner::table && agents >= a.min_agents && agents <= a.max_agents) out.push_back(&a);
    return std::nullopt;
  }
  while (!spec.empty()) {
    const auto comma = spec.find(',');
    const std::string_view name = spec.substr(0, comma);
    spec = comma == std::string_view::npos ? std::string_view{} : spec.substr(comma + 1);
    const AlgorithmDef* a = find_algorithm(name);
    if (!a) return FieldError{"algo", "unknown algorithm '" + printable(name) + "' (known: " + known_names() + ")"};
    if (agents < a->min_agents || agents > a->max_agents) {
      const std::string range = a->min_agents == a->max_agents ? "exactly " + std::to_string(a->min_agents)
                                : a->max_agents >= (1 << 30)
                                    ? "at least " + std::to_string(a->min_agents)
                                    : std::to_string(a->min_agents) + " to " + std::to_string(a->max_agents);
      return FieldError{"algo",
                        std::string(a->name) + " needs " + range + " agents (got " + std::to_string(agents) + ")"};
    }
    for (const AlgorithmDef* seen : out)
      if (seen == a) return FieldError{"algo", "algorithm '" + std::string(name) + "' is listed twice"};
    out.push_back(a);
  }
  if (out.empty()) return FieldError{"algo", "no algorithm named"};
  return std::nullopt;
}

}  // namespace swarmnav
