// PheromoneField's stencil by loads, compiled by Highway for every SIMD target and chosen at run
// time (stencil_step), as the lanes' kernel is: the same IEEE adds, multiplies and minima in the
// same order on every target (no contraction), so the bytes depend on neither target nor CPU
#include "learn/hwy_targets.hpp"  // first: the targets compiled

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "learn/pheromone_step.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "learn/pheromone_step.hpp"

HWY_BEFORE_NAMESPACE();
namespace swarmnav::stencil::HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;

// a vector of cells at a time, each neighbour an unaligned load, the four added left, right,
// below, above. The cap is Highway's Min(v, cap), which is v < cap ? v : cap with NaN included
// on every target compiled (x86's minimum returns its second operand where either is NaN; the
// portable targets test for NaN first)
void step_by_loads(const float* in, float* out, const float* self, const float* gain, int width, int cells, float cap) {
  const hn::ScalableTag<float> df;
  const auto top = hn::Set(df, cap);
  for (int c = 0; c < cells; c += static_cast<int>(hn::Lanes(df))) {
    const float* at = in + c;
    const auto around =
        hn::LoadU(df, at - 1) + hn::LoadU(df, at + 1) + hn::LoadU(df, at - width) + hn::LoadU(df, at + width);
    const auto v = hn::Load(df, self + c) * hn::Load(df, at) + hn::Load(df, gain + c) * around;
    hn::Store(hn::Min(v, top), df, out + c);
  }
}

}  // namespace swarmnav::stencil::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swarmnav::stencil {

HWY_EXPORT(step_by_loads);

StencilStep stencil_step(std::int64_t target) {
  return HWY_DISPATCH_TABLE(step_by_loads)[simd::dispatch_index(target)];
}

}  // namespace swarmnav::stencil
#endif  // HWY_ONCE
