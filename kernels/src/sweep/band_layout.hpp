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
// A band whose balls nearly all have contacts in the same slots (a lattice)
// is stored by octet of balls, then slot, then i instead, and computed in
// octet groups (octet_group.hpp).
// A band takes the eight-lane paths (window, gathered and octet groups) when
// all its contacts use one law and that law's flag allows them (kLanePaths,
// bpm/laws/contact.hpp), whichever its place in the model's law table.
// Each block of contact forces is added to the balls' accumulators right
// after it is computed (contact_scatter.hpp), in this contact order, which
// depends on N and the contacts only, never on the thread count.
// The contacts of an x-periodic model that cross its seam (a non-zero image)
// are seams too, whatever their chunks: the lane paths never see one.
#pragma once
#include <cstdint>
#include <vector>

#include "bpm/core/laws.hpp"
#include "bpm/core/state.hpp"
#include "contact_staging.hpp"
#include "octet_group.hpp"

namespace bpm::detail {

inline constexpr std::uint32_t kBand = 256;            // balls per band
inline constexpr std::uint32_t kChunkParticles = 4096;  // balls per chunk, about
// Octet groups pay for their empty lanes; below this share of full lanes a
// band keeps the window groups, which have none.
inline constexpr double kOctetFill = 0.75;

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
  std::vector<std::uint8_t> band_octets;          // per band: 1 if stored by octet
  std::vector<std::uint32_t> band_first_octet;    // per band (+ end), into octets
  std::vector<OctetGroup> octets;                 // the octet groups of those bands
  // per band: the index into the model's laws that all its contacts use, when
  // that law may take the lane paths; kNoLaneLaw otherwise
  std::vector<std::int32_t> band_lane_law;
  // per laid-out contact, its index in the list the layout was made from
  std::vector<std::uint32_t> source;
};
inline constexpr std::int32_t kNoLaneLaw = -1;

// Per law of a model's table, 1 if its flag lets the lane paths run it.
std::vector<std::uint8_t> lane_laws(const std::vector<ContactLaw>& laws);

// Reorders the contacts as described above and returns the bookkeeping,
// with where each contact was in c before (BandLayout::source).
// lane_law[l] says whether law l may take the lane paths (lane_laws()).
BandLayout make_band_layout(Contacts& c, std::uint32_t n_particles,
                            const std::vector<std::uint8_t>& lane_law);

// Where the balls of one side of a group land in a window starting at a
// multiple of 8 (contact_staging.hpp): ball[r] is the ball of the r-th lane
// set in `lanes` (0xFF: all eight). Mask 0 when they are too spread out or
// two share a ball.
ScatterWindow scatter_window(const std::uint32_t* ball, std::uint8_t lanes);

// Octet layout (octet_layout.cpp). `band` lists one band's contacts in
// (i, j) order and `slot` their slots. Whether they fill octet groups well
// enough (kOctetFill) and every group's balls fit the windows:
bool octet_band_fits(const Contacts& c, const std::vector<std::uint32_t>& slot,
                     std::vector<std::size_t> band, std::uint32_t n_particles);
// The octet groups of contacts [k0, k0 + nk), stored by (octet, slot, i).
void append_octet_groups(const Contacts& c, const std::vector<std::uint32_t>& slot,
                         std::uint32_t k0, std::uint32_t nk, std::vector<OctetGroup>& out);

}  // namespace bpm::detail
