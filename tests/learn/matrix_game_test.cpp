#include "learn/matrix_game.hpp"

#include <gtest/gtest.h>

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
