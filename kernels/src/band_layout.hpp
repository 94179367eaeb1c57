// How the stepper orders and groups the contacts (internal to the library).
//
// Balls are cut into chunks (one thread's share; the count depends on N
// only) and chunks into bands of kBand balls, swept in order. Contacts whose
// j lies in another chunk are "seams", computed before the sweep. The other
// contacts are stored band by band, and inside a band by slot, then i:
// slot 0 holds each ball's first near contact (j - i small), slot 16 its
// first far contact (the next row up), and so on. Consecutive contacts of
// one slot then read consecutive balls, on both sides, which lets the
// kernel load them as windows (contact_staging.hpp) instead of gathers.
// Each block of contact forces is added to the balls' accumulators right
// after it is computed (contact_scatter.hpp), in this contact order, which
// depends on N and the contacts only, never on the thread count.
#pragma once
#include <cstdint>
#include <vector>

#include "bpm/state.hpp"
#include "contact_staging.hpp"

namespace bpm::detail {

inline constexpr std::uint32_t kBand = 256;            // balls per band
inline constexpr std::uint32_t kChunkParticles = 4096;  // balls per chunk, about

struct SeamEntry {
  std::uint32_t particle, seam;  // ball, index into seams
  double sign;                   // +1 for i, -1 for j
};

struct BandLayout {
  std::vector<std::uint32_t> chunk_begin;       // balls, per chunk (+ end)
  std::vector<std::uint32_t> chunk_first_band;  // per chunk (+ end)
  std::vector<std::uint32_t> band_begin;        // contacts, per band (+ end)
  std::vector<std::uint32_t> band_first_group;  // per band, into groups
  std::vector<WindowGroup> groups;              // the full groups of 8 of each band
  std::vector<std::uint32_t> seams;             // contact indices of the seams
  std::vector<std::vector<SeamEntry>> seam_entries;  // per chunk, by ball
};

// Reorders the contacts as described above and returns the bookkeeping.
BandLayout make_band_layout(Contacts& c, std::uint32_t n_particles);

}  // namespace bpm::detail
