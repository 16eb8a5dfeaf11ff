#include <algorithm>
#include <numeric>

#include "tune/optimizer.hpp"
#include "tune/unit_cube.hpp"

namespace swarmnav::tune {

namespace {

class Genetic final : public Optimizer {
 public:
  Genetic(const GeneticDef& def, int dimension, Rng rng) : def_(def), dimension_(dimension), rng_(rng) {
    if (def_.mutation < 0.0) def_.mutation = 1.0 / dimension_;
  }

  std::vector<Point> propose() override {
    pending_.clear();
    if (population_.empty()) {
      for (int k = 0; k < def_.population; ++k) pending_.push_back(uniform_point(rng_, dimension_));
      return pending_;
    }
    const int children = std::max(1, def_.population - def_.elite);
    for (int k = 0; k < children; ++k) pending_.push_back(child());
    return pending_;
  }

  void tell(std::span<const double> values) override {
    std::vector<Scored> next;
    // the elite as they were (population_ is sorted best first), then the children
    const std::size_t kept = population_.empty() ? 0 : static_cast<std::size_t>(def_.elite);
    for (std::size_t k = 0; k < std::min(kept, population_.size()); ++k) next.push_back(population_[k]);
    for (std::size_t k = 0; k < pending_.size(); ++k) next.push_back({pending_[k], values[k]});
    sort_best_first(next);
    next.resize(std::min(next.size(), static_cast<std::size_t>(def_.population)));
    population_ = std::move(next);
  }

 private:
  // the best of `tournament` members drawn with replacement (the first drawn among equals)
  const Point& select_parent() {
    std::size_t best = rng_.below(static_cast<std::uint32_t>(population_.size()));
    for (int k = 1; k < def_.tournament; ++k) {
      const std::size_t other = rng_.below(static_cast<std::uint32_t>(population_.size()));
      if (population_[other].value < population_[best].value) best = other;
    }
    return population_[best].x;
  }

  Point child() {
    const Point& a = select_parent();
    const Point& b = select_parent();
    Point x = a;
    if (rng_.uniform01() < def_.crossover)
      for (int d = 0; d < dimension_; ++d) {
        const double lo = std::min(a[d], b[d]), span = std::max(a[d], b[d]) - lo;
        x[d] = lo - def_.blend * span + rng_.uniform01() * (1.0 + 2.0 * def_.blend) * span;
      }
    for (int d = 0; d < dimension_; ++d)
      if (rng_.uniform01() < def_.mutation) x[d] += def_.mutation_sigma * approx_normal(rng_);
    clamp_to_cube(x);
    return x;
  }

  GeneticDef def_;
  int dimension_;
  Rng rng_;
  std::vector<Scored> population_;  // evaluated, best first
  std::vector<Point> pending_;
};

}  // namespace

std::unique_ptr<Optimizer> make_genetic(const GeneticDef& def, int dimension, Rng rng) {
  return std::make_unique<Genetic>(def, dimension, rng);
}

}  // namespace swarmnav::tune
