#include "learn/pheromone.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <utility>

#include "core/rng.hpp"
#include "learn/lane_trainer.hpp"

using namespace swarmnav;

namespace {
PheromoneParams params(double evaporation, double diffusion) {
  PheromoneParams p;
  p.evaporation = evaporation;
  p.diffusion = diffusion;
  return p;
}
std::vector<std::uint8_t> none(const Grid& g) { return std::vector<std::uint8_t>(g.cell_count(), 0); }
}  // namespace

TEST(Pheromone, DepositAggregatesUpToSaturation) {
  const Grid g{3};
  PheromoneField f(g, none(g), params(0.0, 0.0));
  f.deposit(4, 60.0);
  f.deposit(4, 30.0);
  EXPECT_DOUBLE_EQ(f.level(4), 90.0);
  f.deposit(4, 30.0);
  EXPECT_DOUBLE_EQ(f.level(4), 100.0);  // Phi_max
}

TEST(Pheromone, EvaporationAloneByHand) {
  const Grid g{3};
  PheromoneField f(g, none(g), params(0.1, 0.0));
  f.deposit(4, 50.0);
  f.step();
  EXPECT_DOUBLE_EQ(f.level(4), 45.0);
  f.step();
  EXPECT_NEAR(f.level(4), 40.5, 1e-12);
}

TEST(Pheromone, DiffusionByHandOnAThreeByThree) {
  // centre (1,1) holds 40, d = 0.2: it keeps 40 (1 - 0.2 * 4/4) = 32 and gives 40 * 0.2/4 = 2
  // to each of its four neighbours; corners get nothing in one step
  const Grid g{3};
  PheromoneField f(g, none(g), params(0.0, 0.2));
  f.deposit(g.index({1, 1}), 40.0);
  f.step();
  EXPECT_DOUBLE_EQ(f.level(g.index({1, 1})), 32.0);
  for (Cell c : {Cell{0, 1}, Cell{2, 1}, Cell{1, 0}, Cell{1, 2}}) EXPECT_DOUBLE_EQ(f.level(g.index(c)), 2.0);
  EXPECT_DOUBLE_EQ(f.level(g.index({0, 0})), 0.0);
  // a corner has two free neighbours: 10 there keeps 10 (1 - 0.2 * 2/4) = 9
  PheromoneField corner(g, none(g), params(0.0, 0.2));
  corner.deposit(g.index({0, 0}), 10.0);
  corner.step();
  EXPECT_DOUBLE_EQ(corner.level(g.index({0, 0})), 9.0);
  EXPECT_DOUBLE_EQ(corner.level(g.index({1, 0})), 0.5);
}

TEST(Pheromone, DiffusionConservesMassApartFromEvaporationAndSkipsObstacles) {
  const Grid g{6};
  std::vector<std::uint8_t> blocked = none(g);
  blocked[g.index({2, 2})] = blocked[g.index({3, 2})] = blocked[g.index({2, 3})] = 1;
  PheromoneField f(g, blocked, params(0.05, 0.3));
  f.deposit(g.index({3, 3}), 20.0);
  f.deposit(g.index({1, 2}), 15.0);
  f.deposit(g.index({0, 0}), 5.0);
  double mass = f.total();
  EXPECT_DOUBLE_EQ(mass, 40.0);
  for (int t = 0; t < 200; ++t) {
    f.step();
    mass *= 0.95;
    // single-precision levels: a relative error of a few 1e-6 after 200 steps
    ASSERT_NEAR(f.total(), mass, 1e-5 * 40.0);
    for (Cell c : {Cell{2, 2}, Cell{3, 2}, Cell{2, 3}}) ASSERT_EQ(f.level(g.index(c)), 0.0);
  }
}

TEST(Pheromone, BeliefByHandAndInRange) {
  // 3×3, obstacle at (2,1); from (0,1) action right leads to (1,1): N_a = (1,1) and its
  // neighbours (1,2), (1,0), (0,1), but not the obstacle (2,1): 4 cells
  const Grid g{3};
  std::vector<std::uint8_t> blocked = none(g);
  blocked[g.index({2, 1})] = 1;
  PheromoneField f(g, blocked, params(0.0, 0.0));
  f.deposit(g.index({1, 1}), 40.0);
  f.deposit(g.index({1, 2}), 20.0);
  f.deposit(g.index({0, 0}), 100.0);  // not in N_a
  EXPECT_DOUBLE_EQ(f.belief(g.index({0, 1}), Action::right), (40.0 + 20.0) / (4 * 100.0));
  // a move into the left wall from (0,1): the target is outside, its in-grid neighbour is (0,1)
  EXPECT_DOUBLE_EQ(f.belief(g.index({0, 1}), Action::left), 0.0);
  // saturate everything: every belief is exactly 1
  for (int i = 0; i < g.cell_count(); ++i)
    if (!blocked[i]) f.deposit(i, 100.0);
  for (int i = 0; i < g.cell_count(); ++i)
    for (Action a : kActions) {
      const double b = f.belief(i, a);
      EXPECT_GE(b, 0.0);
      EXPECT_LE(b, 1.0 + 1e-12);
    }
  EXPECT_DOUBLE_EQ(f.belief(g.index({0, 1}), Action::right), 1.0);
}

