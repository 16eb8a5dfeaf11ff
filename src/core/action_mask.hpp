// sets of actions as 4-bit masks (bit a for action a), for choosing among options without a
// branch per option: which options are open changes from step to step, and a branch on each
// would be mispredicted most of the time
#pragma once

#include <array>
#include <cstdint>

#include "core/cell.hpp"

namespace swarmnav {

using ActionMask = unsigned;  // the low kActionCount bits

namespace detail {
constexpr std::array<std::uint8_t, 16> mask_sizes() {
  std::array<std::uint8_t, 16> t{};
  for (unsigned m = 0; m < 16; ++m)
    for (int a = 0; a < kActionCount; ++a) t[m] = static_cast<std::uint8_t>(t[m] + ((m >> a) & 1u));
  return t;
}
// [mask * 4 + k]: the k-th set bit of mask, lowest first (0 where mask has fewer bits)
constexpr std::array<std::uint8_t, 64> mask_members() {
  std::array<std::uint8_t, 64> t{};
  for (unsigned m = 0; m < 16; ++m) {
    int k = 0;
    for (int a = 0; a < kActionCount; ++a)
      if ((m >> a) & 1u) t[m * 4 + k++] = static_cast<std::uint8_t>(a);
  }
  return t;
}
inline constexpr std::array<std::uint8_t, 16> kMaskSizes = mask_sizes();
inline constexpr std::array<std::uint8_t, 64> kMaskMembers = mask_members();
// the same 64 answers two bits each, [0] holding entries 0..31 (for SIMD lanes: a shift, no load)
constexpr std::array<std::int64_t, 2> mask_member_bits() {
  std::array<std::uint64_t, 2> t{};
  for (unsigned k = 0; k < 64; ++k) t[k / 32] |= std::uint64_t{kMaskMembers[k]} << (2 * (k % 32));
  return {static_cast<std::int64_t>(t[0]), static_cast<std::int64_t>(t[1])};
}
inline constexpr std::array<std::int64_t, 2> kMaskMemberBits = mask_member_bits();
}  // namespace detail

// how many actions the mask holds (a table: baseline x86-64 has no popcount instruction)
constexpr std::uint32_t mask_size(ActionMask m) { return detail::kMaskSizes[m & 15u]; }

// the k-th action of the mask, lowest first; k < mask_size(m)
constexpr int mask_member(ActionMask m, std::uint32_t k) { return detail::kMaskMembers[(m & 15u) * 4 + (k & 3u)]; }

}  // namespace swarmnav
