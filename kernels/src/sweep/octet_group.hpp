// Octet groups: the contacts of eight aligned balls, one lane per ball
// (internal to the library).
//
// Why: in a packing where almost every ball has the same number of contacts
// (the organized lattices), the i side of a group can be the eight balls
// ball0 .. ball0 + 7 themselves, ball0 a multiple of 8. Their state is then
// loaded once per octet with plain loads, the forces on them are summed in
// registers over the octet's groups, and they are added to the accumulators
// by one aligned load, add and store per component and octet. In the
// window groups (contact_staging.hpp) each group loads and scatters its i
// side through permutes, and consecutive groups write the same cache lines
// one after the other; that was a third of the step.
//
// A group holds the octet's contacts of one slot (band_layout.hpp), stored
// one after the other in lane order; `lanes` marks the balls that have one.
// Empty lanes are computed too (they read ball j_base) and their forces are
// set to zero; their history is neither read nor written.
//
// Order: each group adds its j sides as it is computed (lane order), the
// octet adds its i sums after its last group. This depends on the contacts
// only, never on the thread count.
#pragma once
#include <cstdint>
#include <cstring>

#include "bpm/core/laws.hpp"
#include "contact_group.hpp"
#include "contact_kernel.hpp"
#include "contact_scatter.hpp"
#include "contact_staging.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace bpm::detail {

struct OctetGroup {
  std::uint32_t ball0 = 0;   // the octet's first ball, a multiple of 8
  std::uint32_t k = 0;       // the first contact; count contacts follow
  std::uint32_t j_base = 0;  // the j window: ball j_base + dj[lane]
  std::uint8_t lanes = 0;    // bit l: ball ball0 + l has a contact here
  std::uint8_t count = 0;    // number of set bits of lanes
  std::uint8_t last = 0;     // 1 for the octet's last group
  std::uint8_t dj[kGroup] = {};
  ScatterWindow j_out;       // lane[] holds ball lanes; mask 0: lane by lane
};

