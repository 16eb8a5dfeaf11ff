// PheromoneField's stencil by loads, compiled for every SIMD target (pheromone_step.cpp).
// Internal to learn.
#pragma once

#include <cstdint>

namespace swarmnav::stencil {

// out = min(self * in + gain * (in[-1] + in[+1] + in[-width] + in[+width]), cap) over `cells`
// cells from each pointer (a whole number of 16-float blocks, each aligned; `in` readable a
// row either side)
using StencilStep = void (*)(const float* in, float* out, const float* self, const float* gain, int width, int cells,
                             float cap);
// the stencil compiled for a Highway target (its HWY_* bit), or the best this CPU runs for 0 or
// a target it cannot run
StencilStep stencil_step(std::int64_t target);

}  // namespace swarmnav::stencil
