// Eight contacts of the linear law at once, in registers (internal to the
// library).
//
// Why: a group whose balls lie in 16-ball windows on both sides (see
// contact_staging.hpp) can be loaded straight into vector registers, run
// through the law's force function instantiated for Lanes (lanes.hpp), and
// added to the accumulators through its scatter windows (contact_scatter.hpp)
// without passing through memory in between. The arithmetic is the same
// function as for one contact; only the number type differs.
#pragma once
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#include "bpm/core/laws.hpp"
#include "contact_kernel.hpp"
#include "contact_scatter.hpp"
#include "contact_staging.hpp"

namespace bpm::detail {

// The eight-lane paths are compiled for one law type. A second law with the
// kLanePaths flag would need them to become templates over the law.
using LaneLaw = LinearBondedLaw;
template <std::size_t... I>
constexpr bool lanes_only_for_lane_law(std::index_sequence<I...>) {
  return ((!std::variant_alternative_t<I, ContactLaw>::kLanePaths ||
           std::is_same_v<std::variant_alternative_t<I, ContactLaw>, LaneLaw>) && ...);
}
static_assert(lanes_only_for_lane_law(std::make_index_sequence<kLawCount>{}),
              "a law with kLanePaths other than the lane paths' law");

// q[base + off[l]] for the eight lanes.
[[gnu::always_inline]] inline Lanes window_load(const double* q, std::uint32_t base,
                                                const std::uint8_t* off) {
#if defined(__AVX512F__)
  std::uint64_t packed;
  std::memcpy(&packed, off, sizeof packed);
  const __m512i rel = _mm512_cvtepu8_epi64(_mm_cvtsi64_si128(static_cast<long long>(packed)));
  return _mm512_permutex2var_pd(_mm512_loadu_pd(q + base), rel, _mm512_loadu_pd(q + base + 8));
#else
  Lanes v;
  for (int l = 0; l < kLanes; ++l) v[l] = q[base + off[l]];
  return v;
#endif
}

[[gnu::always_inline]] inline BallStateT<Lanes> window_balls(const BallArrays& balls,
                                                             std::uint32_t base,
                                                             const std::uint8_t* off) {
  return {window_load(balls.q[0], base, off), window_load(balls.q[1], base, off),
          window_load(balls.q[2], base, off), window_load(balls.q[3], base, off),
          window_load(balls.q[4], base, off), window_load(balls.q[5], base, off)};
}

// Eight flag bytes (0 or 1) as a lane mask, and back.
[[gnu::always_inline]] inline LaneMask load_flags(const std::uint8_t* flags) {
#if defined(__AVX512F__) && defined(__AVX512DQ__)
  std::uint64_t packed;
  std::memcpy(&packed, flags, sizeof packed);
  const __m512i wide = _mm512_cvtepu8_epi64(_mm_cvtsi64_si128(static_cast<long long>(packed)));
  return (LaneMask)_mm512_movm_epi64(_mm512_test_epi64_mask(wide, wide));
#else
  LaneMask m;
  for (int l = 0; l < kLanes; ++l) m[l] = flags[l] ? -1 : 0;
  return m;
#endif
}
[[gnu::always_inline]] inline void store_flags(std::uint8_t* flags, LaneMask m) {
#if defined(__AVX512F__)
  const __m128i bytes = _mm512_cvtepi64_epi8(_mm512_and_si512((__m512i)m, _mm512_set1_epi64(1)));
  const auto packed = static_cast<std::uint64_t>(_mm_cvtsi128_si64(bytes));
  std::memcpy(flags, &packed, sizeof packed);
#else
  for (int l = 0; l < kLanes; ++l) flags[l] = m[l] != 0;
#endif
}

// q[idx[l]] for the eight lanes: a hardware gather, for a group whose balls
// are too spread out for windows (still far cheaper than eight contacts one
// by one through the law table).
[[gnu::always_inline]] inline Lanes gather_load(const double* q, const std::uint32_t* idx) {
#if defined(__AVX512F__)
  const __m256i at = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(idx));
  return _mm512_i32gather_pd(at, q, 8);
#else
  Lanes v;
  for (int l = 0; l < kLanes; ++l) v[l] = q[idx[l]];
  return v;
#endif
}

[[gnu::always_inline]] inline BallStateT<Lanes> gather_balls(const BallArrays& balls,
                                                             const std::uint32_t* idx) {
  return {gather_load(balls.q[0], idx), gather_load(balls.q[1], idx),
          gather_load(balls.q[2], idx), gather_load(balls.q[3], idx),
          gather_load(balls.q[4], idx), gather_load(balls.q[5], idx)};
}

// The forces of contacts [k, k + 8) between the balls a and b, whose
// history is updated in place.
[[gnu::always_inline]] inline PairForceT<Lanes> linear_group_forces(const LinearBondedLaw& law,
                                                                   const ContactKernel& kernel,
                                                                   const BallStateT<Lanes>& a,
                                                                   const BallStateT<Lanes>& b,
                                                                   std::size_t k) {
  Lanes shear;
  std::memcpy(&shear, kernel.shear + k, sizeof shear);
  LaneMask bonded = load_flags(kernel.bonded + k);
  const PairForceT<Lanes> f = pair_force(law, a, b, kernel.dt, shear, bonded);
  std::memcpy(kernel.shear + k, &shear, sizeof shear);
  store_flags(kernel.bonded + k, bonded);
  return f;
}

// The windowed group w of contacts [k, k + 8).
[[gnu::always_inline]] inline PairForceT<Lanes> linear_group_forces(const LinearBondedLaw& law,
                                                                   const ContactKernel& kernel,
                                                                   const BallArrays& balls,
                                                                   const WindowGroup& w,
                                                                   std::size_t k) {
  return linear_group_forces(law, kernel, window_balls(balls, w.i_base, w.di),
                             window_balls(balls, w.j_base, w.dj), k);
}

// Contacts [k, k + 8) of balls ci[k + l] and cj[k + l], gathered.
[[gnu::always_inline]] inline PairForceT<Lanes> gathered_group_forces(const LinearBondedLaw& law,
                                                                     const ContactKernel& kernel,
                                                                     const BallArrays& balls,
                                                                     const std::uint32_t* ci,
                                                                     std::size_t k) {
  return linear_group_forces(law, kernel, gather_balls(balls, ci + k),
                             gather_balls(balls, kernel.cj + k), k);
}

// The sum of |contact force| (N) over the group's eight contacts, lane by lane.
[[gnu::always_inline]] inline double force_magnitude_sum(const PairForceT<Lanes>& f) {
  const Lanes magnitude = lane_sqrt(f.fx * f.fx + f.fy * f.fy);
  double sum = 0.0;
  for (int l = 0; l < kLanes; ++l) sum += magnitude[l];
  return sum;
}

}  // namespace bpm::detail
