// Why the fused band sweep gives the same result as separate force and
// integration loops: contacts are sorted by i with i < j, so every contact of
// ball q has i <= q. Sweeping balls in increasing order, once the contacts
// of band [b, e) are computed, every contact of every ball in the band is
// known, and no contact computed later (all with i >= e) reads a ball of the
// band. Each ball therefore moves only after every force that reads its old
// state is computed. Contacts whose j lies in a later chunk (seams) are
// computed first, so chunks can be swept by different threads.
//
// Bytes: forces are summed into a small per-chunk ring that stays in L1/L2,
// so per step a contact streams j, its shear force and two flags (~22 B) and
// a ball streams its state once (~125 B); nothing per contact is written back
// but the shear force.
//
// Determinism: each contact force is computed once, and each ball sums its
// seam contacts, then its other contacts, in contact order. The chunk count
// depends on N only, so results do not depend on the number of threads.
#include "bpm/stepper.hpp"

#include <algorithm>
#include <bit>
#include <numeric>
#include <cmath>
#include <sstream>

#include "bpm/neighbours.hpp"
#include "contact_kernel.hpp"

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace bpm {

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

constexpr std::uint32_t kBand = 256;  // balls per band
constexpr std::uint32_t kChunkParticles = 4096;
}  // namespace

Stepper::Stepper(Model& model, StepSettings settings, BoundarySet boundaries)
    : m_(model), s_(settings), b_(std::move(boundaries)) {
  auto& p = m_.particles;
  if (b_.is_boundary.size() != p.size()) b_.is_boundary.assign(p.size(), 0);
  double r_min = kInf;
  for (double r : p.radius) r_min = std::min(r_min, r);
  skin_ = s_.skin > 0.0 ? s_.skin : 0.1 * (p.size() ? r_min : 1.0);
  if (!(s_.dt > 0.0) || !std::isfinite(s_.dt))
    throw InputError("timestep dt = " + std::to_string(s_.dt) + " s must be positive");
  if (s_.check_every < 1) s_.check_every = 1;
  update_contacts(m_, skin_);
  layout();
  const double dt_crit = critical_timestep(m_);
  if (s_.refuse_unstable_dt && s_.dt > dt_crit) {
    std::ostringstream msg;
    msg << "timestep dt = " << s_.dt << " s exceeds the critical timestep " << dt_crit
        << " s of this model (allowed range (0, " << dt_crit << "])";
    throw InputError(msg.str());
  }
}

void Stepper::contacts_changed() { layout(); }

