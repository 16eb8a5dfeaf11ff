#include "learn/pheromone.hpp"

#include <algorithm>
#include <cmath>

#include "learn/hwy_targets.hpp"  // HWY_AVX3: the register route's target

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SWARMNAV_WIDE_STENCIL 1
// GCC 12 warns inside the intrinsics' own headers (as in lanes.hpp)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop
#endif

namespace swarmnav {

PheromoneField::PheromoneField(const Grid& grid, const std::vector<std::uint8_t>& blocked, const PheromoneParams& p,
                               std::int64_t highway_target)
    : grid_(grid),
      width_(grid.n + 1),
      origin_((kBlock - (grid.n + 2) % kBlock) % kBlock),
      max_(static_cast<float>(p.max)),
      by_loads_(stencil::stencil_step(highway_target)) {
  const double keep = 1.0 - p.evaporation, share = keep * p.diffusion / 4.0;
  // the stencil runs from the first interior cell in whole blocks; the slack past the padded
  // grid holds no pheromone and has both factors 0, like the ring, so it stays empty
  const int first = padded(0), last = padded(grid.cell_count() - 1);
  blocks_ = (last - first + kBlock) / kBlock;
  // (plus a block or a row past the run: step_in_registers() reads the block after the last,
  // step_portable() the row above it)
  const std::size_t cells = static_cast<std::size_t>(first + blocks_ * kBlock + std::max(width_, kBlock));
  level_.assign(cells, 0.0f);
  next_.assign(cells, 0.0f);
  self_.assign(cells, 0.0f);
  std::vector<std::uint8_t> is_free(cells, 0);  // per padded cell
  gain_.assign(cells, 0.0f);
  for (int i = 0; i < grid.cell_count(); ++i) is_free[padded(i)] = !blocked[i];
#if SWARMNAV_WIDE_STENCIL
  __builtin_cpu_init();
  in_registers_ =
      width_ <= kBlock && __builtin_cpu_supports("avx512f") && (highway_target == 0 || highway_target == HWY_AVX3);
#endif
  const int offsets[kActionCount] = {width_, -width_, -1, 1};  // up, down, left, right
  for (int i = 0; i < grid.cell_count(); ++i) {
    const int c = padded(i);
    if (!is_free[c]) continue;
    int k = 0;
    for (int off : offsets) k += is_free[c + off];
    self_[c] = static_cast<float>(keep * (1.0 - p.diffusion * k / 4.0));
    gain_[c] = static_cast<float>(share);
  }
  // the neighbourhoods N_a, for every cell and action (blocked cells included: they are states)
  for (int i = 0; i < grid.cell_count(); ++i) {
    const Cell s = grid.cell(i);
    for (Action a : kActions) {
      const Cell t = moved(s, a);
      int count = 0;
      const Cell around[5] = {t, moved(t, Action::up), moved(t, Action::down), moved(t, Action::left),
                              moved(t, Action::right)};
      for (Cell c : around) {
        if (!grid.contains(c) || blocked[grid.index(c)]) continue;
        hood_.push_back(padded(grid.index(c)));
        ++count;
      }
      hood_.insert(hood_.end(), kHood - count, 0);
      hood_scale_.push_back(count == 0 ? 0.0 : 1.0 / (count * p.max));
    }
  }
}

void PheromoneField::clear() { std::fill(level_.begin(), level_.end(), 0.0f); }

// a 5-point stencil over one contiguous run of the padded grid, from the first interior cell
// on, in whole blocks: the ring and slack cells inside the run have both factors 0 and stay
// empty, as do blocked cells, and fixed-size blocks vectorise with no remainder. Both routes
// below make the same IEEE adds, multiplies and minima in the same order (no FMA: the build
// turns contraction off), so the bytes depend neither on the route nor on the CPU.
void PheromoneField::step() {
  if (in_registers_)
    step_in_registers();
  else
    step_portable();
}

// by loads, on the field's SIMD target (pheromone_step.cpp)
void PheromoneField::step_portable() {
  const int first = padded(0);  // on a cache line
  by_loads_(level_.data() + first, next_.data() + first, self_.data() + first, gain_.data() + first, width_,
            blocks_ * kBlock, max_);
  level_.swap(next_);
}

#if SWARMNAV_WIDE_STENCIL
// rows of at most 16 cells: a block's four neighbours all lie in the block, the one before
// or the one after, so each is a two-register permute, and each block of levels is loaded
// once, whole and aligned, then carried to the next block. The route by loads loads every
// block five times, four of them across cache lines; and when a deposit was just written,
// those loads wait for it each time (the store cannot be forwarded to a wider load):
// 10.5 against 16 ns a step on the 10 x 10 grid (AMD EPYC, eight fields stepped in a row)
[[gnu::target("avx512f")]] void PheromoneField::step_in_registers() {
  const int w = width_, first = padded(0), blocks = blocks_;
  const float* in = level_.data() + first;
  float* out = next_.data() + first;
  const float* self = self_.data() + first;
  const float* gain = gain_.data() + first;
  // the permutes' indices: 0-15 the first register's cells, 16-31 the second's
  const __m512i cell = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m512i left = _mm512_add_epi32(cell, _mm512_set1_epi32(kBlock - 1));  // of (before, at)
  const __m512i right = _mm512_add_epi32(cell, _mm512_set1_epi32(1));          // of (at, after)
  const __m512i down = _mm512_add_epi32(cell, _mm512_set1_epi32(kBlock - w));  // of (before, at)
  const __m512i up = _mm512_add_epi32(cell, _mm512_set1_epi32(w));             // of (at, after)
  const __m512 cap = _mm512_set1_ps(max_);
  __m512 before = _mm512_load_ps(in - kBlock), at = _mm512_load_ps(in);
  for (int b = 0; b < blocks; ++b) {
    const int c = b * kBlock;
    const __m512 after = _mm512_load_ps(in + c + kBlock);
    // in[l - 1] + in[l + 1] + in[l - w] + in[l + w], added in that order as stencil_block does
    __m512 around = _mm512_add_ps(_mm512_permutex2var_ps(before, left, at), _mm512_permutex2var_ps(at, right, after));
    around = _mm512_add_ps(around, _mm512_permutex2var_ps(before, down, at));
    around = _mm512_add_ps(around, _mm512_permutex2var_ps(at, up, after));
    const __m512 v =
        _mm512_add_ps(_mm512_mul_ps(_mm512_load_ps(self + c), at), _mm512_mul_ps(_mm512_load_ps(gain + c), around));
    _mm512_store_ps(out + c, _mm512_min_ps(v, cap));  // v < cap ? v : cap, NaN included
    before = at;
    at = after;
  }
  level_.swap(next_);
}
#else
void PheromoneField::step_in_registers() { step_portable(); }
#endif

double PheromoneField::total() const {
  double sum = 0.0;
  for (float v : level_) sum += v;
  return sum;
}

std::vector<float> PheromoneField::levels() const {
  std::vector<float> out(grid_.cell_count());
  for (int i = 0; i < grid_.cell_count(); ++i) out[i] = level_[padded(i)];
  return out;
}

double XiSchedule::at(double x) const { return max / (1.0 + std::exp(-(x - midpoint) / width)); }

}  // namespace swarmnav
