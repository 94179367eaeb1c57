// The sweep of one step (docs/step_loop.md#the-sweep).
//
// Why the fused band sweep gives the same result as separate force and
// integration loops: contacts are stored band by band with i < j, so every
// contact of ball q has i <= q. Sweeping balls in increasing order, once the contacts
// of band [b, e) are computed, every contact of every ball in the band is
// known, and no contact computed later (all with i >= e) reads a ball of the
// band. Each ball therefore moves only after every force that reads its old
// state is computed. Contacts whose j lies in a later chunk (seams) are
// computed first, so chunks can be swept by different threads; so are the
// contacts across the seam of an x-periodic model, with their x image.
//
// Layout (band_layout.hpp): contacts are stored band by band and, inside a
// band, by slot, so eight consecutive contacts read their balls as windows,
// not gathers (contact_staging.hpp). Such a group is computed in registers,
// the law instantiated for eight lanes (contact_group.hpp), and its forces
// are added to per-ball accumulators through windows (contact_scatter.hpp).
// Bands of a lattice are stored by octet of balls instead, whose i sides
// are summed in registers (octet_group.hpp). The band is then advanced in
// one vector loop, which clears the accumulators, and its boundary balls
// after it, each from its own forces only.
//
// Determinism: each contact force is computed once and added in a fixed
// order: a chunk's seams (by ball), then its contacts in the order of the
// layout (storage order; an octet's i sums after its groups). The
// chunk count depends on N only, so results do not depend on the number of
// threads.
#include "sweep.hpp"

#include <stdexcept>

#include <algorithm>
#include <cmath>

