#include "learn/algorithm.hpp"

#include <array>

namespace swarmnav {

namespace {
constexpr std::array<AlgorithmDef, 2> kAlgorithms{{
    {"q", "Q-learning", TdTarget::q_max, 1},
    {"sarsa", "SARSA", TdTarget::sarsa, 1},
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
      if (agents >= a.min_agents) out.push_back(&a);
    return std::nullopt;
  }
  while (!spec.empty()) {
    const auto comma = spec.find(',');
    const std::string_view name = spec.substr(0, comma);
    spec = comma == std::string_view::npos ? std::string_view{} : spec.substr(comma + 1);
    const AlgorithmDef* a = find_algorithm(name);
    if (!a) return FieldError{"algo", "unknown algorithm '" + std::string(name) + "' (known: " + known_names() + ")"};
    if (agents < a->min_agents)
      return FieldError{"algo", std::string(a->name) + " needs at least " + std::to_string(a->min_agents) + " agents"};
    for (const AlgorithmDef* seen : out)
      if (seen == a) return FieldError{"algo", "algorithm '" + std::string(name) + "' is listed twice"};
    out.push_back(a);
  }
  if (out.empty()) return FieldError{"algo", "no algorithm named"};
  return std::nullopt;
}

}  // namespace swarmnav
