// the minimax solution of a two-player zero-sum matrix game (the stage game of Foe-Q),
// solved exactly as a linear program with GLPK:
//   max v  s.t.  sum_a pi(a) M(a, o) >= v for every o,  sum_a pi(a) = 1,  pi >= 0
// and the column player's dual strategy from the mirrored program
#pragma once

#include <span>
#include <vector>

namespace swarmnav {

struct MatrixGameSolution {
  double value = 0.0;          // what the row player can guarantee
  std::vector<double> row;     // its mixed strategy pi over the rows
  std::vector<double> column;  // the column player's minimax strategy over the columns
};

// `payoff` is rows × columns, row-major, paid to the row player (who maximises); by the simplex,
// and where it fails (a degenerate game can make it cycle) by enumeration
MatrixGameSolution solve_matrix_game(std::span<const double> payoff, int rows, int columns);
// the same by enumeration of square kernels alone (at most 4 x 4: maximin_by_enumeration)
MatrixGameSolution solve_matrix_game_by_enumeration(std::span<const double> payoff, int rows, int columns);

// GLPK keeps its state per thread only when built with thread-local storage (Debian's 5.0 is);
// without it, solving from several threads at once would race
bool solver_is_thread_safe();
// frees the calling thread's GLPK state (call when a thread is done with the solver)
void release_solver_thread_state();

}  // namespace swarmnav
