// Adding a block of contact forces to the balls' force accumulators
// (internal to the library).
//
// Why: summing a ball's contacts through index lists is a scalar loop of
// three to six loads and adds per component, with a loop branch per ball;
// it cost as much as the contact forces themselves. A group's eight
// contacts usually touch at most sixteen consecutive balls on each side, so
// when no two of them share a ball on that side, their forces land in that
// window by one permute, one load, one add and one store per component and
// cache line.
//
// Order: every group adds its i sides (lane order), then its j sides (lane
// order); the vector path and the scalar fallback give the same bits
// (sign * f is exact), and neither depends on the thread count.
#pragma once
#include <cstdint>
#include <cstring>

#include "bpm/stepper.hpp"
#include "contact_staging.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace bpm::detail {

// The forces of up to kGroup contacts, one array per component.
struct BlockForces {
  alignas(64) double fx[kGroup], fy[kGroup], mi[kGroup], mj[kGroup];
};

// One side of contacts [at, at + count) of a block, contact by contact:
// out[ball[l]] += sign * f[l].
inline void side_scalar(double* out, const std::uint32_t* ball, const double* f, double sign,
                        std::uint32_t at, std::uint32_t count) {
  for (std::uint32_t l = at; l < at + count; ++l) out[ball[l]] += sign * f[l];
}

// Contacts [at, at + count) of a block: all i sides, then all j sides.
inline void scatter_scalar(const BlockForces& f, std::uint32_t at, std::uint32_t count,
                           const std::uint32_t* ci, const std::uint32_t* cj, Accumulators acc) {
  side_scalar(acc.fx, ci, f.fx, 1.0, at, count);
  side_scalar(acc.fy, ci, f.fy, 1.0, at, count);
  side_scalar(acc.m, ci, f.mi, 1.0, at, count);
  side_scalar(acc.fx, cj, f.fx, -1.0, at, count);
  side_scalar(acc.fy, cj, f.fy, -1.0, at, count);
  side_scalar(acc.m, cj, f.mj, 1.0, at, count);
}

#if defined(__AVX512F__)
// out[w.base + s] += f[w.lane[s]] for the window's slots, half by half; a
// half without a contact is not touched. Each half is one aligned cache
// line inside one chunk (band_layout.cpp), so a plain load and store are
// safe, and the next group's load of the same line is forwarded from the
// store. Slots without a contact add +0.0, which changes no value.
[[gnu::always_inline]] inline void window_add(double* out, const ScatterWindow& w, __m512d f) {
  const __m512d zero = _mm512_setzero_pd();
  for (int half = 0; half < 2; ++half) {
    if (!((w.mask >> (8 * half)) & 0xFF)) continue;
    std::uint64_t packed;
    std::memcpy(&packed, w.lane + 8 * half, sizeof packed);
    const __m512i idx = _mm512_cvtepu8_epi64(_mm_cvtsi64_si128(static_cast<long long>(packed)));
    double* at = out + w.base + 8 * half;
    _mm512_store_pd(at, _mm512_add_pd(_mm512_load_pd(at), _mm512_permutex2var_pd(f, idx, zero)));
  }
}
#endif

// One group of kGroup contacts at block offset at; its windows are w.
[[gnu::always_inline]] inline void scatter_group(const BlockForces& f, std::uint32_t at,
                                                 const WindowGroup& w, const std::uint32_t* ci,
                                                 const std::uint32_t* cj, Accumulators acc) {
#if defined(__AVX512F__)
  if (w.i_out.mask) {
    window_add(acc.fx, w.i_out, _mm512_load_pd(f.fx + at));
    window_add(acc.fy, w.i_out, _mm512_load_pd(f.fy + at));
    window_add(acc.m, w.i_out, _mm512_load_pd(f.mi + at));
  } else {
    side_scalar(acc.fx, ci, f.fx, 1.0, at, kGroup);
    side_scalar(acc.fy, ci, f.fy, 1.0, at, kGroup);
    side_scalar(acc.m, ci, f.mi, 1.0, at, kGroup);
  }
  if (w.j_out.mask) {
    const __m512d zero = _mm512_setzero_pd();
    window_add(acc.fx, w.j_out, _mm512_sub_pd(zero, _mm512_load_pd(f.fx + at)));
    window_add(acc.fy, w.j_out, _mm512_sub_pd(zero, _mm512_load_pd(f.fy + at)));
    window_add(acc.m, w.j_out, _mm512_load_pd(f.mj + at));
  } else {
    side_scalar(acc.fx, cj, f.fx, -1.0, at, kGroup);
    side_scalar(acc.fy, cj, f.fy, -1.0, at, kGroup);
    side_scalar(acc.m, cj, f.mj, 1.0, at, kGroup);
  }
#else
  (void)w;
  scatter_scalar(f, at, kGroup, ci, cj, acc);
#endif
}

}  // namespace bpm::detail
