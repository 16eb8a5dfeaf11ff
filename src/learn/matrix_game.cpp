#include "learn/matrix_game.hpp"

#include <glpk.h>

#include <optional>
#include <stdexcept>
#include <string>

#include "learn/bimatrix_nash.hpp"

namespace swarmnav {

namespace {

// a simplex on a program of at most five columns needs a handful of pivots; GLPK's primal
// simplex can cycle on a degenerate stage game (seen: Minimax-Q on corridor-headon, for half an
// hour before GLPK's default limit of 2^31 iterations)
constexpr int kIterationLimit = 10'000;

// max v s.t. sum_i x_i A(i, j) >= v for all j, sum x = 1, x >= 0, with A given by `at(i, j)`;
// returns v and x, or nothing when the simplex fails. The column player's problem is the same
// with A' = -A transposed.
template <class At>
std::optional<double> solve(int n, int m, At at, std::vector<double>& x) {
  glp_term_out(GLP_OFF);  // GLPK's own progress lines (the setting is per thread)
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MAX);
  // columns: x_1..x_n in [0, 1], then v free
  glp_add_cols(lp, n + 1);
  for (int i = 1; i <= n; ++i) glp_set_col_bnds(lp, i, GLP_DB, 0.0, 1.0);
  glp_set_col_bnds(lp, n + 1, GLP_FR, 0.0, 0.0);
  glp_set_obj_coef(lp, n + 1, 1.0);
  // rows: sum_i A(i, j) x_i - v >= 0 for each j, and sum x = 1
  glp_add_rows(lp, m + 1);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  for (int j = 1; j <= m; ++j) {
    glp_set_row_bnds(lp, j, GLP_LO, 0.0, 0.0);
    for (int i = 1; i <= n; ++i) ia.push_back(j), ja.push_back(i), ar.push_back(at(i - 1, j - 1));
    ia.push_back(j), ja.push_back(n + 1), ar.push_back(-1.0);
  }
  glp_set_row_bnds(lp, m + 1, GLP_FX, 1.0, 1.0);
  for (int i = 1; i <= n; ++i) ia.push_back(m + 1), ja.push_back(i), ar.push_back(1.0);
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.it_lim = kIterationLimit;
  // a scaled problem and an advanced starting basis: without them GLPK's primal simplex can
  // declare this (always feasible) program infeasible when payoffs are nearly tied
  glp_scale_prob(lp, GLP_SF_AUTO);
  glp_adv_basis(lp, 0);
  const int rc = glp_simplex(lp, &parm);
  if (rc != 0 || glp_get_status(lp) != GLP_OPT) {
    glp_delete_prob(lp);
    return std::nullopt;
  }
  x.resize(n);
  for (int i = 0; i < n; ++i) x[i] = glp_get_col_prim(lp, i + 1);
  const double v = glp_get_col_prim(lp, n + 1);
  glp_delete_prob(lp);
  return v;
}

}  // namespace

MatrixGameSolution solve_matrix_game_by_enumeration(std::span<const double> payoff, int rows, int columns) {
  std::vector<double> mirrored(payoff.size());  // -M transposed: the column player's game
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < columns; ++j) mirrored[j * rows + i] = -payoff[i * columns + j];
  const Maximin row = maximin_by_enumeration(payoff, rows, columns);
  const Maximin column = maximin_by_enumeration(mirrored, columns, rows);
  MatrixGameSolution s;
  s.value = row.value;
  s.row.assign(row.row.begin(), row.row.begin() + rows);
  s.column.assign(column.row.begin(), column.row.begin() + columns);
  return s;
}

bool solver_is_thread_safe() { return glp_config("TLS") != nullptr; }

void release_solver_thread_state() { glp_free_env(); }

MatrixGameSolution solve_matrix_game(std::span<const double> payoff, int rows, int columns) {
  if (rows < 1 || columns < 1 || payoff.size() != static_cast<std::size_t>(rows) * columns)
    throw std::invalid_argument("solve_matrix_game: the payoff is not rows × columns");
  MatrixGameSolution s;
  const std::optional<double> value = solve(
      rows, columns, [&](int i, int j) { return payoff[i * columns + j]; }, s.row);
  // the column player maximises -M: its variables are the columns, its constraints the rows
  const std::optional<double> column_value = solve(
      columns, rows, [&](int j, int i) { return -payoff[i * columns + j]; }, s.column);
  if (value && column_value) {
    s.value = *value;
    return s;
  }
  if (rows > kMaxGameActions || columns > kMaxGameActions)
    throw std::runtime_error("the stage-game LP found no optimum, and the game is too large to enumerate");
  return solve_matrix_game_by_enumeration(payoff, rows, columns);
}

}  // namespace swarmnav
