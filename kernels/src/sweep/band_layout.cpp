#include "band_layout.hpp"

#include <algorithm>
#include <bit>
#include <numeric>

namespace bpm::detail {

namespace {
// j - i of a contact to a ball in the same row of the spatial sort is small;
// the next row up is a row length away (tens of balls).
constexpr std::uint32_t kNearOffset = 8;

void reorder(Contacts& c, std::vector<std::uint32_t>& source, const std::vector<std::size_t>& order) {
  Contacts sorted;
  std::vector<std::uint32_t> moved(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    sorted.push_from(c, order[k]);
    moved[k] = source[order[k]];
  }
  c = std::move(sorted);
  source = std::move(moved);
}

WindowGroup window_group(const Contacts& c, std::uint32_t k0, std::uint32_t n) {
  WindowGroup g;
  g.i_out = scatter_window(c.i.data() + k0, 0xFF);
  g.j_out = scatter_window(c.j.data() + k0, 0xFF);
  auto [i_lo, i_hi] = std::minmax_element(c.i.begin() + k0, c.i.begin() + k0 + kGroup);
  auto [j_lo, j_hi] = std::minmax_element(c.j.begin() + k0, c.j.begin() + k0 + kGroup);
  const bool fits = *i_hi - *i_lo < kWindow && *j_hi - *j_lo < kWindow &&
                    *i_lo + kWindow <= n && *j_lo + kWindow <= n;
  if (!fits) return g;
  g.i_base = *i_lo;
  g.j_base = *j_lo;
  for (std::uint32_t l = 0; l < kGroup; ++l) {
    g.di[l] = static_cast<std::uint8_t>(c.i[k0 + l] - *i_lo);
    g.dj[l] = static_cast<std::uint8_t>(c.j[k0 + l] - *j_lo);
  }
  return g;
}
}  // namespace

ScatterWindow scatter_window(const std::uint32_t* ball, std::uint8_t lanes) {
  ScatterWindow w;
  const int count = std::popcount(lanes);
  const std::uint32_t lo = *std::min_element(ball, ball + count);
  w.base = lo - lo % 8;
  std::fill(std::begin(w.lane), std::end(w.lane), kGroup);
  std::uint16_t mask = 0;
  for (int l = 0, r = 0; l < kLanes; ++l) {
    if (!((lanes >> l) & 1)) continue;
    const std::uint32_t slot = ball[r++] - w.base;
    if (slot >= kWindow || w.lane[slot] != kGroup) return w;  // too spread, or a shared ball
    w.lane[slot] = static_cast<std::uint8_t>(l);
    mask |= static_cast<std::uint16_t>(1u << slot);
  }
  w.mask = mask;
  return w;
}

std::vector<std::uint8_t> lane_laws(const std::vector<ContactLaw>& laws) {
  std::vector<std::uint8_t> lanes(laws.size());
  for (std::size_t l = 0; l < laws.size(); ++l) lanes[l] = law_uses_lanes(laws[l]);
  return lanes;
}

BandLayout make_band_layout(Contacts& c, std::uint32_t n, const std::vector<std::uint8_t>& lane_law) {
  BandLayout L;
  const std::uint32_t chunks = std::clamp<std::uint32_t>(n / kChunkParticles, 1, 64);
  L.chunk_begin.resize(chunks + 1);
  // Chunks start at multiples of 8, so no 8-ball half of a scatter window
  // holds balls of two chunks (two threads).
  for (std::uint32_t k = 0; k < chunks; ++k)
    L.chunk_begin[k] = static_cast<std::uint32_t>(static_cast<std::uint64_t>(n) * k / chunks) / 8 * 8;
  L.chunk_begin[chunks] = n;
  std::vector<std::uint32_t> chunk_of(n), band_of(n);
  std::uint32_t bands = 0;
  for (std::uint32_t ch = 0; ch < chunks; ++ch) {
    L.chunk_first_band.push_back(bands);
    for (std::uint32_t q = L.chunk_begin[ch]; q < L.chunk_begin[ch + 1]; ++q) {
      chunk_of[q] = ch;
      band_of[q] = bands + (q - L.chunk_begin[ch]) / kBand;
    }
    bands += (L.chunk_begin[ch + 1] - L.chunk_begin[ch] + kBand - 1) / kBand;
  }
  L.chunk_first_band.push_back(bands);
  const auto nc = static_cast<std::uint32_t>(c.size());
  // Contacts across an x period join the seams: they are computed contact by
  // contact with their image (ContactKernel::seam), and the lane paths never
  // see one (docs/periodic_boundaries.md#step-loop).
  auto is_seam = [&](std::size_t k) {
    return chunk_of[c.i[k]] != chunk_of[c.j[k]] || c.image[k] != 0;
  };
  // 1. (i, j) order, seams last; slots from each ball's contacts in j order
  std::vector<std::size_t> idx(nc);
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    if (is_seam(a) != is_seam(b)) return is_seam(b);
    return c.i[a] != c.i[b] ? c.i[a] < c.i[b] : c.j[a] < c.j[b];
  });
  L.source.resize(nc);
  std::iota(L.source.begin(), L.source.end(), 0u);
  reorder(c, L.source, idx);
  std::uint32_t interior = 0;
  while (interior < nc && !is_seam(interior)) ++interior;
  std::vector<std::uint32_t> slot(interior);
  for (std::uint32_t k = 0, rank[2] = {0, 0}; k < interior; ++k) {
    if (k == 0 || c.i[k] != c.i[k - 1]) rank[0] = rank[1] = 0;
    const int far = c.j[k] - c.i[k] > kNearOffset;
    slot[k] = 16 * far + std::min(rank[far]++, 15u);
  }
  // 2. interior contacts by (band, slot, i), or (band, octet, slot, i) in
  // the bands that octet groups fit; each band's contacts are one run here
  L.band_octets.assign(bands, 0);
  L.band_lane_law.assign(bands, kNoLaneLaw);
  for (std::uint32_t k = 0; k < interior;) {
    const auto b = band_of[c.i[k]];
    const auto law = c.law[k];
    std::vector<std::size_t> band;
    bool one_law = true;
    for (; k < interior && band_of[c.i[k]] == b; ++k) {
      one_law = one_law && c.law[k] == law;
      band.push_back(k);
    }
    if (!one_law || law >= lane_law.size() || !lane_law[law]) continue;
    L.band_lane_law[b] = static_cast<std::int32_t>(law);
    L.band_octets[b] = octet_band_fits(c, slot, std::move(band), n);
  }
  std::vector<std::size_t> order(interior);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto ba = band_of[c.i[a]], bb = band_of[c.i[b]];
    if (ba != bb) return ba < bb;
    if (L.band_octets[ba] && c.i[a] / kGroup != c.i[b] / kGroup) return c.i[a] < c.i[b];
    return slot[a] < slot[b];
  });
  std::vector<std::uint32_t> sorted_slot(interior);
  for (std::uint32_t k = 0; k < interior; ++k) sorted_slot[k] = slot[order[k]];
  for (std::uint32_t k = interior; k < nc; ++k) order.push_back(k);
  reorder(c, L.source, order);
  // 3. bands, groups, seams
  L.band_begin.assign(bands + 1, 0);
  for (std::uint32_t k = 0; k < interior; ++k) ++L.band_begin[band_of[c.i[k]] + 1];
  std::partial_sum(L.band_begin.begin(), L.band_begin.end(), L.band_begin.begin());
  for (std::uint32_t b = 0; b < bands; ++b) {
    L.band_first_group.push_back(static_cast<std::uint32_t>(L.groups.size()));
    L.band_first_octet.push_back(static_cast<std::uint32_t>(L.octets.size()));
    const std::uint32_t k0 = L.band_begin[b], nk = L.band_begin[b + 1] - k0;
    if (L.band_octets[b]) {
      append_octet_groups(c, sorted_slot, k0, nk, L.octets);
      continue;
    }
    for (std::uint32_t g = 0; g + kGroup <= nk; g += kGroup) L.groups.push_back(window_group(c, k0 + g, n));
  }
  L.band_first_octet.push_back(static_cast<std::uint32_t>(L.octets.size()));
  L.seam_entries.assign(chunks, {});
  for (std::uint32_t k = interior; k < nc; ++k) {
    const auto s = static_cast<std::uint32_t>(L.seams.size());
    L.seams.push_back(k);
    L.seam_entries[chunk_of[c.i[k]]].push_back({c.i[k], s, 1.0});
    L.seam_entries[chunk_of[c.j[k]]].push_back({c.j[k], s, -1.0});
  }
  for (auto& list : L.seam_entries)
    std::stable_sort(list.begin(), list.end(),
                     [](const SeamEntry& a, const SeamEntry& b) { return a.particle < b.particle; });
  return L;
}

}  // namespace bpm::detail