void Stepper::layout() {
  const auto& p = m_.particles;
  auto& c = m_.contacts;
  const auto n = static_cast<std::uint32_t>(p.size());
  const std::uint32_t chunks = std::clamp<std::uint32_t>(n / kChunkParticles, 1, 64);
  chunk_begin_.resize(chunks + 1);
  for (std::uint32_t k = 0; k <= chunks; ++k)
    chunk_begin_[k] = static_cast<std::uint32_t>(static_cast<std::uint64_t>(n) * k / chunks);
  auto chunk_of = [&](std::uint32_t i) {
    return static_cast<std::size_t>(
        std::upper_bound(chunk_begin_.begin(), chunk_begin_.end(), i) - chunk_begin_.begin() - 1);
  };
  // Order: contacts inside a chunk by (i, j), then the seams by (i, j).
  {
    std::vector<std::uint64_t> key(c.size());
    for (std::size_t k = 0; k < c.size(); ++k)
      key[k] = (static_cast<std::uint64_t>(chunk_of(c.i[k]) != chunk_of(c.j[k])) << 63) |
               (static_cast<std::uint64_t>(c.i[k]) << 31) | c.j[k];
    std::vector<std::size_t> idx(c.size());
    std::iota(idx.begin(), idx.end(), std::size_t{0});
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    Contacts sorted;
    for (auto k : idx) sorted.push(c.i[k], c.j[k], c.shear_force[k], c.bonded[k], c.law[k]);
    c = std::move(sorted);
  }
  const auto nc = static_cast<std::uint32_t>(c.size());
  std::uint32_t interior = 0;
  while (interior < nc && chunk_of(c.i[interior]) == chunk_of(c.j[interior])) ++interior;
  contact_begin_.assign(n + 1, 0);
  std::uint32_t reach = 0;  // largest j - i of a contact
  for (std::uint32_t k = 0; k < nc; ++k) {
    if (k < interior) ++contact_begin_[c.i[k] + 1];
    reach = std::max(reach, c.j[k] - c.i[k]);
  }
  for (std::uint32_t i = 0; i < n; ++i) contact_begin_[i + 1] += contact_begin_[i];
  seams_.clear();
  seam_entries_.assign(chunks, {});
  for (std::uint32_t k = interior; k < nc; ++k) {
    const auto s = static_cast<std::uint32_t>(seams_.size());
    seams_.push_back(k);
    seam_entries_[chunk_of(c.i[k])].push_back({c.i[k], s, 1.0});
    seam_entries_[chunk_of(c.j[k])].push_back({c.j[k], s, -1.0});
  }
  for (auto& list : seam_entries_)
    std::stable_sort(list.begin(), list.end(),
                     [](const SeamEntry& a, const SeamEntry& b) { return a.particle < b.particle; });
  seam_force_.assign(4 * seams_.size(), 0.0);
  // Bands whose contacts all use one linear law take the vectorized path.
  std::uint32_t band_contacts = 0;
  band_linear_.clear();
  chunk_first_band_.clear();
  for (std::uint32_t ch = 0; ch < chunks; ++ch) {
    chunk_first_band_.push_back(static_cast<std::uint32_t>(band_linear_.size()));
    for (std::uint32_t b = chunk_begin_[ch]; b < chunk_begin_[ch + 1]; b += kBand) {
      const std::uint32_t e = std::min(chunk_begin_[ch + 1], b + kBand);
      band_contacts = std::max(band_contacts, contact_begin_[e] - contact_begin_[b]);
      bool linear = std::holds_alternative<LinearBondedLaw>(m_.laws[0]);
      for (auto k = contact_begin_[b]; k < contact_begin_[e] && linear; ++k) linear = c.law[k] == 0;
      band_linear_.push_back(linear);
    }
  }
  ring_mask_ = std::bit_ceil(kBand + reach + 1) - 1;
  rings_.assign(chunks, std::vector<double>(3 * (ring_mask_ + 1), 0.0));
  band_force_.assign(chunks, std::vector<double>(4 * static_cast<std::size_t>(band_contacts) + 4));
  chunk_contact_force_.assign(chunks, 0.0);
  chunk_contact_count_.assign(chunks, 0);
  x_ref_ = p.x;
  y_ref_ = p.y;
}

void Stepper::step() {
  update_neighbours();
  compute_forces_and_advance_interior();
  apply_boundaries_and_advance();
  time_ += s_.dt;
  ++steps_;
  if (steps_ % s_.check_every == 0) check_health();
}

void Stepper::update_neighbours() {
  constexpr int kEvery = 10;
  if (steps_ % kEvery != 0) return;
  const auto& p = m_.particles;
  double worst = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dx = p.x[i] - x_ref_[i], dy = p.y[i] - y_ref_[i];
    worst = std::max(worst, dx * dx + dy * dy);
  }
  // A quarter skin now leaves room for motion until the next check.
  if (std::sqrt(worst) > 0.25 * skin_) {
    update_contacts(m_, skin_);
    layout();
  }
}

