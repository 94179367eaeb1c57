// Arithmetic that reads the same for one contact and for eight at once.
//
// A contact law's force function is written once, as a template over its
// number type: `double` for one contact, `Lanes` (a GCC vector of eight
// doubles) for a group of eight that the step loop computes together. The
// comparisons of a `double` give a `bool`, those of `Lanes` a `LaneMask`
// (all bits set in the lanes where they hold), and `c ? a : b` selects lane
// by lane for both. The helpers below cover what <cmath> and <algorithm>
// offer only for scalars; each equals its std counterpart lane by lane.
#pragma once
#include <cmath>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace bpm {

using Lanes = double __attribute__((vector_size(64)));
using LaneMask = long __attribute__((vector_size(64)));
inline constexpr int kLanes = 8;

inline double lane_abs(double a) { return std::abs(a); }
inline double lane_sqrt(double a) { return std::sqrt(a); }
inline double lane_min(double a, double b) { return b < a ? b : a; }  // std::min
inline double lane_max(double a, double b) { return a < b ? b : a; }  // std::max
inline bool lane_not(bool m) { return !m; }

inline Lanes lane_abs(Lanes a) { return (Lanes)((LaneMask)a & 0x7fffffffffffffffL); }  // sign bit off
inline Lanes lane_min(Lanes a, Lanes b) { return b < a ? b : a; }
inline Lanes lane_max(Lanes a, Lanes b) { return a < b ? b : a; }
inline LaneMask lane_not(LaneMask m) { return ~m; }
inline Lanes lane_sqrt(Lanes a) {
#if defined(__AVX512F__)
  return _mm512_sqrt_pd(a);
#else
  for (int l = 0; l < kLanes; ++l) a[l] = std::sqrt(a[l]);
  return a;
#endif
}

}  // namespace bpm
