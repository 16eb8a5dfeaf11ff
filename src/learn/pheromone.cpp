#include "learn/pheromone.hpp"

#include <cmath>

namespace swarmnav {

PheromoneField::PheromoneField(const Grid& grid, const std::vector<std::uint8_t>& blocked, const PheromoneParams& p)
    : grid_(grid), width_(grid.n + 1), origin_((kBlock - (grid.n + 2) % kBlock) % kBlock), max_(static_cast<float>(p.max)) {
  const double keep = 1.0 - p.evaporation, share = keep * p.diffusion / 4.0;
  // the stencil runs from the first interior cell in whole blocks; the slack past the padded
  // grid holds no pheromone and has both factors 0, like the ring, so it stays empty
  const int first = padded(0), last = padded(grid.cell_count() - 1);
  blocks_ = (last - first + kBlock) / kBlock;
  const std::size_t cells = static_cast<std::size_t>(first + blocks_ * kBlock + width_);
  level_.assign(cells, 0.0f);
  next_.assign(cells, 0.0f);
  self_.assign(cells, 0.0f);
  std::vector<std::uint8_t> is_free(cells, 0);  // per padded cell
  gain_.assign(cells, 0.0f);
  for (int i = 0; i < grid.cell_count(); ++i) is_free[padded(i)] = !blocked[i];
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

namespace {

// one block of the stencil: out = min(self * in + gain * (sum of the 4 neighbours), cap);
// `out` is another array than the others, which __restrict tells the compiler (else it
// checks for overlap at every block)
[[gnu::always_inline]] inline void stencil_block(const float* __restrict in, float* __restrict out,
                                                 const float* __restrict self, const float* __restrict gain, int w,
                                                 float cap, int count) {
  for (int l = 0; l < count; ++l) {
    const float around = in[l - 1] + in[l + 1] + in[l - w] + in[l + w];
    const float v = self[l] * in[l] + gain[l] * around;
    out[l] = v < cap ? v : cap;
  }
}

}  // namespace

// built for AVX-512 and AVX2 too, chosen at load time where the CPU has them: a block is
// one instruction instead of four; lane for lane the same IEEE multiplies, adds and minima
// (no FMA: the build turns contraction off), so the bytes do not depend on the CPU
// (not under ThreadSanitizer: the clone's resolver runs during relocation, before TSan's
// runtime is up, and its instrumented code crashes the program at load)
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_THREAD__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void PheromoneField::step() {
  // a 5-point stencil over one contiguous run of the padded grid, from the first interior
  // cell on, in whole blocks: the ring and slack cells inside the run have both factors 0
  // and stay empty, as do blocked cells, and fixed-size blocks vectorise with no remainder
  // (members through locals: a store to the field may alias a float member such as max_,
  // which the compiler would otherwise reload for every block)
  const int w = width_, first = padded(0), blocks = blocks_;  // first: on a cache line
  const float cap = max_;
  const float* in = level_.data() + first;
  float* out = next_.data() + first;
  const float* self = self_.data() + first;
  const float* gain = gain_.data() + first;
  for (int b = 0; b < blocks; ++b) {
    const int c = b * kBlock;
    stencil_block(in + c, out + c, self + c, gain + c, w, cap, kBlock);
  }
  level_.swap(next_);
}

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
