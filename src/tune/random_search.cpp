#include "tune/optimizer.hpp"
#include "tune/unit_cube.hpp"

namespace swarmnav::tune {

namespace {

class RandomSearch final : public Optimizer {
 public:
  RandomSearch(const RandomSearchDef& def, int dimension, Rng rng) : def_(def), dimension_(dimension), rng_(rng) {}

  std::vector<Point> propose() override {
    std::vector<Point> batch;
    for (int k = 0; k < def_.batch; ++k) batch.push_back(uniform_point(rng_, dimension_));
    return batch;
  }
  void tell(std::span<const double>) override {}

 private:
  RandomSearchDef def_;
  int dimension_;
  Rng rng_;
};

}  // namespace

std::unique_ptr<Optimizer> make_random_search(const RandomSearchDef& def, int dimension, Rng rng) {
  return std::make_unique<RandomSearch>(def, dimension, rng);
}

}  // namespace swarmnav::tune
