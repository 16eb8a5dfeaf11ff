// a tuning (docs/tuning.md): each optimiser asked for batches in turn, lockstep, until it has
// spent its budget of evaluations; every round's points of every optimiser evaluated as one
// batch by the caller's evaluator (which may spread them over threads or ranks and read them
// back from an earlier start). The record of every evaluation depends on the seed and the
// objective values alone
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string_view>
#include <vector>

#include "tune/optimizer.hpp"
#include "tune/search_space.hpp"

namespace swarmnav::tune {

enum class Method { genetic, firefly, random };

// as written in specs and in tune.json: ga, firefly, random
std::string_view method_name(Method method);
bool method_from(std::string_view name, Method& out);

struct TuningDef {
  std::vector<ParamRange> space;
  std::vector<Method> methods;
  int budget = 60;  // evaluations per optimiser
  std::uint64_t seed = 1;
  int population = 10;  // GA and Firefly's population, random search's batch
};

// one evaluation: who asked, the how-many-th of its own, where (unit point and values)
struct Evaluation {
  Method method = Method::random;
  int index = 0;
  Point unit;
  std::vector<double> values;  // values_at(space, unit)
  double objective = 0.0;
};

// the objective of every request (objective not yet set), in their order
using BatchEvaluator = std::function<std::vector<double>(std::span<const Evaluation>)>;

struct TuningTrace {
  std::vector<Evaluation> evaluations;  // in the order asked: round by round, optimiser by optimiser
};

// std::invalid_argument for an empty space, no method, a budget or population below 1;
// std::logic_error when the evaluator returns the wrong count or a value that is not finite
TuningTrace run_tuning(const TuningDef& def, const BatchEvaluator& evaluate);

// the lowest objective of `method`'s evaluations (the first among equals); null if none
const Evaluation* best_of(const TuningTrace& trace, Method method);
// the lowest objective seen by evaluation k (0-based) of `method`: its convergence curve
std::vector<double> best_so_far(const TuningTrace& trace, Method method);

}  // namespace swarmnav::tune
