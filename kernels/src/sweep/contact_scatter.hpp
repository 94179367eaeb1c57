// Adding a group's contact forces to the balls' force accumulators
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
// order); the window path and the lane-by-lane path give the same bits,
// and neither depends on the thread count.
#pragma once
#include <cstdint>
#include <cstring>

#include "bpm/core/lanes.hpp"
#include "accumulators.hpp"
#include "contact_kernel.hpp"
#include "contact_staging.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace bpm::detail {

#if defined(__AVX512F__)
// out[w.base + s] += f[w.lane[s]] for the window's slots, half by half; a
// half without a contact is not touched. Each half is one aligned cache
// line inside one chunk (band_layout.cpp), so a plain load and store are
// safe, and the next group's load of the same line is forwarded from the
// store. Slots without a contact add +0.0, which changes no value.
[[gnu::always_inline]] inline void window_add(double* out, const ScatterWindow& w, Lanes f) {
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

// One side of the first `count` lanes: out[ball[l]] += f[l], through the
// side's window when it has one (w, may be null), else lane by lane.
[[gnu::always_inline]] inline void add_side(double* out, const ScatterWindow* w,
                                            const std::uint32_t* ball, Lanes f, int count) {
#if defined(__AVX512F__)
  if (w && w->mask) return window_add(out, *w, f);
#else
  (void)w;
#endif
  for (int l = 0; l < count; ++l) out[ball[l]] += f[l];
}

// The forces of the first `count` contacts of a group (all eight when it
// has windows, w) on their balls: every i side, then every j side.
[[gnu::always_inline]] inline void add_forces(const PairForceT<Lanes>& f, const WindowGroup* w,
                                              const std::uint32_t* ci, const std::uint32_t* cj,
                                              int count, Accumulators acc) {
  const ScatterWindow* wi = w ? &w->i_out : nullptr;
  const ScatterWindow* wj = w ? &w->j_out : nullptr;
  add_side(acc.fx, wi, ci, f.fx, count);
  add_side(acc.fy, wi, ci, f.fy, count);
  add_side(acc.m, wi, ci, f.mi, count);
  add_side(acc.fx, wj, cj, -f.fx, count);
  add_side(acc.fy, wj, cj, -f.fy, count);
  add_side(acc.m, wj, cj, f.mj, count);
}

}  // namespace bpm::detail
