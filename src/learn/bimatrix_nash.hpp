// the Nash equilibria of a two-player general-sum matrix game (the stage game of Nash-Q), found
// exactly by support enumeration: for every pair of supports of equal size, the strategies that
// make the other player indifferent over its support (a small linear system), kept when they are
// distributions and no action outside a support does better (docs/algorithms.md "Nash-Q")
#pragma once

#include <array>
#include <span>
#include <vector>

namespace swarmnav {

inline constexpr int kMaxGameActions = 4;

struct BimatrixEquilibrium {
  std::array<double, kMaxGameActions> row{}, column{};  // the players' mixed strategies
  double row_value = 0.0, column_value = 0.0;           // what each expects
};

// `a` pays the row player, `b` the column player, both rows x columns row-major (at most 4 x 4);
// every equilibrium with supports of equal size, each once, in the order of enumeration (support
// size, then the row support, then the column support, each by its bits). A nondegenerate game
// has all its equilibria among them; a degenerate one at least its pure equilibria
std::vector<BimatrixEquilibrium> equal_support_equilibria(std::span<const double> a, std::span<const double> b,
                                                          int rows, int columns);

// the equilibrium Nash-Q plays: of those found, the highest sum of the two values (the agents
// share the task of reaching the goal, so the equilibrium that serves them both best), the first
// in enumeration order among equal sums; when none has supports of equal size (a degenerate game
// can have no such equilibrium), the joint action of the highest sum, played purely
BimatrixEquilibrium select_equilibrium(std::span<const double> a, std::span<const double> b, int rows, int columns);

// the row player's maximin strategy of the zero-sum game `a` (rows x columns, at most 4 x 4,
// paid to the row player) and its value, by enumeration (Shapley and Snow: an extreme optimal
// strategy makes the columns of a square kernel pay the same): of the strategies over equal
// supports that make their columns pay equally and every column at least that, the highest.
// The stage game's fallback where the simplex fails (learn/matrix_game.cpp)
struct Maximin {
  std::array<double, kMaxGameActions> row{};
  double value = 0.0;
};
Maximin maximin_by_enumeration(std::span<const double> a, int rows, int columns);

}  // namespace swarmnav
