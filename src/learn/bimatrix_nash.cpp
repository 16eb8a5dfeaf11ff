#include "learn/bimatrix_nash.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <optional>

namespace swarmnav {

namespace {
constexpr double kPivotFloor = 1e-12;  // below it a support's system is singular: no equilibrium on it
constexpr double kSlack = 1e-9;        // the tolerance of the sign and best-response tests
constexpr int kMax = kMaxGameActions;

// the strategy over `support` (bits of `n` actions) that makes the other player, whose payoffs
// against it are pay(mine, theirs), indifferent over `other`: sum_j p_j pay(j, o) = value for
// every o in other, sum_j p_j = 1. Gaussian elimination with partial pivoting on the k + 1 unknowns
struct Indifference {
  std::array<double, kMax> p{};
  double value = 0.0;
};
template <class Pay>
std::optional<Indifference> indifference(unsigned support, unsigned other, Pay pay) {
  int mine[kMax], theirs[kMax], k = 0, kk = 0;
  for (int j = 0; j < kMax; ++j)
    if (support >> j & 1u) mine[k++] = j;
  for (int o = 0; o < kMax; ++o)
    if (other >> o & 1u) theirs[kk++] = o;
  const int n = k + 1;  // unknowns p_mine[0..k), value
  double m[kMax + 1][kMax + 2] = {};
  for (int r = 0; r < k; ++r) {  // sum_j p_j pay(j, o_r) - value = 0
    for (int c = 0; c < k; ++c) m[r][c] = pay(mine[c], theirs[r]);
    m[r][k] = -1.0;
    m[r][n] = 0.0;
  }
  for (int c = 0; c < k; ++c) m[k][c] = 1.0;  // sum_j p_j = 1
  m[k][n] = 1.0;
  for (int c = 0; c < n; ++c) {
    int pivot = c;
    for (int r = c + 1; r < n; ++r)
      if (std::abs(m[r][c]) > std::abs(m[pivot][c])) pivot = r;
    if (std::abs(m[pivot][c]) < kPivotFloor) return std::nullopt;
    for (int j = 0; j <= n; ++j) std::swap(m[c][j], m[pivot][j]);
    for (int r = 0; r < n; ++r) {
      if (r == c) continue;
      const double f = m[r][c] / m[c][c];
      for (int j = c; j <= n; ++j) m[r][j] -= f * m[c][j];
    }
  }
  Indifference out;
  for (int c = 0; c < k; ++c) {
    const double p = m[c][n] / m[c][c];
    if (p < -kSlack) return std::nullopt;
    out.p[static_cast<std::size_t>(mine[c])] = p < 0.0 ? 0.0 : p;
  }
  out.value = m[k][n] / m[k][k];
  return out;
}

// visit(I, J) for every pair of supports of one size, rows I and columns J as bits, from size
// `smallest` up, then by I, then by J
template <class Visit>
void for_equal_supports(int rows, int columns, int smallest, Visit visit) {
  for (int size = smallest; size <= std::min(rows, columns); ++size)
    for (unsigned I = 1; I < (1u << rows); ++I) {
      if (std::popcount(I) != size) continue;
      for (unsigned J = 1; J < (1u << columns); ++J)
        if (std::popcount(J) == size) visit(I, J);
    }
}

bool same(const BimatrixEquilibrium& x, const BimatrixEquilibrium& y) {
  for (int j = 0; j < kMax; ++j)
    if (std::abs(x.row[j] - y.row[j]) > kSlack || std::abs(x.column[j] - y.column[j]) > kSlack) return false;
  return true;
}
}  // namespace

std::vector<BimatrixEquilibrium> equal_support_equilibria(std::span<const double> a, std::span<const double> b,
                                                          int rows, int columns) {
  const auto A = [&](int r, int c) { return a[static_cast<std::size_t>(r * columns + c)]; };
  const auto B = [&](int r, int c) { return b[static_cast<std::size_t>(r * columns + c)]; };
  std::vector<BimatrixEquilibrium> found;
  for_equal_supports(rows, columns, 1, [&](unsigned I, unsigned J) {
    // the row player's x makes the column player indifferent over J; the column's y the row over I
    const auto x = indifference(I, J, [&](int r, int c) { return B(r, c); });
    const auto y = indifference(J, I, [&](int c, int r) { return A(r, c); });
    if (!x || !y) return;
    BimatrixEquilibrium e;
    e.row = x->p;
    e.column = y->p;
    // no action outside a support pays more than the support's value
    bool best = true;
    double row_value = 0.0, column_value = 0.0;
    for (int r = 0; r < rows; ++r) {
      double payoff = 0.0;
      for (int c = 0; c < columns; ++c) payoff += A(r, c) * e.column[c];
      best = best && payoff <= y->value + kSlack;
      row_value += e.row[r] * payoff;
    }
    for (int c = 0; c < columns; ++c) {
      double payoff = 0.0;
      for (int r = 0; r < rows; ++r) payoff += B(r, c) * e.row[r];
      best = best && payoff <= x->value + kSlack;
      column_value += e.column[c] * payoff;
    }
    if (!best) return;
    e.row_value = row_value;
    e.column_value = column_value;
    bool seen = false;
    for (const BimatrixEquilibrium& f : found) seen = seen || same(f, e);
    if (!seen) found.push_back(e);
  });
  return found;
}

BimatrixEquilibrium select_equilibrium(std::span<const double> a, std::span<const double> b, int rows, int columns) {
  const std::vector<BimatrixEquilibrium> found = equal_support_equilibria(a, b, rows, columns);
  if (!found.empty()) {
    const BimatrixEquilibrium* best = &found.front();
    for (const BimatrixEquilibrium& e : found)
      if (e.row_value + e.column_value > best->row_value + best->column_value + kSlack) best = &e;
    return *best;
  }
  BimatrixEquilibrium pure;
  int best = 0;
  for (int k = 1; k < rows * columns; ++k)
    if (a[static_cast<std::size_t>(k)] + b[static_cast<std::size_t>(k)] >
        a[static_cast<std::size_t>(best)] + b[static_cast<std::size_t>(best)])
      best = k;
  pure.row[static_cast<std::size_t>(best / columns)] = 1.0;
  pure.column[static_cast<std::size_t>(best % columns)] = 1.0;
  pure.row_value = a[static_cast<std::size_t>(best)];
  pure.column_value = b[static_cast<std::size_t>(best)];
  return pure;
}

Maximin maximin_by_enumeration(std::span<const double> a, int rows, int columns) {
  const auto A = [&](int r, int c) { return a[static_cast<std::size_t>(r * columns + c)]; };
  // the best pure row first: a guarantee whatever the kernels give
  Maximin best;
  for (int r = 0; r < rows; ++r) {
    double worst = A(r, 0);
    for (int c = 1; c < columns; ++c) worst = std::min(worst, A(r, c));
    if (r == 0 || worst > best.value) {
      best = Maximin{};
      best.row[static_cast<std::size_t>(r)] = 1.0;
      best.value = worst;
    }
  }
  for_equal_supports(rows, columns, 2, [&](unsigned I, unsigned J) {
    const auto x = indifference(I, J, [&](int r, int c) { return A(r, c); });
    if (!x || x->value <= best.value + kSlack) return;
    bool guaranteed = true;  // every column pays at least the kernel's value
    for (int c = 0; c < columns && guaranteed; ++c) {
      double pays = 0.0;
      for (int r = 0; r < rows; ++r) pays += x->p[static_cast<std::size_t>(r)] * A(r, c);
      guaranteed = pays >= x->value - kSlack;
    }
    if (guaranteed) best = {x->p, x->value};
  });
  return best;
}

}  // namespace swarmnav
