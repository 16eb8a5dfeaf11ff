// the few vector operations the lane kernel needs, over Highway, compiled once per SIMD target
// (included by lane_step.cpp inside each target's namespace; Highway's "-inl" convention: the
// guard toggles per target). A vector holds a chunk of the eight lanes: all eight with
// AVX-512, four with AVX2, two with SSE4, one or two with the portable target. Every operation is lane for
// lane what the scalar code does (integer arithmetic, IEEE adds, multiplies and compares, no
// contraction), so a run gives the same bytes in a lane, on any target, as in Trainer.
#if defined(SWARMNAV_LEARN_LANE_OPS_INL_HPP_) == defined(HWY_TARGET_TOGGLE)
#ifdef SWARMNAV_LEARN_LANE_OPS_INL_HPP_
#undef SWARMNAV_LEARN_LANE_OPS_INL_HPP_
#else
#define SWARMNAV_LEARN_LANE_OPS_INL_HPP_
#endif

#include <hwy/highway.h>

#include <cstddef>
#include <cstdint>

#include "core/action_mask.hpp"
#include "learn/lanes.hpp"

HWY_BEFORE_NAMESPACE();
namespace swarmnav::lanes::HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;

// a chunk: at most eight 64-bit lanes, as many as one vector holds
using DI = hn::CappedTag<std::int64_t, kLanes>;
using DU = hn::Rebind<std::uint64_t, DI>;
using DF = hn::Rebind<double, DI>;
using DF32 = hn::Rebind<float, DI>;  // a pheromone level per lane
using DU32 = hn::Repartition<std::uint32_t, DU>;
using I64 = hn::Vec<DI>;  // also the lane masks: -1 or 0
using U64 = hn::Vec<DU>;
using F64 = hn::Vec<DF>;
using F32 = hn::Vec<DF32>;
inline constexpr DI di;
inline constexpr DU du;
inline constexpr DF df;
inline constexpr DF32 df32;
inline constexpr std::size_t kChunk = hn::MaxLanes(di);

// a chunk of a lane array: lanes c .. c + kChunk
HWY_INLINE I64 load(const Lanes<std::int64_t>& x, std::size_t c) { return hn::Load(di, x.v + c); }
HWY_INLINE U64 load(const Lanes<std::uint64_t>& x, std::size_t c) { return hn::Load(du, x.v + c); }
HWY_INLINE F64 load(const Lanes<double>& x, std::size_t c) { return hn::Load(df, x.v + c); }
HWY_INLINE void store(I64 v, Lanes<std::int64_t>& x, std::size_t c) { hn::Store(v, di, x.v + c); }
HWY_INLINE void store(U64 v, Lanes<std::uint64_t>& x, std::size_t c) { hn::Store(v, du, x.v + c); }
HWY_INLINE void store(F64 v, Lanes<double>& x, std::size_t c) { hn::Store(v, df, x.v + c); }

HWY_INLINE I64 splat(std::int64_t v) { return hn::Set(di, v); }
HWY_INLINE F64 splat(double v) { return hn::Set(df, v); }
HWY_INLINE I64 none() { return hn::Zero(di); }

// a condition per lane: a Highway mask (AVX-512's k registers), turned into a vector of -1 or 0
// only where it is stored (LaneData's searching and live) or counted (to_int)
using M = hn::Mask<DI>;
HWY_INLINE M mask_of(I64 v) { return hn::MaskFromVec(v); }
HWY_INLINE I64 vector_of(M m) { return hn::VecFromMask(di, m); }
HWY_INLINE M no_lanes() { return hn::FirstN(di, 0); }

