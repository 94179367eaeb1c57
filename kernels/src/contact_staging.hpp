// Staging the ball states of a block of contacts into contiguous arrays
// (internal to the library).
//
// Why: the contact loop vectorizes, but reading x[j] for eight contacts is a
// hardware gather, which costs about as much as the rest of the contact's
// arithmetic together. When the eight balls of a group lie within 16
// consecutive indices (the usual case once contacts are ordered by slot, see
// band_layout.hpp), two plain loads and one permute give the same eight
// values. Groups that are spread out fall back to element-wise loads.
#pragma once
#include <cstdint>
#include <cstring>

#include "contact_kernel.hpp"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace bpm::detail {

inline constexpr std::uint32_t kGroup = 8;       // contacts per window group
inline constexpr std::uint32_t kWindow = 16;     // balls one window spans
inline constexpr std::uint32_t kNoWindow = ~0u;  // group base: not windowed

// Eight consecutive contacts whose i (and j) lie in [base, base + 16).
// Loading reads ball base + d[lane]. Adding the forces back uses, per side,
// a window of 16 balls starting at a multiple of 8 (contact_scatter.hpp):
// slot w gets lane[w] (kGroup: no contact there) and mask marks the slots
// with a contact; the mask is 0 when the side does not fit such a window or
// two contacts share a ball on it, and the scalar path adds that side.
struct ScatterWindow {
  std::uint32_t base = 0;  // a multiple of 8
  std::uint16_t mask = 0;
  std::uint8_t lane[kWindow] = {};
};
struct WindowGroup {
  std::uint32_t i_base = kNoWindow, j_base = kNoWindow;
  std::uint8_t di[kGroup] = {}, dj[kGroup] = {};  // offsets from the bases
  ScatterWindow i_out, j_out;
};

// Ball states of up to kBlock contacts, one contiguous array per quantity.
inline constexpr std::uint32_t kBlock = 64;
struct StagedBlock {
  alignas(64) double a[6][kBlock];  // i side: x, y, vx, vy, omega, radius
  alignas(64) double b[6][kBlock];  // j side
  BallState i_side(long k) const { return {a[0][k], a[1][k], a[2][k], a[3][k], a[4][k], a[5][k]}; }
  BallState j_side(long k) const { return {b[0][k], b[1][k], b[2][k], b[3][k], b[4][k], b[5][k]}; }
};

// The six per-ball arrays the kernel reads.
struct BallArrays {
  const double* q[6];  // x, y, vx, vy, omega, radius
};

// One side of one group: out[s][l] = q[s][base + off[l]].
[[gnu::always_inline]] inline void stage_window(const BallArrays balls, std::uint32_t base,
                                              const std::uint8_t* off, double (*out)[kBlock],
                                              std::uint32_t at) {
#if defined(__AVX512F__)
  std::uint64_t packed;
  std::memcpy(&packed, off, sizeof packed);
  const __m512i rel = _mm512_cvtepu8_epi64(_mm_cvtsi64_si128(static_cast<long long>(packed)));
#pragma GCC unroll 6
  for (int s = 0; s < 6; ++s) {
    const double* q = balls.q[s] + base;
    _mm512_store_pd(out[s] + at,
                    _mm512_permutex2var_pd(_mm512_loadu_pd(q), rel, _mm512_loadu_pd(q + 8)));
  }
#else
  for (int s = 0; s < 6; ++s)
    for (std::uint32_t l = 0; l < kGroup; ++l) out[s][at + l] = balls.q[s][base + off[l]];
#endif
}

// One side of arbitrary contacts: out[s][at + l] = q[s][idx[l]], l < count.
inline void stage_indexed(const BallArrays& balls, const std::uint32_t* idx, std::uint32_t count,
                          double (*out)[kBlock], std::uint32_t at) {
  for (int s = 0; s < 6; ++s)
    for (std::uint32_t l = 0; l < count; ++l) out[s][at + l] = balls.q[s][idx[l]];
}

}  // namespace bpm::detail
