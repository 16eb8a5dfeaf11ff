// ask-and-tell optimisers over the unit cube (docs/tuning.md "The optimisers"): an optimiser
// proposes a batch of points, the caller evaluates them (in any order, on any number of
// threads or ranks) and tells it their objective values, lower being better. Everything an
// optimiser draws comes from the generator it was given, and it sees nothing but the values
// told: the same seed and values give the same proposals, however the batch was evaluated
#pragma once

#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "core/rng.hpp"

namespace swarmnav::tune {

using Point = std::vector<double>;  // in [0, 1]^d

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  // the next batch to evaluate (never empty)
  virtual std::vector<Point> propose() = 0;
  // the objective of every point of the last batch, in its order
  virtual void tell(std::span<const double> values) = 0;
};

// a generational genetic algorithm: tournament selection, blend crossover (BLX-alpha),
// Gaussian mutation, the best kept unchanged (and not evaluated again)
struct GeneticDef {
  int population = 10;
  int tournament = 2;            // contestants drawn per parent
  double crossover = 0.9;        // probability that two parents are blended (else the first is copied)
  double blend = 0.5;            // BLX-alpha: a child's coordinate drawn within the parents' span widened by this share
  double mutation = -1.0;        // probability per coordinate (negative: 1 / dimension)
  double mutation_sigma = 0.05;  // in unit-cube coordinates
  int elite = 1;                 // the best carried into the next generation as they are
};

// Yang's firefly algorithm, every firefly of a generation moved from the positions and
// brightness of the last (so that a generation is one batch): towards each brighter one by
// beta0 exp(-gamma r^2) of the way, plus alpha (u - 1/2) per coordinate; the brightest walks
// at random; alpha shrinks by alpha_decay each generation
struct FireflyDef {
  int population = 10;
  double beta0 = 1.0;
  double absorption = 1.0;  // gamma, in unit-cube distances
  double alpha = 0.2;
  double alpha_decay = 0.93;
};

// uniform points in batches of `batch`
struct RandomSearchDef {
  int batch = 10;
};

std::unique_ptr<Optimizer> make_genetic(const GeneticDef& def, int dimension, Rng rng);
std::unique_ptr<Optimizer> make_firefly(const FireflyDef& def, int dimension, Rng rng);
std::unique_ptr<Optimizer> make_random_search(const RandomSearchDef& def, int dimension, Rng rng);

}  // namespace swarmnav::tune