HWY_INLINE M eq(I64 a, I64 b) { return a == b; }
HWY_INLINE M ne(I64 a, I64 b) { return a != b; }
HWY_INLINE M lt(I64 a, I64 b) { return a < b; }
HWY_INLINE M gt(I64 a, I64 b) { return a > b; }
HWY_INLINE M ge(I64 a, I64 b) { return hn::Not(a < b); }
HWY_INLINE M lt(F64 a, F64 b) { return hn::RebindMask(di, a < b); }
HWY_INLINE M gt(F64 a, F64 b) { return hn::RebindMask(di, a > b); }
HWY_INLINE M eq(F64 a, F64 b) { return hn::RebindMask(di, a == b); }
HWY_INLINE M eq(U64 a, U64 b) { return hn::RebindMask(di, a == b); }
HWY_INLINE M both(M a, M b) { return hn::And(a, b); }
// within & (a != b): on AVX-512 one compare under the mask `within`
HWY_INLINE M ne_within(M within, I64 a, I64 b) {
#if HWY_TARGET == HWY_AVX3
  return M{_mm512_mask_cmpneq_epi64_mask(within.raw, a.raw, b.raw)};
#else
  return hn::And(within, ne(a, b));
#endif
}
HWY_INLINE M either(M a, M b) { return hn::Or(a, b); }
HWY_INLINE M and_not(M not_this, M of) { return hn::AndNot(not_this, of); }  // ~not_this & of

HWY_INLINE I64 select(M m, I64 a, I64 b) { return hn::IfThenElse(m, a, b); }
HWY_INLINE F64 select(M m, F64 a, F64 b) { return hn::IfThenElse(hn::RebindMask(df, m), a, b); }
HWY_INLINE U64 select(M m, U64 a, U64 b) { return hn::IfThenElse(hn::RebindMask(du, m), a, b); }

// the lanes of a mask as bits of the eight (chunk c's lane k is bit c + k)
HWY_INLINE unsigned bits(M m, std::size_t c) {
#if HWY_TARGET == HWY_AVX3
  return static_cast<unsigned>(m.raw) << c;
#else
  std::uint8_t b[8] = {};
  hn::StoreMaskBits(di, m, b);
  return static_cast<unsigned>(b[0] & ((1u << kChunk) - 1)) << c;
#endif
}
HWY_INLINE bool any(M m) { return !hn::AllFalse(di, m); }

HWY_INLINE I64 to_int(M m) { return hn::IfThenElseZero(m, splat(std::int64_t{1})); }
HWY_INLINE F64 to_double(I64 v) { return hn::ConvertTo(df, v); }
#if HWY_TARGET == HWY_SCALAR
HWY_INLINE I64 magnitude(I64 v) { return select(lt(v, none()), hn::Neg(v), v); }
#else
HWY_INLINE I64 magnitude(I64 v) { return hn::Abs(v); }
#endif
HWY_INLINE M finite(F64 v) { return eq(v - v, hn::Zero(df)); }  // inf - inf and NaN are NaN
// a b for 0 <= a, b < 2^32 (cells, counts, the grid's side): one 32 x 32 -> 64 multiply
HWY_INLINE I64 mul_small(I64 a, I64 b) {
#if HWY_TARGET == HWY_SCALAR
  return a * b;  // one lane: no 32-bit halves to take
#else
  const DU32 d32;
  return hn::BitCast(di, hn::MulEven(hn::BitCast(d32, a), hn::BitCast(d32, b)));
#endif
}
HWY_INLINE U64 shift_right(U64 v, I64 by) { return v >> hn::BitCast(du, by); }

// loads and stores by lane as scalar loads and stores: faster than gather and scatter
// instructions on the CPU the lanes were tuned on (bench/RESULTS.md, "Lane gathers")
template <class T, class D>
HWY_INLINE hn::Vec<D> load_at(D d, const T* base, I64 index) {
  alignas(64) std::int64_t at[kLanes];
  hn::Store(index, di, at);
  alignas(64) T out[kLanes];
  for (std::size_t l = 0; l < kChunk; ++l) out[l] = base[at[l]];
  return hn::Load(d, out);
}
HWY_INLINE F64 gather(const double* base, I64 index) { return load_at(df, base, index); }
HWY_INLINE I64 gather(const std::int64_t* base, I64 index) { return load_at(di, base, index); }
// writes only the lanes of `mask` (indices of different lanes never collide: each lane owns
// its tables)
template <class T, class D>
HWY_INLINE void store_at(D d, T* base, M mask, I64 index, hn::Vec<D> v) {
  alignas(64) std::int64_t at[kLanes];
  alignas(64) T value[kLanes];
  hn::Store(index, di, at);
  hn::Store(v, d, value);
  const unsigned lanes = bits(mask, 0);
  for (std::size_t l = 0; l < kChunk; ++l)
    if (lanes >> l & 1u) base[at[l]] = value[l];
}
HWY_INLINE void scatter(double* base, M mask, I64 index, F64 v) { store_at(df, base, mask, index, v); }
HWY_INLINE void scatter(std::int64_t* base, M mask, I64 index, I64 v) { store_at(di, base, mask, index, v); }

