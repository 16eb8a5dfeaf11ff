#include "tune/tuning.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace swarmnav::tune {

namespace {

constexpr std::array<std::pair<std::string_view, Method>, 3> kMethods{
    {{"ga", Method::genetic}, {"firefly", Method::firefly}, {"random", Method::random}}};

std::unique_ptr<Optimizer> make_optimizer(const TuningDef& def, Method method, int k) {
  const int dimension = static_cast<int>(def.space.size());
  const Rng rng = stream_rng(def.seed, 0, stream::tuner(k));
  switch (method) {
    case Method::genetic: return make_genetic({.population = def.population}, dimension, rng);
    case Method::firefly: return make_firefly({.population = def.population}, dimension, rng);
    case Method::random: break;
  }
  return make_random_search({.batch = def.population}, dimension, rng);
}

void check_def(const TuningDef& def) {
  if (def.space.empty()) throw std::invalid_argument("run_tuning: no parameter to tune");
  if (def.methods.empty()) throw std::invalid_argument("run_tuning: no optimiser");
  if (def.budget < 1 || def.population < 1) throw std::invalid_argument("run_tuning: a budget or population below 1");
}

// one optimiser in a tuning: what it has spent
struct Runner {
  Method method;
  std::unique_ptr<Optimizer> optimizer;
  int spent = 0;
  std::size_t first = 0, count = 0;  // its requests in this round's batch
  bool whole = true;                 // its batch was evaluated whole (not cut by the budget)
};

}  // namespace

std::string_view method_name(Method method) {
  for (const auto& [name, m] : kMethods)
    if (m == method) return name;
  return "?";
}

bool method_from(std::string_view name, Method& out) {
  for (const auto& [n, m] : kMethods)
    if (n == name) return out = m, true;
  return false;
}

TuningTrace run_tuning(const TuningDef& def, const BatchEvaluator& evaluate) {
  check_def(def);
  std::vector<Runner> runners;
  for (std::size_t k = 0; k < def.methods.size(); ++k)
    runners.push_back({def.methods[k], make_optimizer(def, def.methods[k], static_cast<int>(k))});
  TuningTrace trace;
  for (;;) {
    // stage 1: every optimiser with budget left proposes (the last batch cut to the budget)
    std::vector<Evaluation> batch;
    for (Runner& r : runners) {
      r.first = batch.size();
      r.count = 0;
      if (r.spent >= def.budget) continue;
      const std::vector<Point> points = r.optimizer->propose();
      r.whole = static_cast<int>(points.size()) <= def.budget - r.spent;
      for (const Point& unit : points) {
        if (r.spent >= def.budget) break;
        batch.push_back({r.method, r.spent++, unit, values_at(def.space, unit), 0.0});
        ++r.count;
      }
    }
    if (batch.empty()) return trace;
    // stage 2: the batch evaluated by the caller
    const std::vector<double> values = evaluate(batch);
    if (values.size() != batch.size()) throw std::logic_error("run_tuning: the evaluator returned another count");
    for (std::size_t k = 0; k < batch.size(); ++k) {
      if (!std::isfinite(values[k])) throw std::logic_error("run_tuning: an objective value that is not finite");
      batch[k].objective = values[k];
    }
    // stage 3: each optimiser told its values (a cut batch ends it: nothing is proposed after it)
    for (Runner& r : runners)
      if (r.count > 0 && r.whole) r.optimizer->tell(std::span(values).subspan(r.first, r.count));
    trace.evaluations.insert(trace.evaluations.end(), batch.begin(), batch.end());
  }
}

const Evaluation* best_of(const TuningTrace& trace, Method method) {
  const Evaluation* best = nullptr;
  for (const Evaluation& e : trace.evaluations)
    if (e.method == method && (best == nullptr || e.objective < best->objective)) best = &e;
  return best;
}

std::vector<double> best_so_far(const TuningTrace& trace, Method method) {
  std::vector<double> curve;
  for (const Evaluation& e : trace.evaluations)
    if (e.method == method) curve.push_back(curve.empty() ? e.objective : std::min(curve.back(), e.objective));
  return curve;
}

}  // namespace swarmnav::tune
