// the SIMD targets learn's Highway code is compiled for, and the choice of one at run time:
// included first by every file compiled once per target (lane_step.cpp, pheromone_step.cpp), so
// that all agree on the list. Internal to learn.
//
// The portable target is Highway's baseline: EMU128 (plain C++), or HWY_SCALAR (one lane) where
// Highway finds EMU128 broken (GCC before 12.3). Not compiled: SSSE3 (SSE4 serves the same CPUs
// better), AVX3_DL (AVX3's code, with nothing the kernels use), and the scalable targets (SVE,
// RVV), whose vectors cannot be held in the arrays the lanes' kernel keeps a step's values in.
#pragma once

#ifndef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS (HWY_SSSE3 | HWY_AVX3_DL | HWY_SVE | HWY_SVE2 | HWY_SVE_256 | HWY_SVE2_128 | HWY_RVV)
#endif
#include <hwy/targets.h>

#include <cstddef>
#include <cstdint>

namespace swarmnav::simd {

// the targets compiled that this CPU runs (Highway's bits)
inline std::int64_t targets_here() { return hwy::SupportedTargets() & HWY_TARGETS; }

// the index into a Highway dispatch table of `target`, or, for 0 or a target this CPU cannot
// run, of the best it runs: a chooser of our own, not Highway's process-wide one (its Update
// adds the portable fallback)
inline std::size_t dispatch_index(std::int64_t target) {
  hwy::ChosenTarget chosen;
  const std::int64_t here = targets_here();
  chosen.Update((target & here) != 0 ? target : here);
  return chosen.GetIndex();
}

}  // namespace swarmnav::simd