// The eight balls from ball0 on.
[[gnu::always_inline]] inline BallStateT<Lanes> octet_balls(const BallArrays& balls,
                                                            std::uint32_t ball0) {
  Lanes v[6];
  for (int a = 0; a < 6; ++a) std::memcpy(&v[a], balls.q[a] + ball0, sizeof(Lanes));
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

// All bits set in the lanes of `bits`.
[[gnu::always_inline]] inline LaneMask lane_mask(std::uint8_t bits) {
#if defined(__AVX512DQ__)
  return (LaneMask)_mm512_movm_epi64(bits);
#else
  LaneMask m;
  for (int l = 0; l < kLanes; ++l) m[l] = (bits >> l) & 1 ? -1 : 0;
  return m;
#endif
}

// The shear forces of the group's contacts, in their lanes (0 elsewhere).
[[gnu::always_inline]] inline Lanes expand_load(const double* src, std::uint8_t lanes) {
#if defined(__AVX512F__)
  return _mm512_maskz_expandloadu_pd(lanes, src);
#else
  Lanes v{};
  for (int l = 0, r = 0; l < kLanes; ++l)
    if ((lanes >> l) & 1) v[l] = src[r++];
  return v;
#endif
}
[[gnu::always_inline]] inline void compress_store(double* dst, std::uint8_t lanes, int count,
                                                  Lanes v) {
#if defined(__AVX512F__)
  // in a register, then a masked store: the memory form is slow on some cores
  _mm512_mask_storeu_pd(dst, static_cast<__mmask8>((1u << count) - 1),
                        _mm512_maskz_compress_pd(lanes, v));
#else
  (void)count;
  for (int l = 0, r = 0; l < kLanes; ++l)
    if ((lanes >> l) & 1) dst[r++] = v[l];
#endif
}

// The bond flags (bytes, 0 or 1) of the group's contacts, as a lane mask.
[[gnu::always_inline]] inline LaneMask expand_flags(const std::uint8_t* src, std::uint8_t lanes,
                                                   int count) {
#if defined(__AVX512BW__) && defined(__AVX512VL__) && defined(__AVX512DQ__) && defined(__BMI2__)
  const __m128i bytes = _mm_maskz_loadu_epi8(static_cast<__mmask16>((1u << count) - 1), src);
  const unsigned packed = _mm_test_epi8_mask(bytes, bytes);
  return lane_mask(static_cast<std::uint8_t>(_pdep_u32(packed, lanes)));
#else
  (void)count;
  std::uint8_t bits = 0;
  for (int l = 0, r = 0; l < kLanes; ++l)
    if ((lanes >> l) & 1) bits |= static_cast<std::uint8_t>((src[r++] != 0) << l);
  return lane_mask(bits);
#endif
}
[[gnu::always_inline]] inline void compress_flags(std::uint8_t* dst, std::uint8_t lanes,
                                                  int count, LaneMask m) {
#if defined(__AVX512BW__) && defined(__AVX512VL__) && defined(__AVX512DQ__) && defined(__BMI2__)
  const unsigned bits = _mm512_movepi64_mask((__m512i)m);
  const auto packed = static_cast<__mmask16>(_pext_u32(bits, lanes));
  _mm_mask_storeu_epi8(dst, static_cast<__mmask16>((1u << count) - 1),
                       _mm_maskz_set1_epi8(packed, 1));
#else
  (void)count;
  for (int l = 0, r = 0; l < kLanes; ++l)
    if ((lanes >> l) & 1) dst[r++] = m[l] != 0;
#endif
}

// The forces of one group on the octet's balls a (zero in empty lanes); the
// contacts' history is updated in place.
[[gnu::always_inline]] inline PairForceT<Lanes> octet_group_forces(
    const LinearBondedLaw& law, const ContactKernel& kernel, const BallArrays& balls,
    const BallStateT<Lanes>& a, const OctetGroup& g) {
  const auto b = window_balls(balls, g.j_base, g.dj);
  Lanes shear = expand_load(kernel.shear + g.k, g.lanes);
  LaneMask bonded = expand_flags(kernel.bonded + g.k, g.lanes, g.count);
  PairForceT<Lanes> f = pair_force(law, a, b, kernel.dt, shear, bonded);
  compress_store(kernel.shear + g.k, g.lanes, g.count, shear);
  compress_flags(kernel.bonded + g.k, g.lanes, g.count, bonded);
  const LaneMask active = lane_mask(g.lanes);
  const Lanes zero{};
  f.fx = active ? f.fx : zero;
  f.fy = active ? f.fy : zero;
  f.mi = active ? f.mi : zero;
  f.mj = active ? f.mj : zero;
  return f;
}

// out[j] += v[lane] for the group's j sides, through the window when it has
// one, else lane by lane.
[[gnu::always_inline]] inline void add_j_side(double* out, const OctetGroup& g,
                                              const std::uint32_t* cj, Lanes v) {
#if defined(__AVX512F__)
  if (g.j_out.mask) return window_add(out, g.j_out, v);
#endif
  for (int l = 0, r = 0; l < kLanes; ++l)
    if ((g.lanes >> l) & 1) out[cj[g.k + r++]] += v[l];
}

// out[0..8) += v; out is 64-byte aligned (ball0 is a multiple of 8).
[[gnu::always_inline]] inline void add_octet(double* out, Lanes v) {
  Lanes sum;
  std::memcpy(&sum, out, sizeof sum);
  sum += v;
  std::memcpy(out, &sum, sizeof sum);
}

// The groups [g, end) of one band, octet by octet. Returns the sum of
// |contact force| (N) when measure is set.
inline double octet_band_forces(const LinearBondedLaw& law, const ContactKernel& kernel,
                                const BallArrays& balls, const OctetGroup* g,
                                const OctetGroup* end, Accumulators acc, bool measure) {
  double force_sum = 0.0;
  while (g != end) {
    const std::uint32_t q0 = g->ball0;
    const BallStateT<Lanes> a = octet_balls(balls, q0);
    Lanes fx{}, fy{}, m{};
    for (bool more = true; more; ++g) {
      more = !g->last;
      const PairForceT<Lanes> f = octet_group_forces(law, kernel, balls, a, *g);
      fx += f.fx;
      fy += f.fy;
      m += f.mi;
      add_j_side(acc.fx, *g, kernel.cj, -f.fx);
      add_j_side(acc.fy, *g, kernel.cj, -f.fy);
      add_j_side(acc.m, *g, kernel.cj, f.mj);
      if (measure) force_sum += force_magnitude_sum(f);
    }
    add_octet(acc.fx + q0, fx);
    add_octet(acc.fy + q0, fy);
    add_octet(acc.m + q0, m);
  }
  return force_sum;
}

}  // namespace bpm::detail
