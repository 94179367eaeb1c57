// Window groups: how eight consecutive contacts find their balls (internal
// to the library).
//
// Why: reading x[j] for eight contacts is a hardware gather, which costs
// about as much as the rest of the contact's arithmetic together. When the
// eight balls of a group lie within 16 consecutive indices (the usual case
// once contacts are ordered by slot, see band_layout.hpp), two plain loads
// and one permute give the same eight values (contact_group.hpp). Groups
// that are spread out are computed contact by contact.
#pragma once
#include <cstdint>

#include "contact_kernel.hpp"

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

// The six per-ball arrays the kernel reads.
struct BallArrays {
  const double* q[6];  // x, y, vx, vy, omega, radius
};

}  // namespace bpm::detail
