// Which bands are stored by octet, and their octet groups (see
// octet_group.hpp and band_layout.hpp).
#include <algorithm>

#include "band_layout.hpp"

namespace bpm::detail {

namespace {
std::uint32_t octet_of(std::uint32_t ball) { return ball / kGroup; }

// The runs of equal (octet of i, slot) in `order`, as [begin, end) pairs.
template <class F>
void for_each_run(const Contacts& c, const std::vector<std::uint32_t>& slot,
                  const std::vector<std::size_t>& order, F&& run) {
  for (std::size_t a = 0; a < order.size();) {
    std::size_t b = a + 1;
    while (b < order.size() && octet_of(c.i[order[b]]) == octet_of(c.i[order[a]]) &&
           slot[order[b]] == slot[order[a]])
      ++b;
    run(a, b);
    a = b;
  }
}

}  // namespace

bool octet_band_fits(const Contacts& c, const std::vector<std::uint32_t>& slot,
                     std::vector<std::size_t> band, std::uint32_t n) {
  if (band.empty()) return false;
  std::stable_sort(band.begin(), band.end(), [&](std::size_t a, std::size_t b) {
    const auto oa = octet_of(c.i[a]), ob = octet_of(c.i[b]);
    return oa != ob ? oa < ob : slot[a] < slot[b];
  });
  bool fits = true;
  std::size_t groups = 0;
  for_each_run(c, slot, band, [&](std::size_t a, std::size_t b) {
    ++groups;
    const std::uint32_t ball0 = octet_of(c.i[band[a]]) * kGroup;
    std::uint32_t j_lo = c.j[band[a]], j_hi = j_lo;
    for (std::size_t r = a; r < b; ++r) {
      j_lo = std::min(j_lo, c.j[band[r]]);
      j_hi = std::max(j_hi, c.j[band[r]]);
      // one contact per ball and slot (a slot rank is capped at 15)
      if (r > a && c.i[band[r]] == c.i[band[r - 1]]) fits = false;
    }
    if (ball0 + kGroup > n || j_hi - j_lo >= kWindow || j_lo + kWindow > n) fits = false;
  });
  return fits && static_cast<double>(band.size()) >= kOctetFill * kGroup * groups;
}

void append_octet_groups(const Contacts& c, const std::vector<std::uint32_t>& slot,
                         std::uint32_t k0, std::uint32_t nk, std::vector<OctetGroup>& out) {
  std::vector<std::size_t> order(nk);
  for (std::uint32_t r = 0; r < nk; ++r) order[r] = k0 + r;
  const std::size_t first = out.size();
  for_each_run(c, slot, order, [&](std::size_t a, std::size_t b) {
    OctetGroup g;
    g.k = static_cast<std::uint32_t>(order[a]);
    g.ball0 = octet_of(c.i[g.k]) * kGroup;
    g.count = static_cast<std::uint8_t>(b - a);
    g.j_base = *std::min_element(c.j.begin() + g.k, c.j.begin() + g.k + g.count);
    for (std::uint32_t r = 0; r < g.count; ++r) {
      const std::uint32_t lane = c.i[g.k + r] - g.ball0;
      g.lanes |= static_cast<std::uint8_t>(1u << lane);
      g.dj[lane] = static_cast<std::uint8_t>(c.j[g.k + r] - g.j_base);
    }
    g.j_out = scatter_window(c.j.data() + g.k, g.lanes);
    if (out.size() > first && out.back().ball0 != g.ball0) out.back().last = 1;
    out.push_back(g);
  });
  if (out.size() > first) out.back().last = 1;
}

}  // namespace bpm::detail