#include "advance_band.hpp"
#include "contact_group.hpp"
#include "contact_kernel.hpp"
#include "contact_scatter.hpp"
#include "octet_group.hpp"

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace bpm::detail {

namespace {
// Ahead of a wave front a discrete lattice carries exponentially small
// precursors that decay into subnormal numbers, which x86 processes some
// hundred times slower. Flushing them to zero changes nothing physical
// (they are below 1e-308) and is deterministic. Set on every thread.
inline void flush_subnormals() {
#if defined(__SSE2__)
  _mm_setcsr(_mm_getcsr() | 0x8040);  // FTZ | DAZ
#endif
}

// sum + |F| of the first count lanes, one after the other. Not inlined:
// the gathered and the one-by-one paths then round it alike.
[[gnu::noinline]] double add_magnitudes(double sum, const PairForceT<Lanes>& f,
                                               int count) {
  for (int l = 0; l < count; ++l)  // sqrt, not hypot: forces are far from overflow
    sum += std::sqrt(f.fx[l] * f.fx[l] + f.fy[l] * f.fy[l]);
  return sum;
}

// The contacts [k0, k0 + nk) of one band, group by group: their forces,
// added to the accumulators as each group is done. Full groups of a linear
// band are computed eight at a time in registers (contact_group.hpp), their
// balls loaded as windows or, when too spread out, gathered; the rest (a
// band's last few contacts, bands with joint contacts) contact by contact
// through the law table. The eight-lane law rounds like the one-contact law,
// so the path taken changes no bit. Returns the sum of |contact force| (N)
// when measure is set.
double band_forces(const ContactKernel& kernel, const BallArrays& balls,
                          const LaneLaw* linear, const std::uint32_t* ci,
                          const WindowGroup* groups, std::uint32_t k0, std::uint32_t nk,
                          Accumulators acc, bool measure) {
  auto windowed = [&](std::uint32_t g) {  // group at g computed eight at a time
    return linear && g + kGroup <= nk && groups[g / kGroup].i_base != kNoWindow;
  };
  double force_sum = 0.0;
  for (std::uint32_t g = 0; g < nk; g += kGroup) {
    const std::uint32_t k = k0 + g;
    const WindowGroup* w = g + kGroup <= nk ? groups + g / kGroup : nullptr;
    if (windowed(g)) {
      // Two windowed groups side by side: their dependency chains (sqrt,
      // divide, law) overlap in the core. They are added in order, so the
      // result is that of one group after the other.
      const auto f1 = linear_group_forces(*linear, kernel, balls, *w, k);
      if (windowed(g + kGroup)) {
        const auto f2 = linear_group_forces(*linear, kernel, balls, w[1], k + kGroup);
        add_forces(f1, w, ci + k, kernel.cj + k, kGroup, acc);
        add_forces(f2, w + 1, ci + k + kGroup, kernel.cj + k + kGroup, kGroup, acc);
        if (measure) {
          force_sum += force_magnitude_sum(f1);
          force_sum += force_magnitude_sum(f2);
        }
        g += kGroup;
      } else {
        add_forces(f1, w, ci + k, kernel.cj + k, kGroup, acc);
        if (measure) force_sum += force_magnitude_sum(f1);
      }
      continue;
    }
    if (linear && g + kGroup <= nk) {  // eight, too spread out for windows
      const auto f = gathered_group_forces(*linear, kernel, balls, ci, k);
      add_forces(f, w, ci + k, kernel.cj + k, kGroup, acc);
      if (measure) force_sum = add_magnitudes(force_sum, f, kGroup);
      continue;
    }
    // contact by contact through the law table
    const int count = static_cast<int>(std::min(kGroup, nk - g));
    PairForceT<Lanes> f{};
    for (int l = 0; l < count; ++l) {
      const auto pf = kernel(ci[k + l], k + l);
      f.fx[l] = pf.fx; f.fy[l] = pf.fy; f.mi[l] = pf.mi; f.mj[l] = pf.mj;
    }
    add_forces(f, w, ci + k, kernel.cj + k, count, acc);
    if (measure) force_sum = add_magnitudes(force_sum, f, count);
  }
  return force_sum;
}

}  // namespace

void Sweep::layout(const Contacts& model_contacts, const std::vector<ContactLaw>& laws,
                   std::uint32_t n, const std::vector<std::uint32_t>& boundary_index) {
  c_ = model_contacts;
  L_ = make_band_layout(c_, n, lane_laws(laws));
  const Contacts& c = c_;
  relayout_ = false;
  pending = false;
  const std::size_t chunks = L_.chunk_begin.size() - 1;
  seam_force_.assign(4 * L_.seams.size(), 0.0);
  const std::size_t stride = (n + kWindow + 7) / 8 * 8;
  acc_storage_.assign(3 * stride + 8, 0.0);
  double* base = acc_storage_.data();
  while (reinterpret_cast<std::uintptr_t>(base) % 64 != 0) ++base;
  acc_ = {base, base + stride, base + 2 * stride};
  band_boundary_begin_.assign(1, 0);
  for (std::size_t ch = 0; ch < chunks; ++ch)
    for (std::uint32_t b = L_.chunk_begin[ch]; b < L_.chunk_begin[ch + 1]; b += kBand) {
      const std::uint32_t e = std::min(L_.chunk_begin[ch + 1], b + kBand);
      auto k = band_boundary_begin_.back();
      while (k < boundary_index.size() && boundary_index[k] < e) ++k;
      band_boundary_begin_.push_back(k);
    }
  chunk_contact_force_.assign(chunks, 0.0);
  chunk_contact_count_.assign(chunks, 0);
  paths_ = {};
  for (std::size_t b = 0; b + 1 < L_.band_begin.size(); ++b) {
    const std::size_t nk = L_.band_begin[b + 1] - L_.band_begin[b];
    if (L_.band_octets[b])
      paths_.octet += nk;
    else if (L_.band_lane_law[b] != kNoLaneLaw)
      paths_.grouped += nk / kGroup * kGroup;
  }
  paths_.single = c.size() - paths_.octet - paths_.grouped;
}

void Sweep::write_back(Contacts& to) {
  const auto& src = L_.source;
  // the model's list is edited only through edit_contacts(), which lays the copy out again
  if (to.size() != src.size())
    throw std::logic_error("the model's contact list changed size under a running stepper");
  for (std::size_t k = 0; k < src.size(); ++k) {
    const auto q = src[k];
    to.shear_force[q] = c_.shear_force[k];
    to.bonded[q] = c_.bonded[k];
    for (int b = 0; b < kBondSlots; ++b) to.bond[b][q] = c_.bond[b][k];
  }
  pending = false;
}

void Sweep::forces_and_advance(Model& m, const SweepStep& s, BoundaryStep boundaries) {
  auto& p = m.particles;
  auto& c = c_;
  pending = true;  // the step changes the copy's histories
  const auto& L = L_;
  const ContactKernel kernel{p.x.data(),       p.y.data(),     p.vx.data(),
                             p.vy.data(),      p.omega.data(), p.radius.data(),
                             c.j.data(),       c.law.data(),   c.shear_force.data(),
                             c.bonded.data(),
                             {c.bond[0].data(), c.bond[1].data(), c.bond[2].data()},
                             m.laws.data(),    s.dt,
                             c.image.data(),   m.periodic_x.width};
  const BallArrays balls{{p.x.data(), p.y.data(), p.vx.data(), p.vy.data(),
                          p.omega.data(), p.radius.data()}};
  const Accumulators acc = acc_;
  const double dt = s.dt, alpha = s.alpha;
  const bool measure = s.measure, steered = s.steered;
  const Steering steer = s.steer;
  if (steered) chunk_steer_.assign(3 * (L.chunk_begin.size() - 1), 0.0);
  const std::uint8_t* boundary = s.is_boundary;
  const std::uint32_t* ci = c.i.data();
  const auto n_seams = static_cast<long>(L.seams.size());
  const auto n_chunks = static_cast<long>(L.chunk_begin.size()) - 1;
  double* seam_force = seam_force_.data();

  // one chunk: no team (its barriers would only cost time)
#pragma omp parallel if (n_chunks > 1)
  {
    flush_subnormals();
#pragma omp for schedule(static)
    for (long s = 0; s < n_seams; ++s) {
      const auto k = L.seams[s];
      const auto f = kernel.seam(ci[k], k);  // with the x image of a periodic seam
      seam_force[4 * s] = f.fx;
      seam_force[4 * s + 1] = f.fy;
      seam_force[4 * s + 2] = f.mi;
      seam_force[4 * s + 3] = f.mj;
    }
    // implicit barrier: every seam force is known before any ball moves
#pragma omp for schedule(static)
    for (long ch = 0; ch < n_chunks; ++ch) {
      // the chunk's seams first, by ball, then its contacts band by band
      for (const auto& se : L.seam_entries[ch]) {
        const double* sf = seam_force + 4 * se.seam;
        acc.fx[se.particle] += se.sign * sf[0];
        acc.fy[se.particle] += se.sign * sf[1];
        acc.m[se.particle] += se.sign > 0.0 ? sf[2] : sf[3];
      }
      double force_sum = 0.0;
      std::uint32_t force_count = 0;
      const std::uint32_t end = L.chunk_begin[ch + 1];
      std::uint32_t band = L.chunk_first_band[ch];
      for (std::uint32_t b = L.chunk_begin[ch]; b < end; b += kBand, ++band) {
        const std::uint32_t e = std::min(end, b + kBand);
        const std::uint32_t k0 = L.band_begin[band], nk = L.band_begin[band + 1] - k0;
        // Every contact of a ball in [b, e) has i <= ball, so after this
        // band's contacts the band's forces are complete.
        const auto lane_law = L.band_lane_law[band];  // the band's path (band_layout.hpp)
        const auto* linear =
            lane_law == kNoLaneLaw ? nullptr : std::get_if<LaneLaw>(&m.laws[lane_law]);
        if (L.band_octets[band])
          force_sum += octet_band_forces(*linear, kernel, balls,
                                         L.octets.data() + L.band_first_octet[band],
                                         L.octets.data() + L.band_first_octet[band + 1], acc,
                                         measure);
        else
          force_sum += band_forces(kernel, balls, linear, ci,
                                   L.groups.data() + L.band_first_group[band], k0, nk, acc,
                                   measure);
        force_count += nk;
        SteerSums sums;
        if (steered)
          sums = alpha > 0.0 ? advance_band<true, true>(p, b, e, acc, boundary, alpha, dt, steer)
                             : advance_band<false, true>(p, b, e, acc, boundary, alpha, dt, steer);
        else if (alpha > 0.0)
          advance_band<true, false>(p, b, e, acc, boundary, alpha, dt, steer);
        else
          advance_band<false, false>(p, b, e, acc, boundary, alpha, dt, steer);
        const auto edge = boundaries.advance(boundaries.owner, band_boundary_begin_[band],
                                             band_boundary_begin_[band + 1]);
        if (steered) {  // in band order: the chunk's sums do not depend on the threads
          double* cs = chunk_steer_.data() + 3 * ch;
          cs[0] += sums.power + edge[0];
          cs[1] += sums.v2 + edge[1];
          cs[2] += sums.f2 + edge[2];
        }
      }
      chunk_contact_force_[ch] = force_sum;
      chunk_contact_count_[ch] = force_count;
    }
  }
}

double Sweep::mean_contact_force() const {
  double contact = 0.0;
  std::size_t forces = 0;
  for (std::size_t ch = 0; ch < chunk_contact_force_.size(); ++ch) {
    contact += chunk_contact_force_[ch];
    forces += chunk_contact_count_[ch];
  }
  for (std::size_t s = 0; s < L_.seams.size(); ++s) {
    contact += std::sqrt(seam_force_[4 * s] * seam_force_[4 * s] +
                         seam_force_[4 * s + 1] * seam_force_[4 * s + 1]);
    ++forces;
  }
  return forces ? contact / forces : 0.0;
}

double Sweep::steer_sum(int which) const {
  double sum = 0.0;  // chunk by chunk, in order: the same for any thread count
  for (std::size_t ch = 0; 3 * ch < chunk_steer_.size(); ++ch) sum += chunk_steer_[3 * ch + which];
  return sum;
}

}  // namespace bpm::detail