// pheromone levels at byte addresses, one per lane (each lane's field is an array of its own)
HWY_INLINE F32 gather_levels(I64 address) {
  alignas(64) std::int64_t at[kLanes];
  hn::Store(address, di, at);
  alignas(64) float out[kLanes];
  for (std::size_t l = 0; l < kChunk; ++l) out[l] = *reinterpret_cast<const float*>(at[l]);
  return hn::Load(df32, out);
}
HWY_INLINE void scatter_levels(M mask, I64 address, F32 v) {
  alignas(64) std::int64_t at[kLanes];
  alignas(64) float value[kLanes];
  hn::Store(address, di, at);
  hn::Store(v, df32, value);
  const unsigned lanes = bits(mask, 0);
  for (std::size_t l = 0; l < kChunk; ++l)
    if (lanes >> l & 1u) *reinterpret_cast<float*>(at[l]) = value[l];
}

// table[index] from a table of eight: a permute where a vector holds eight lanes, loads else
template <class T, class D = hn::Rebind<T, DI>>
HWY_INLINE hn::Vec<D> lookup8(const T* table, I64 index) {
  const D d;
  if constexpr (kChunk == 8) {
    return hn::TableLookupLanes(hn::Load(d, table), hn::IndicesFromVec(d, index));
  } else {
    return load_at(d, table, index);
  }
}

// the four action values of each lane's row q[row + 0..3], as four vectors (r[a] holds every
// lane's Q(s, a)): whole rows loaded and transposed, cheaper than four gathers
HWY_INLINE void load_rows(const double* q, I64 row, F64 (&r)[4]) {
  alignas(64) std::int64_t at[kLanes];
  hn::Store(row, di, at);
#if HWY_TARGET == HWY_AVX3
  // rows in pairs, a's low and b's high; 128-bit blocks of lo01 = (l0 a0, l1 a0), (l0 a2, l1 a2),
  // (l2 a0, l3 a0), (l2 a2, l3 a2), and so on; then blocks 0, 2 and 1, 3 of each
  const hn::Half<DF> dh;
  const auto pair = [&](int a, int b) { return hn::Combine(df, hn::LoadU(dh, q + at[b]), hn::LoadU(dh, q + at[a])); };
  const F64 z0 = pair(0, 2), z1 = pair(1, 3), z2 = pair(4, 6), z3 = pair(5, 7);
  const F64 lo01 = hn::InterleaveLower(df, z0, z1), hi01 = hn::InterleaveUpper(df, z0, z1);
  const F64 lo45 = hn::InterleaveLower(df, z2, z3), hi45 = hn::InterleaveUpper(df, z2, z3);
  r[0] = F64{_mm512_shuffle_f64x2(lo01.raw, lo45.raw, 0x88)};
  r[1] = F64{_mm512_shuffle_f64x2(hi01.raw, hi45.raw, 0x88)};
  r[2] = F64{_mm512_shuffle_f64x2(lo01.raw, lo45.raw, 0xdd)};
  r[3] = F64{_mm512_shuffle_f64x2(hi01.raw, hi45.raw, 0xdd)};
#elif HWY_TARGET == HWY_AVX2
  // a row is a vector: a 4 x 4 transpose
  const F64 v0 = hn::LoadU(df, q + at[0]), v1 = hn::LoadU(df, q + at[1]);
  const F64 v2 = hn::LoadU(df, q + at[2]), v3 = hn::LoadU(df, q + at[3]);
  const F64 t0 = hn::InterleaveLower(df, v0, v1), t1 = hn::InterleaveUpper(df, v0, v1);
  const F64 t2 = hn::InterleaveLower(df, v2, v3), t3 = hn::InterleaveUpper(df, v2, v3);
  r[0] = hn::ConcatLowerLower(df, t2, t0);
  r[1] = hn::ConcatLowerLower(df, t3, t1);
  r[2] = hn::ConcatUpperUpper(df, t2, t0);
  r[3] = hn::ConcatUpperUpper(df, t3, t1);
#elif HWY_TARGET == HWY_SCALAR
  for (int a = 0; a < 4; ++a) r[a] = hn::Set(df, q[at[0] + a]);
#else
  // two lanes: a row is two vectors
  const F64 a0 = hn::LoadU(df, q + at[0]), a1 = hn::LoadU(df, q + at[0] + 2);
  const F64 b0 = hn::LoadU(df, q + at[1]), b1 = hn::LoadU(df, q + at[1] + 2);
  r[0] = hn::InterleaveLower(df, a0, b0);
  r[1] = hn::InterleaveUpper(df, a0, b0);
  r[2] = hn::InterleaveLower(df, a1, b1);
  r[3] = hn::InterleaveUpper(df, a1, b1);
#endif
}

