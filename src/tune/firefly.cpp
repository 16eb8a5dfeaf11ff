#include <cmath>

#include "tune/optimizer.hpp"
#include "tune/unit_cube.hpp"

namespace swarmnav::tune {

namespace {

class Firefly final : public Optimizer {
 public:
  Firefly(const FireflyDef& def, int dimension, Rng rng)
      : def_(def), dimension_(dimension), rng_(rng), alpha_(def.alpha) {}

  std::vector<Point> propose() override {
    pending_.clear();
    if (swarm_.empty()) {
      for (int k = 0; k < def_.population; ++k) pending_.push_back(uniform_point(rng_, dimension_));
      return pending_;
    }
    for (const Scored& fly : swarm_) pending_.push_back(moved(fly));
    alpha_ *= def_.alpha_decay;
    return pending_;
  }

  void tell(std::span<const double> values) override {
    swarm_.clear();
    for (std::size_t k = 0; k < pending_.size(); ++k) swarm_.push_back({pending_[k], values[k]});
  }

 private:
  // towards every brighter firefly of the last generation in turn (their positions as they
  // were), then a step of the random walk
  Point moved(const Scored& fly) {
    Point x = fly.x;
    for (const Scored& other : swarm_) {
      if (!(other.value < fly.value)) continue;
      double r2 = 0.0;
      for (int d = 0; d < dimension_; ++d) r2 += (other.x[d] - x[d]) * (other.x[d] - x[d]);
      const double beta = def_.beta0 * std::exp(-def_.absorption * r2);
      for (int d = 0; d < dimension_; ++d) x[d] += beta * (other.x[d] - x[d]);
    }
    for (int d = 0; d < dimension_; ++d) x[d] += alpha_ * (rng_.uniform01() - 0.5);
    clamp_to_cube(x);
    return x;
  }

  FireflyDef def_;
  int dimension_;
  Rng rng_;
  double alpha_;
  std::vector<Scored> swarm_;  // the last generation, evaluated, in its order
  std::vector<Point> pending_;
};

}  // namespace

std::unique_ptr<Optimizer> make_firefly(const FireflyDef& def, int dimension, Rng rng) {
  return std::make_unique<Firefly>(def, dimension, rng);
}

}  // namespace swarmnav::tune