void Stepper::compute_forces_and_advance_interior() {
  auto& p = m_.particles;
  auto& c = m_.contacts;
  const detail::ContactKernel kernel{p.x.data(),       p.y.data(),     p.vx.data(),
                                     p.vy.data(),      p.omega.data(), p.radius.data(),
                                     c.j.data(),       c.law.data(),   c.shear_force.data(),
                                     c.bonded.data(),  m_.laws.data(), s_.dt};
  const double dt = s_.dt, alpha = s_.local_damping;
  const bool measure = measure_;
  const std::uint8_t* boundary = b_.is_boundary.data();
  const std::uint32_t* cbeg = contact_begin_.data();
  const std::uint32_t* cj = c.j.data();
  const std::uint32_t* ci = c.i.data();
  const std::uint32_t mask = ring_mask_;
  const auto n_seams = static_cast<long>(seams_.size());
  const auto n_chunks = static_cast<long>(chunk_begin_.size()) - 1;
  double* seam_force = seam_force_.data();

  // one chunk: no team (its barriers would only cost time)
#pragma omp parallel if (n_chunks > 1)
  {
    flush_subnormals();
#pragma omp for schedule(static)
    for (long s = 0; s < n_seams; ++s) {
      const auto k = seams_[s];
      const auto f = kernel(ci[k], k);
      seam_force[4 * s] = f.fx;
      seam_force[4 * s + 1] = f.fy;
      seam_force[4 * s + 2] = f.mi;
      seam_force[4 * s + 3] = f.mj;
    }
    // implicit barrier: every seam force is known before any ball moves
#pragma omp for schedule(static)
    for (long ch = 0; ch < n_chunks; ++ch) {
      double* ring = rings_[ch].data();
      const auto& seam_list = seam_entries_[ch];
      std::size_t cursor = 0;
      double force_sum = 0.0;
      std::uint32_t force_count = 0;
      const std::uint32_t end = chunk_begin_[ch + 1];
      std::uint32_t band = chunk_first_band_[ch];
      for (std::uint32_t b = chunk_begin_[ch]; b < end; b += kBand, ++band) {
        const std::uint32_t e = std::min(end, b + kBand);
        const std::uint32_t k0 = cbeg[b], nk = cbeg[e] - k0;
        // forces: every contact with i in the band, into the band buffer
        double* bf = band_force_[ch].data();
        double *bfx = bf, *bfy = bf + nk, *bmi = bf + 2 * nk, *bmj = bf + 3 * nk;
        if (band_linear_[band]) {
          // local copies: the vectorizer needs them in registers
          const LinearBondedLaw linear = std::get<LinearBondedLaw>(m_.laws[0]);
          const detail::ContactKernel kl = kernel;
          const std::uint32_t* cil = ci;
          const long n_band = nk;  // a signed, 64-bit counter lets the loop vectorize
#pragma omp simd
          for (long k = 0; k < n_band; ++k) {
            const std::size_t kc = k0 + static_cast<std::size_t>(k);
            const auto f = kl.eval(linear, cil[kc], kc);
            bfx[k] = f.fx; bfy[k] = f.fy; bmi[k] = f.mi; bmj[k] = f.mj;
          }
        } else {
          for (std::uint32_t k = 0; k < nk; ++k) {
            const auto f = kernel(ci[k0 + k], k0 + k);
            bfx[k] = f.fx; bfy[k] = f.fy; bmi[k] = f.mi; bmj[k] = f.mj;
          }
        }
        // sum them per ball into the ring, in contact order; the i side is
        // summed in registers (all contacts of i are adjacent)
        for (std::uint32_t i = b; i < e; ++i) {
          double sx = 0.0, sy = 0.0, sm = 0.0;
          for (std::uint32_t k = cbeg[i] - k0; k < cbeg[i + 1] - k0; ++k) {
            sx += bfx[k]; sy += bfy[k]; sm += bmi[k];
            double* rj = ring + 3 * (cj[k0 + k] & mask);
            rj[0] -= bfx[k]; rj[1] -= bfy[k]; rj[2] += bmj[k];
          }
          double* ri = ring + 3 * (i & mask);
          ri[0] += sx; ri[1] += sy; ri[2] += sm;
        }
        if (measure) {
          for (std::uint32_t k = 0; k < nk; ++k) force_sum += std::hypot(bfx[k], bfy[k]);
          force_count += nk;
        }
        // integrate: every ball of the band now has all its forces
        for (std::uint32_t q = b; q < e; ++q) {
          double* rq = ring + 3 * (q & mask);
          double fx = rq[0], fy = rq[1], mz = rq[2];
          rq[0] = rq[1] = rq[2] = 0.0;
          for (; cursor < seam_list.size() && seam_list[cursor].particle == q; ++cursor) {
            const auto& se = seam_list[cursor];
            const double* sf = seam_force + 4 * se.seam;
            fx += se.sign * sf[0];
            fy += se.sign * sf[1];
            mz += se.sign > 0.0 ? sf[2] : sf[3];
          }
          if (measure || boundary[q]) {
            p.fx[q] = fx;
            p.fy[q] = fy;
            p.moment[q] = mz;
          }
          if (boundary[q]) continue;  // moved with its boundary condition
          if (alpha > 0.0) {  // PFC local damping: opposes the motion, scales with |F|
            fx -= alpha * std::abs(fx) * std::copysign(1.0, p.vx[q]);
            fy -= alpha * std::abs(fy) * std::copysign(1.0, p.vy[q]);
            mz -= alpha * std::abs(mz) * std::copysign(1.0, p.omega[q]);
          }
          p.vx[q] += fx * p.inv_mass[q] * dt;
          p.vy[q] += fy * p.inv_mass[q] * dt;
          p.omega[q] += mz * p.inv_inertia[q] * dt;
          p.x[q] += p.vx[q] * dt;
          p.y[q] += p.vy[q] * dt;
          p.theta[q] += p.omega[q] * dt;
        }
      }
      chunk_contact_force_[ch] = force_sum;
      chunk_contact_count_[ch] = force_count;
    }
  }
}