TEST(Pheromone, XiIsASigmoidOfTheAttempt) {
  const XiSchedule xi{2.0, 100.0, 25.0};
  EXPECT_DOUBLE_EQ(xi.at(100.0), 1.0);
  EXPECT_NEAR(xi.at(0.0), 2.0 / (1.0 + std::exp(4.0)), 1e-12);
  EXPECT_NEAR(xi.at(1e6), 2.0, 1e-12);
  EXPECT_LT(xi.at(50.0), xi.at(150.0));
}

TEST(Pheromone, DiffusionIntoASaturatedCellIsCapped) {
  const Grid g{3};
  PheromoneField f(g, none(g), params(0.0, 0.5));
  for (int i = 0; i < g.cell_count(); ++i) f.deposit(i, 100.0);
  f.step();
  for (int i = 0; i < g.cell_count(); ++i) EXPECT_LE(f.level(i), 100.0);
  EXPECT_DOUBLE_EQ(f.level(g.index({1, 1})), 100.0);  // keeps 50, gets 4 x 12.5: 100, not more
}

TEST(Pheromone, ANonFiniteDepositIsRefusedAndTheFieldStaysFinite) {
  const Grid grid{3};
  const std::vector<std::uint8_t> blocked(9, 0);
  PheromoneField field(grid, blocked, PheromoneParams{});
  field.deposit(4, 1.0);
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    try {
      field.deposit(4, bad);
      ADD_FAILURE() << "no NumericalError for " << bad;
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find("pheromone deposit on cell 4 is "), std::string::npos) << e.what();
    }
  }
  // the field is a capped weighted mean of finite values: it stays finite step after step
  for (int k = 0; k < 1000; ++k) {
    field.deposit(4, 1e9);
    field.step();
  }
  for (float v : field.levels()) EXPECT_TRUE(std::isfinite(v));
  EXPECT_LE(field.levels()[4], static_cast<float>(PheromoneParams{}.max));
}

// one step as docs/semantics.md says it, cell by cell from the levels: a free cell keeps
// (1 - e)(1 - d k / 4) of its own (k its free neighbours) and gets (1 - e) d / 4 of the sum of
// its neighbours' (left, right, below, above, added in that order; a wall or an obstacle holds
// none), in floats, capped
std::vector<float> stepped_by_hand(const Grid& g, const std::vector<std::uint8_t>& blocked, const PheromoneParams& p,
                                   const std::vector<float>& level) {
  const auto at = [&](int x, int y) {
    return x < 0 || y < 0 || x >= g.n || y >= g.n || blocked[y * g.n + x] ? -1 : y * g.n + x;
  };
  const double keep = 1.0 - p.evaporation;
  std::vector<float> out(level.size(), 0.0f);
  for (int y = 0; y < g.n; ++y)
    for (int x = 0; x < g.n; ++x) {
      if (at(x, y) < 0) continue;
      const int around[4] = {at(x - 1, y), at(x + 1, y), at(x, y - 1), at(x, y + 1)};
      float sum = 0.0f;
      int k = 0;
      for (int c : around) {
        sum += c < 0 ? 0.0f : level[c];
        k += c >= 0;
      }
      const auto self = static_cast<float>(keep * (1.0 - p.diffusion * k / 4.0));
      const auto gain = static_cast<float>(keep * p.diffusion / 4.0);
      const float v = self * level[y * g.n + x] + gain * sum;
      const auto cap = static_cast<float>(p.max);
      out[y * g.n + x] = v < cap ? v : cap;
    }
  return out;
}

TEST(Pheromone, EveryRouteOfTheStepIsTheFormulaByteForByte) {
  // a field on every SIMD target this CPU runs, and on the best: in AVX-512 registers where the
  // target is AVX-512 and a padded row fits a 16-float block (n <= 15), else by loads; on grids
  // of several widths, with obstacles, random deposits and the cap, against the step worked out
  // cell by cell
  std::vector<std::pair<std::string, std::int64_t>> targets = {{"best", 0}};
  for (SimdTarget t : simd_targets_here()) targets.emplace_back(simd_target_name(t), highway_bit(t));
  for (const auto& [name, target] : targets)
    for (int n : {3, 7, 10, 15, 16, 23}) {
      const Grid g{n};
      std::vector<std::uint8_t> blocked = none(g);
      for (int i = 0; i < g.cell_count(); i += 5) blocked[i] = 1;
      const PheromoneParams p = params(0.01, 0.3);
      PheromoneField field(g, blocked, p, target);
      const std::string where = name + ", n = " + std::to_string(n);
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
      __builtin_cpu_init();
      const bool avx512 = target == 0 || target == highway_bit(SimdTarget::avx512);
      EXPECT_EQ(field.steps_in_registers(), n <= 15 && avx512 && __builtin_cpu_supports("avx512f")) << where;
#endif
      Rng rng(static_cast<std::uint64_t>(n));
      for (int t = 0; t < 200; ++t) {
        for (int k = 0; k < 3; ++k) {
          const int cell = static_cast<int>(rng.below(static_cast<std::uint32_t>(g.cell_count())));
          if (!blocked[cell]) field.deposit(cell, rng.uniform01() * (t % 50 == 0 ? 150.0 : 10.0));  // past the cap
        }
        const std::vector<float> expected = stepped_by_hand(g, blocked, p, field.levels());
        field.step();
        const std::vector<float> got = field.levels();
        ASSERT_EQ(std::memcmp(got.data(), expected.data(), got.size() * sizeof(float)), 0) << where << ", step " << t;
      }
      EXPECT_GT(field.total(), 0.0) << where;
    }
}
