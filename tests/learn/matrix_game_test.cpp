#include "learn/matrix_game.hpp"

#include <gtest/gtest.h>

#include "core/rng.hpp"

using namespace swarmnav;

TEST(MatrixGame, MatchingPenniesIsWorthZeroAtOneHalf) {
  const double m[] = {1, -1, -1, 1};
  const MatrixGameSolution s = solve_matrix_game(m, 2, 2);
  EXPECT_NEAR(s.value, 0.0, 1e-9);
  EXPECT_NEAR(s.row[0], 0.5, 1e-9);
  EXPECT_NEAR(s.column[0], 0.5, 1e-9);
}

TEST(MatrixGame, RockPaperScissorsIsUniform) {
  const double m[] = {0, -1, 1, 1, 0, -1, -1, 1, 0};
  const MatrixGameSolution s = solve_matrix_game(m, 3, 3);
  EXPECT_NEAR(s.value, 0.0, 1e-9);
  for (double p : s.row) EXPECT_NEAR(p, 1.0 / 3.0, 1e-9);
  for (double p : s.column) EXPECT_NEAR(p, 1.0 / 3.0, 1e-9);
}

TEST(MatrixGame, AMixedEquilibriumByHand) {
  // [[3, -1], [-2, 1]]: the row player mixes p = 3/7 on row 0 (3p - 2(1-p) = -p + (1-p)),
  // value 1/7; the column player puts q = 2/7 on column 0
  const double m[] = {3, -1, -2, 1};
  const MatrixGameSolution s = solve_matrix_game(m, 2, 2);
  EXPECT_NEAR(s.value, 1.0 / 7.0, 1e-9);
  EXPECT_NEAR(s.row[0], 3.0 / 7.0, 1e-9);
  EXPECT_NEAR(s.column[0], 2.0 / 7.0, 1e-9);
}

TEST(MatrixGame, ASaddlePointIsPure) {
  // row 1 dominates; the column player picks column 0: value 2
  const double m[] = {1, 4, 2, 5};
  const MatrixGameSolution s = solve_matrix_game(m, 2, 2);
  EXPECT_NEAR(s.value, 2.0, 1e-9);
  EXPECT_NEAR(s.row[1], 1.0, 1e-9);
  EXPECT_NEAR(s.column[0], 1.0, 1e-9);
}

// the fallback where the simplex fails: the same games by hand, and 400 random ones (every
// shape up to 4 x 4, half of them with payoffs of -1, 0, 1 only: ties and degenerate games)
// against the simplex, each strategy checked to guarantee its value
TEST(MatrixGame, EnumerationSolvesWhatTheSimplexSolves) {
  {
    const double pennies[] = {1, -1, -1, 1};
    const MatrixGameSolution s = solve_matrix_game_by_enumeration(pennies, 2, 2);
    EXPECT_NEAR(s.value, 0.0, 1e-12);
    EXPECT_NEAR(s.row[0], 0.5, 1e-12);
    EXPECT_NEAR(s.column[0], 0.5, 1e-12);
    const double by_hand[] = {3, -1, -2, 1};
    const MatrixGameSolution h = solve_matrix_game_by_enumeration(by_hand, 2, 2);
    EXPECT_NEAR(h.value, 1.0 / 7.0, 1e-12);
    EXPECT_NEAR(h.row[0], 3.0 / 7.0, 1e-12);
    EXPECT_NEAR(h.column[0], 2.0 / 7.0, 1e-12);
    const double zeros[16] = {};
    EXPECT_EQ(solve_matrix_game_by_enumeration(zeros, 4, 4).value, 0.0);
  }
  Rng rng(2026);
  for (int game = 0; game < 400; ++game) {
    const int rows = 1 + static_cast<int>(rng.below(4)), columns = 1 + static_cast<int>(rng.below(4));
    std::vector<double> m(static_cast<std::size_t>(rows * columns));
    for (double& v : m) v = game % 2 ? static_cast<double>(rng.below(3)) - 1.0 : 200.0 * rng.uniform01() - 100.0;
    SCOPED_TRACE("game " + std::to_string(game));
    const MatrixGameSolution lp = solve_matrix_game(m, rows, columns);
    const MatrixGameSolution e = solve_matrix_game_by_enumeration(m, rows, columns);
    EXPECT_NEAR(e.value, lp.value, 1e-7);
    double total = 0.0;
    for (double p : e.row) total += p;
    EXPECT_NEAR(total, 1.0, 1e-9);
    for (int c = 0; c < columns; ++c) {  // the row strategy guarantees the value against every column
      double pays = 0.0;
      for (int r = 0; r < rows; ++r) pays += e.row[r] * m[r * columns + c];
      EXPECT_GE(pays, lp.value - 1e-7);
    }
    for (int r = 0; r < rows; ++r) {  // and the column strategy holds every row to it
      double pays = 0.0;
      for (int c = 0; c < columns; ++c) pays += e.column[c] * m[r * columns + c];
      EXPECT_LE(pays, lp.value + 1e-7);
    }
  }
}
