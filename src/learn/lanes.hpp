// eight runs side by side, one per lane: the arrays the lane trainer keeps its state in. The
// kernel (lane_step.cpp) reads and writes them a chunk of lanes at a time, one vector of the SIMD
// target it runs on (eight lanes with AVX-512, four with AVX2, two with SSE4 and the portable
// target); the scalar side (lane_trainer.cpp) lane by lane. Internal to learn.
#pragma once

#include <cstdint>

#include "core/rng.hpp"

namespace swarmnav::lanes {

inline constexpr int kLanes = 8;

// one value per lane; aligned so that every chunk of lanes is an aligned vector on any target
template <class T>
struct alignas(64) Lanes {
  T v[kLanes] = {};
  T& operator[](int l) { return v[l]; }
  const T& operator[](int l) const { return v[l]; }
};

// eight xoshiro256** streams: word w of lane l's state at s[w][l]
struct RngLanes {
  Lanes<std::uint64_t> s[4];
  Rng::State lane(int l) const { return {s[0][l], s[1][l], s[2][l], s[3][l]}; }
  void set_lane(int l, const Rng::State& st) {
    for (int w = 0; w < 4; ++w) s[w][l] = st[w];
  }
};

}  // namespace swarmnav::lanes
