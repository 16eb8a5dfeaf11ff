#include "learn/bimatrix_nash.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "learn/matrix_game.hpp"

using namespace swarmnav;

namespace {
struct Game {
  std::vector<double> a, b;
  int rows, columns;
};

// an equilibrium by its definition, checked apart from the solver: no pure deviation of either
// player pays more than its value, and the values are what the strategies earn
void expect_equilibrium(const Game& g, const BimatrixEquilibrium& e) {
  double row_value = 0.0, column_value = 0.0, row_sum = 0.0, column_sum = 0.0;
  for (int r = 0; r < g.rows; ++r) row_sum += e.row[r];
  for (int c = 0; c < g.columns; ++c) column_sum += e.column[c];
  EXPECT_NEAR(row_sum, 1.0, 1e-9);
  EXPECT_NEAR(column_sum, 1.0, 1e-9);
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.columns; ++c) {
      row_value += e.row[r] * e.column[c] * g.a[r * g.columns + c];
      column_value += e.row[r] * e.column[c] * g.b[r * g.columns + c];
    }
  EXPECT_NEAR(e.row_value, row_value, 1e-9);
  EXPECT_NEAR(e.column_value, column_value, 1e-9);
  for (int r = 0; r < g.rows; ++r) {
    double pure = 0.0;
    for (int c = 0; c < g.columns; ++c) pure += e.column[c] * g.a[r * g.columns + c];
    EXPECT_LE(pure, row_value + 1e-9) << "row " << r << " pays more";
  }
  for (int c = 0; c < g.columns; ++c) {
    double pure = 0.0;
    for (int r = 0; r < g.rows; ++r) pure += e.row[r] * g.b[r * g.columns + c];
    EXPECT_LE(pure, column_value + 1e-9) << "column " << c << " pays more";
  }
}

std::vector<BimatrixEquilibrium> all_of(const Game& g) {
  const auto found = equal_support_equilibria(g.a, g.b, g.rows, g.columns);
  for (const BimatrixEquilibrium& e : found) expect_equilibrium(g, e);
  return found;
}
}  // namespace

TEST(BimatrixNash, ThePrisonersDilemmaHasMutualDefectionOnly) {
  // rows and columns: cooperate, defect; (3, 3), (0, 5), (5, 0), (1, 1)
  const Game pd{{3, 0, 5, 1}, {3, 5, 0, 1}, 2, 2};
  const auto found = all_of(pd);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].row[1], 1.0);
  EXPECT_EQ(found[0].column[1], 1.0);
  EXPECT_DOUBLE_EQ(found[0].row_value, 1.0);
  EXPECT_DOUBLE_EQ(found[0].column_value, 1.0);
}

TEST(BimatrixNash, TheBattleOfTheSexesHasTwoPureAndOneMixed) {
  // by hand: the pure (0, 0) pays (2, 1), (1, 1) pays (1, 2); the mixed one makes each
  // indifferent: the column plays 1/3, 2/3 (2 y0 = y1), the row 2/3, 1/3 (x0 = 2 x1), each earning 2/3
  const Game bos{{2, 0, 0, 1}, {1, 0, 0, 2}, 2, 2};
  const auto found = all_of(bos);
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0].row[0], 1.0);
  EXPECT_EQ(found[0].column[0], 1.0);
  EXPECT_EQ(found[1].row[1], 1.0);
  EXPECT_EQ(found[1].column[1], 1.0);
  EXPECT_NEAR(found[2].row[0], 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(found[2].column[0], 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(found[2].row_value, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(found[2].column_value, 2.0 / 3.0, 1e-12);
  // the selected: the highest sum (3, both pure ones), the first of them
  const BimatrixEquilibrium chosen = select_equilibrium(bos.a, bos.b, 2, 2);
  EXPECT_EQ(chosen.row[0], 1.0);
  EXPECT_EQ(chosen.column[0], 1.0);
}

TEST(BimatrixNash, MatchingPenniesHasTheMixedEquilibriumOnly) {
  const Game pennies{{1, -1, -1, 1}, {-1, 1, 1, -1}, 2, 2};
  const auto found = all_of(pennies);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].row[0], 0.5, 1e-12);
  EXPECT_NEAR(found[0].column[0], 0.5, 1e-12);
  EXPECT_NEAR(found[0].row_value, 0.0, 1e-12);
}

TEST(BimatrixNash, ADegenerateGameWithAContinuumGivesItsPureEnds) {
  // the row's first action dominates; the column is indifferent between its two against it:
  // (row 0, any column mix) is a continuum of equilibria. Its two pure ends are found
  const Game g{{1, 1, 0, 0}, {1, 1, 0, 0}, 2, 2};
  const auto found = all_of(g);
  ASSERT_GE(found.size(), 2u);
  EXPECT_EQ(found[0].row[0], 1.0);
  EXPECT_EQ(found[0].column[0], 1.0);
  EXPECT_EQ(found[1].row[0], 1.0);
  EXPECT_EQ(found[1].column[1], 1.0);
  const BimatrixEquilibrium chosen = select_equilibrium(g.a, g.b, 2, 2);
  EXPECT_EQ(chosen.column[0], 1.0);  // of equal sums, the first
  // one agent gone: a 4 x 1 game is the other's plain maximum
  const Game alone{{3, 7, 7, 1}, {0, 0, 0, 0}, 4, 1};
  const BimatrixEquilibrium best = select_equilibrium(alone.a, alone.b, 4, 1);
  EXPECT_EQ(best.row[1], 1.0);
  EXPECT_EQ(best.row_value, 7.0);
}

TEST(BimatrixNash, RandomGamesHaveEquilibriaAndZeroSumOnesTheMinimaxValue) {
  // 200 random 4 x 4 games: every one found is an equilibrium and there is at least one (Nash's
  // theorem; random games are nondegenerate); a zero-sum one's value is the LP's minimax value
  Rng rng = stream_rng(11, 0, 0);
  for (int k = 0; k < 200; ++k) {
    Game g{std::vector<double>(16), std::vector<double>(16), 4, 4};
    for (int j = 0; j < 16; ++j) {
      g.a[j] = rng.uniform01() * 10.0 - 5.0;
      g.b[j] = k % 2 == 0 ? -g.a[j] : rng.uniform01() * 10.0 - 5.0;
    }
    const auto found = all_of(g);
    ASSERT_FALSE(found.empty()) << "game " << k;
    if (k % 2 == 0) {
      const MatrixGameSolution lp = solve_matrix_game(g.a, 4, 4);
      for (const BimatrixEquilibrium& e : found) EXPECT_NEAR(e.row_value, lp.value, 1e-7) << "game " << k;
    }
  }
}
