// the search optimum as JSON, shared by `swarmnav solve` and summary.json
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include "core/search_optimum.hpp"

namespace swarmnav {

// the search optimum of a model's goal, if it has one to compute: a goal band that moves per
// attempt; none for a fixed goal (its optimum is the goal-known one) or one that moves per step
std::optional<SearchOptimum> search_optimum_of(const GridModel& model, int agents);

// {"expected", "exact", "method", "first", "last", "cell_policy", "walk"}; for a goal that moves
// per step {"applies": false, "reason"}; null for a fixed goal
nlohmann::ordered_json search_optimum_json(const GridModel& model, const std::optional<SearchOptimum>& search);

}  // namespace swarmnav
