// seeded randomness: one named generator and the project's own distributions.
// std::uniform_*_distribution differs between standard libraries, so it is never used:
// the same seed gives the same bytes with any compiler.
#pragma once

#include <array>
#include <cstdint>

namespace swarmnav {

constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// xoshiro256** (Blackman & Vigna), seeded through splitmix64
class Rng {
 public:
  using State = std::array<std::uint64_t, 4>;

  explicit constexpr Rng(std::uint64_t seed = 0) {
    for (auto& word : s_) {
      seed = splitmix64(seed);
      word = seed;
    }
  }

  constexpr std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // the four state words, and a generator resumed from them (for engines that step several
  // streams at once in SIMD lanes and fall back to this class for a rare draw)
  constexpr State state() const { return {s_[0], s_[1], s_[2], s_[3]}; }
  static constexpr Rng resumed(const State& s) {
    Rng r;
    for (int w = 0; w < 4; ++w) r.s_[w] = s[w];
    return r;
  }

  // uniform in [0, 1) with 53 random bits
  constexpr double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // uniform integer in [0, n), n > 0, without bias (Lemire's multiply-and-reject)
  constexpr std::uint32_t below(std::uint32_t n) {
    std::uint64_t m = (next() >> 32) * n;
    auto low = static_cast<std::uint32_t>(m);
    if (low < n) {
      const std::uint32_t threshold = (0u - n) % n;
      while (low < threshold) {
        m = (next() >> 32) * n;
        low = static_cast<std::uint32_t>(m);
      }
    }
    return static_cast<std::uint32_t>(m >> 32);
  }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4] = {};
};

// the streams a run owns (docs/semantics.md §14): agents, moving obstacles, the goal
// close to a standard normal draw: four uniforms summed and scaled to unit variance, without
// libm, so that every CPU draws the same bits
inline double approx_normal(Rng& rng) {
  constexpr double kSqrt3 = 1.7320508075688772935;
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) sum += rng.uniform01();
  return (sum - 2.0) * kSqrt3;
}

namespace stream {
constexpr std::uint64_t agent(int i) { return 0x1000'0000ULL + static_cast<std::uint64_t>(i); }
constexpr std::uint64_t obstacle(int j) { return 0x2000'0000ULL + static_cast<std::uint64_t>(j); }
inline constexpr std::uint64_t goal = 0x3000'0000ULL;
constexpr std::uint64_t robot(int i) { return 0x4000'0000ULL + static_cast<std::uint64_t>(i); }
inline constexpr std::uint64_t calibration = 0x5000'0000ULL;  // start headings of calibrate
inline constexpr std::uint64_t bootstrap =
    0x7000'0000ULL;  // a summary's intervals (run 0's stream, drawn once per summary)
constexpr std::uint64_t model_agent(int i) { return 0x6000'0000ULL + static_cast<std::uint64_t>(i); }  // ModelEnv draws
// the moving obstacles of a greedy evaluation's env (docs/semantics.md §4): never the training's
constexpr std::uint64_t evaluation_obstacle(int j) { return 0x8000'0000ULL + static_cast<std::uint64_t>(j); }
constexpr std::uint64_t lidar(int i) {
  return 0x9000'0000ULL + static_cast<std::uint64_t>(i);
}  // robot i's range noise
// the optimisers of a tuning, one stream each (run 0 of the tuning's seed)
constexpr std::uint64_t tuner(int k) { return 0xA000'0000ULL + static_cast<std::uint64_t>(k); }
}  // namespace stream

// the generator of one stream of one run: splitmix64 of (seed, run, stream)
constexpr Rng stream_rng(std::uint64_t seed, std::uint64_t run, std::uint64_t stream_id) {
  return Rng(splitmix64(splitmix64(splitmix64(seed) ^ run) ^ stream_id));
}

}  // namespace swarmnav