// Dashpot force -c v with v centred in time, (v_old + v_new)/2, solved for
// v_new: stable for any c and without the one-step lag of an explicit dashpot.
static double advance_damped(double v, double force, double inv_m, double c, double dt) {
  const double a = 0.5 * c * inv_m * dt;
  return ((1.0 - a) * v + force * inv_m * dt) / (1.0 + a);
}

void Stepper::apply_boundaries_and_advance() {
  auto& p = m_.particles;
  const double dt = s_.dt, alpha = s_.local_damping;
  const double t_force = time_, t_velocity = time_ + 0.5 * dt;
  for (const auto& b : b_.balls) {
    const auto q = b.index;
    double fx = p.fx[q] + b.load_x;
    double fy = p.fy[q] + b.load_y;
    double mz = p.moment[q];
    if (b.dynamic_y >= 0) fy += b.dynamic_scale * b_.dynamic_stresses[b.dynamic_y](t_force);
    p.fx[q] = fx;
    p.fy[q] = fy;
    if (alpha > 0.0) {
      fx -= alpha * std::abs(fx) * std::copysign(1.0, p.vx[q]);
      fy -= alpha * std::abs(fy) * std::copysign(1.0, p.vy[q]);
      mz -= alpha * std::abs(mz) * std::copysign(1.0, p.omega[q]);
    }
    double vx = advance_damped(p.vx[q], fx, p.inv_mass[q], b.damp_x, dt);
    double vy = advance_damped(p.vy[q], fy, p.inv_mass[q], b.damp_y, dt);
    double w = p.omega[q] + mz * p.inv_inertia[q] * dt;
    if (b.prescribed & kDofX) vx = b_.histories[b.history_x](t_velocity);
    if (b.prescribed & kDofY) vy = b_.histories[b.history_y](t_velocity);
    if (b.fixed & kDofX) vx = 0.0;
    if (b.fixed & kDofY) vy = 0.0;
    if (b.fixed & kDofRot) w = 0.0;
    p.vx[q] = vx;
    p.vy[q] = vy;
    p.omega[q] = w;
    p.x[q] += vx * dt;
    p.y[q] += vy * dt;
    p.theta[q] += w * dt;
  }
}

void Stepper::check_health() {
  const double ke = kinetic_energy(m_.particles);
  std::ostringstream msg;
  if (!std::isfinite(ke)) {
    msg << "step " << steps_ << " (t = " << time_ << " s): kinetic energy is not finite; "
        << "the run is unstable (dt = " << s_.dt << " s)";
    throw SimulationError(msg.str());
  }
  if (ke > s_.max_kinetic_energy) {
    msg << "step " << steps_ << " (t = " << time_ << " s): kinetic energy " << ke
        << " J exceeds the runaway limit " << s_.max_kinetic_energy << " J";
    throw SimulationError(msg.str());
  }
}

double Stepper::mean_force_ratio() const {
  const auto& p = m_.particles;
  std::vector<std::uint8_t> held(p.size(), 0);
  for (const auto& b : b_.balls)
    if ((b.fixed | b.prescribed) & (kDofX | kDofY)) held[b.index] = 1;
  double unbalanced = 0.0, contact = 0.0;
  std::size_t free_balls = 0, forces = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (held[i]) continue;
    unbalanced += std::hypot(p.fx[i], p.fy[i]);
    ++free_balls;
  }
  for (std::size_t ch = 0; ch < chunk_contact_force_.size(); ++ch) {
    contact += chunk_contact_force_[ch];
    forces += chunk_contact_count_[ch];
  }
  for (std::size_t s = 0; s < seams_.size(); ++s) {
    contact += std::hypot(seam_force_[4 * s], seam_force_[4 * s + 1]);
    ++forces;
  }
  if (free_balls == 0 || contact == 0.0) return 0.0;
  return (unbalanced / free_balls) / (contact / forces);
}

}  // namespace bpm