// each 4-bit mask's members (mask_member), two bits for each k = 0..3
struct MembersByMask {
  alignas(64) std::int64_t word[16] = {};
  constexpr MembersByMask() {
    for (unsigned mask = 0; mask < 16; ++mask)
      for (unsigned k = 0; k < 4; ++k) word[mask] |= std::int64_t{detail::kMaskMembers[mask * 4 + k]} << (2 * k);
  }
};
inline constexpr MembersByMask kMembersByMask;

// table[index] from a table of sixteen: a permute of two vectors where a vector holds eight
// lanes, loads else
HWY_INLINE I64 lookup16(const std::int64_t (&table)[16], I64 index) {
#if HWY_TARGET == HWY_AVX3
  return I64{_mm512_permutex2var_epi64(hn::Load(di, table).raw, index.raw, hn::Load(di, table + 8).raw)};
#else
  return load_at(di, table, index);
#endif
}

// the k-th action of a 4-bit mask (mask_member). Where a vector holds eight lanes, the mask's
// word is a permute, looked up while k is drawn; else loads by lane would cost more than the
// shifts that take the answer from the 64 packed two bits each
HWY_INLINE I64 member(I64 mask, I64 k) {
  const I64 three = splat(std::int64_t{3});
#if HWY_TARGET == HWY_AVX3
  const U64 word = hn::BitCast(du, lookup16(kMembersByMask.word, mask));
  return hn::And(hn::BitCast(di, shift_right(word, hn::ShiftLeft<1>(hn::And(k, three)))), three);
#else
  const I64 at = hn::ShiftLeft<2>(mask) + hn::And(k, three);
  const I64 word =
      select(lt(at, splat(std::int64_t{32})), splat(detail::kMaskMemberBits[0]), splat(detail::kMaskMemberBits[1]));
  const I64 by = hn::ShiftLeft<1>(hn::And(at, splat(std::int64_t{31})));
  return hn::And(hn::BitCast(di, shift_right(hn::BitCast(du, word), by)), three);
#endif
}

// Rng::next on every lane of a copy of the state (x * 5 and x * 9 as shifts and adds)
HWY_INLINE U64 next(U64 (&s)[4]) {
  const U64 m = hn::ShiftLeft<2>(s[1]) + s[1];
  const U64 r = hn::RotateRight<64 - 7>(m);
  const U64 result = hn::ShiftLeft<3>(r) + r;
  const U64 t = hn::ShiftLeft<17>(s[1]);
  s[2] = hn::Xor(s[2], s[0]);
  s[3] = hn::Xor(s[3], s[1]);
  s[1] = hn::Xor(s[1], s[2]);
  s[0] = hn::Xor(s[0], s[3]);
  s[2] = hn::Xor(s[2], t);
  s[3] = hn::RotateRight<64 - 45>(s[3]);
  return result;
}

// Rng::below(n) of a draw for n in 0..4, without the rejection loop: `reject` marks the lanes
// whose draw Lemire's method rejects (n = 3 and a low word of 0, once in 2^32 draws), which
// the caller redoes with Rng itself
struct Below {
  I64 value;
  M reject;
};
HWY_INLINE Below below(U64 x, I64 n) {
  const U64 m = hn::BitCast(du, mul_small(hn::BitCast(di, hn::ShiftRight<32>(x)), n));
  const M low_zero = eq(hn::And(m, hn::Set(du, std::uint64_t{0xffffffffu})), hn::Zero(du));
  return {hn::BitCast(di, hn::ShiftRight<32>(m)), both(eq(n, splat(std::int64_t{3})), low_zero)};
}

}  // namespace swarmnav::lanes::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // SWARMNAV_LEARN_LANE_OPS_INL_HPP_ toggle
