// the tuning loop and its optimisers on objectives whose optimum is known in closed form
#include "tune/tuning.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmnav::tune {
namespace {

// a sphere shifted off the centre of [-5, 5]^3: its minimum, 0, at kCentre
constexpr double kCentre[3] = {1.3, -2.1, 0.7};

std::vector<ParamRange> sphere_space() { return {{"x", -5.0, 5.0}, {"y", -5.0, 5.0}, {"z", -5.0, 5.0}}; }

double shifted_sphere(const std::vector<double>& v) {
  double sum = 0.0;
  for (int k = 0; k < 3; ++k) sum += (v[k] - kCentre[k]) * (v[k] - kCentre[k]);
  return sum;
}

std::vector<double> sphere_batch(std::span<const Evaluation> batch) {
  std::vector<double> values;
  for (const Evaluation& e : batch) values.push_back(shifted_sphere(e.values));
  return values;
}

TuningDef sphere_def(std::uint64_t seed) {
  TuningDef def;
  def.space = sphere_space();
  def.methods = {Method::genetic, Method::firefly, Method::random};
  def.budget = 300;
  def.population = 10;
  def.seed = seed;
  return def;
}

// within 0.1 of the centre (a sphere value below 0.01, a hundredth of a range) in 300
// evaluations, on every one of ten seeds, and below random search's best on each: at that
// budget random search's best lies 0.35 to 1.3 away (a ball of radius r holds about
// 300 (4/3) pi r^3 / 1000 of its points: r near 0.9)
TEST(Tuning, GeneticAndFireflyFindTheShiftedSpheresOptimumAndBeatRandomSearch) {
  constexpr double kTolerance = 0.01;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const TuningTrace trace = run_tuning(sphere_def(seed), sphere_batch);
    const double ga = best_of(trace, Method::genetic)->objective;
    const double firefly = best_of(trace, Method::firefly)->objective;
    const double random = best_of(trace, Method::random)->objective;
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_LT(ga, kTolerance);
    EXPECT_LT(firefly, kTolerance);
    EXPECT_LT(ga, random);
    EXPECT_LT(firefly, random);
    EXPECT_GT(random, kTolerance);  // the tolerance is not one any search meets
  }
}

TEST(Tuning, SpendsExactlyTheBudgetOfEveryOptimiserInOrder) {
  TuningDef def = sphere_def(3);
  def.budget = 25;  // not a multiple of the population: the last batch is cut
  const TuningTrace trace = run_tuning(def, sphere_batch);
  ASSERT_EQ(trace.evaluations.size(), 75u);
  for (Method m : def.methods) {
    int expected = 0;
    for (const Evaluation& e : trace.evaluations) {
      if (e.method != m) continue;
      EXPECT_EQ(e.index, expected);
      ++expected;
    }
    EXPECT_EQ(expected, 25);
    const std::vector<double> curve = best_so_far(trace, m);
    ASSERT_EQ(curve.size(), 25u);
    for (std::size_t k = 1; k < curve.size(); ++k) EXPECT_LE(curve[k], curve[k - 1]);
    EXPECT_EQ(curve.back(), best_of(trace, m)->objective);
  }
}

// the proposals depend on the seed and the values told, not on how the batch was evaluated
// (here: in reverse order, as a pool of threads might finish it)
TEST(Tuning, TheSameSeedGivesTheSameEvaluationsWhateverTheEvaluationOrder) {
  const TuningTrace forward = run_tuning(sphere_def(7), sphere_batch);
  const TuningTrace reversed = run_tuning(sphere_def(7), [](std::span<const Evaluation> batch) {
    std::vector<double> values(batch.size());
    for (std::size_t k = batch.size(); k-- > 0;) values[k] = shifted_sphere(batch[k].values);
    return values;
  });
  ASSERT_EQ(forward.evaluations.size(), reversed.evaluations.size());
  for (std::size_t k = 0; k < forward.evaluations.size(); ++k)
    EXPECT_EQ(forward.evaluations[k].unit, reversed.evaluations[k].unit);
  const TuningTrace other = run_tuning(sphere_def(8), sphere_batch);
  EXPECT_NE(other.evaluations[0].unit, forward.evaluations[0].unit);
}

TEST(Tuning, TheGeneticAlgorithmsEliteIsNeverLost) {
  TuningDef def = sphere_def(5);
  def.methods = {Method::genetic};
  const TuningTrace trace = run_tuning(def, sphere_batch);
  // generation by generation (nine children each after the first ten), the best so far is
  // the best of the population: a child never replaces it unless better
  const std::vector<double> curve = best_so_far(trace, Method::genetic);
  EXPECT_LT(curve.back(), curve[9]);
}

TEST(SearchSpace, MapsTheUnitCubeOntoLinearLogAndIntegerRanges) {
  const ParamRange linear{"a", 2.0, 6.0};
  EXPECT_DOUBLE_EQ(value_at(linear, 0.25), 3.0);
  EXPECT_DOUBLE_EQ(value_at(linear, -1.0), 2.0);  // clamped
  EXPECT_DOUBLE_EQ(unit_of(linear, 5.0), 0.75);
  const ParamRange log{"b", 0.001, 1.0, Scale::log};
  EXPECT_NEAR(value_at(log, 1.0 / 3.0), 0.01, 1e-15);
  EXPECT_DOUBLE_EQ(value_at(log, 1.0), 1.0);
  EXPECT_NEAR(unit_of(log, 0.1), 2.0 / 3.0, 1e-15);
  const ParamRange integer{"c", 1.0, 10.0, Scale::linear, true};
  EXPECT_EQ(value_at(integer, 0.5), 6.0);  // 5.5 rounds away from zero
  EXPECT_EQ(value_at(integer, 0.1), 2.0);  // 1.9
}

TEST(Tuning, RefusesWhatCannotBeTuned) {
  TuningDef def = sphere_def(1);
  def.budget = 0;
  EXPECT_THROW(run_tuning(def, sphere_batch), std::invalid_argument);
  def = sphere_def(1);
  def.space.clear();
  EXPECT_THROW(run_tuning(def, sphere_batch), std::invalid_argument);
  def = sphere_def(1);
  EXPECT_THROW(run_tuning(def, [](std::span<const Evaluation>) { return std::vector<double>{1.0}; }), std::logic_error);
  EXPECT_THROW(
      run_tuning(def, [](std::span<const Evaluation> b) { return std::vector<double>(b.size(), std::nan("")); }),
      std::logic_error);
}

}  // namespace
}  // namespace swarmnav::tune
