#include "genesis_vessel.hpp"

#include <algorithm>
#include <cmath>

#include "bpm/core/local_damping.hpp"
#include "bpm/core/neighbours.hpp"
#include "bpm/core/params.hpp"
#include "bpm/core/state.hpp"
#include "bpm/core/stepper.hpp"

namespace bpm::detail {

void Vessel::rebuild() {
  double r_min = kInf;
  for (double ri : r) r_min = std::min(r_min, ri);
  // Half the smallest radius: rebuilt when motion plus growth eats half of
  // it. Any list that holds every touching pair gives the same forces, in
  // the same order (pairs are in (i, j) order and the others add nothing), so
  // the skin trades list length against rebuilds only: while the disks
  // compact, a fifth of r_min rebuilt every two or three steps.
  skin_ = 0.5 * r_min;
  search_balls_.x = x;  // the search reads positions and radii only
  search_balls_.y = y;
  search_balls_.radius = r;
  search_.find(search_balls_, skin_, PeriodicX{}, pairs_);
  const auto& pairs = pairs_;
  pi_.resize(pairs.size());
  pj_.resize(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    pi_[k] = pairs[k].i;
    pj_[k] = pairs[k].j;
  }
  x_ref_ = x;
  y_ref_ = y;
  r_ref_ = r;
  affine_ = 0.0;
  stale_ = false;
}

void Vessel::stretch(double sx, double sy) {
  double r_max = 0.0;
  for (double ri : r) r_max = std::max(r_max, ri);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] *= sx; y[i] *= sy;
  }
  // the references move with the stretch, so maybe_rebuild sees only the
  // non-affine motion; a candidate pair (distance < 2 r_max + skin) closes by
  // at most |s - 1| times its distance, summed here
  if (x_ref_.size() == x.size())
    for (std::size_t i = 0; i < x.size(); ++i) {
      x_ref_[i] *= sx; y_ref_[i] *= sy;
    }
  affine_ += std::max(std::abs(sx - 1.0), std::abs(sy - 1.0)) * (2.0 * r_max + skin_);
  width *= sx;
  height *= sy;
}

// 1 + 1e-12: far above the few ulp (2e-16 each) by which a squared distance
// and a sum of radii squared round
constexpr double kApart = 1.0 + 1e-12;

void Vessel::maybe_rebuild() {
  if (stale_ || x_ref_.size() != x.size()) return rebuild();
  // A pair can close by both displacements plus both radius growths.
  // First a bound without a root per ball: the largest move plus the largest
  // growth is at least every ball's move plus its growth (sqrt and + round
  // monotonically; kApart covers a d2 rounded another way), so when the
  // bound asks for no rebuild, neither would the exact test: the same steps
  // rebuild.
  double move2 = 0.0, growth = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = x[i] - x_ref_[i], dy = y[i] - y_ref_[i];
    move2 = std::max(move2, dx * dx + dy * dy);
    growth = std::max(growth, std::abs(r[i] - r_ref_[i]));
  }
  if (!(2.0 * (std::sqrt(move2) + growth) * kApart + affine_ > 0.5 * skin_)) return;
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = x[i] - x_ref_[i], dy = y[i] - y_ref_[i];
    worst = std::max(worst, std::sqrt(dx * dx + dy * dy) + std::abs(r[i] - r_ref_[i]));
  }
  if (2.0 * worst + affine_ > 0.5 * skin_) rebuild();
}

void Vessel::step(double alpha) {
  maybe_rebuild();
  const std::size_t n = x.size();
  std::fill(fx.begin(), fx.end(), 0.0);
  std::fill(fy.begin(), fy.end(), 0.0);
  double csum = 0.0, vir = 0.0, vxx = 0.0, vyy = 0.0;
  std::size_t ccount = 0;
  for (std::size_t k = 0; k < pi_.size(); ++k) {
    const auto i = pi_[k], j = pj_[k];
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double d2 = dx * dx + dy * dy, touch = r[i] + r[j];
    // Most candidates are apart; they skip the square root. kApart leaves
    // the rounding of d2, touch^2 and the root far behind, so every pair
    // skipped here has u < 0 below: the same pairs add, the same bits.
    if (d2 > touch * touch * kApart) continue;
    const double d = std::sqrt(d2);
    const double u = touch - d;
    if (u <= 0.0 || d == 0.0) continue;
    const double f = kn * u / d;  // magnitude kn*u along the unit normal
    fx[i] -= f * dx; fy[i] -= f * dy;
    fx[j] += f * dx; fy[j] += f * dy;
    csum += kn * u;
    vir += kn * u * d;
    vxx += f * dx * dx;
    vyy += f * dy * dy;
    ++ccount;
  }
  wall_ = {0.0, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    const double ul = r[i] - x[i], ur = x[i] + r[i] - width;
    const double ub = r[i] - y[i], ut = y[i] + r[i] - height;
    // a wall contact's branch is the ball centre to the wall, r - u
    if (ul > 0.0) { fx[i] += kn * ul; wall_[0] += kn * ul; csum += kn * ul; vir += kn * ul * (r[i] - ul); vxx += kn * ul * (r[i] - ul); ++ccount; }
    if (ur > 0.0) { fx[i] -= kn * ur; wall_[1] += kn * ur; csum += kn * ur; vir += kn * ur * (r[i] - ur); vxx += kn * ur * (r[i] - ur); ++ccount; }
    if (ub > 0.0) { fy[i] += kn * ub; wall_[2] += kn * ub; csum += kn * ub; vir += kn * ub * (r[i] - ub); vyy += kn * ub * (r[i] - ub); ++ccount; }
    if (ut > 0.0) { fy[i] -= kn * ut; wall_[3] += kn * ut; csum += kn * ut; vir += kn * ut * (r[i] - ut); vyy += kn * ut * (r[i] - ut); ++ccount; }
  }
  // central differences with dt = 1 and m = 8 kn (see the header)
  const double inv_m = 1.0 / (8.0 * kn);
  double usum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    usum += std::sqrt(fx[i] * fx[i] + fy[i] * fy[i]);
    const double gx = locally_damped(fx[i], vx[i], alpha);
    const double gy = locally_damped(fy[i], vy[i], alpha);
    vx[i] += gx * inv_m;
    vy[i] += gy * inv_m;
    x[i] += vx[i];
    y[i] += vy[i];
  }
  contact_sum_ = csum;
  virial_ = vir;
  virial_xx_ = vxx;
  virial_yy_ = vyy;
  contact_count_ = ccount;
  unbalanced_sum_ = usum;
  ++steps;
}

double Vessel::mean_force_ratio() const {
  if (contact_count_ == 0 || contact_sum_ == 0.0) return 0.0;
  return (unbalanced_sum_ / static_cast<double>(x.size())) /
         (contact_sum_ / static_cast<double>(contact_count_));
}

long Vessel::cycle(long max_steps, double tol, double alpha, const char* label) {
  Progress progress(label, max_steps);
  long k = 0;
  while (k < max_steps) {
    step(alpha);
    ++k;
    progress.update(k);
    if (k % 50 == 0 && mean_force_ratio() < tol) return k;
  }
  // a static stage that did not converge stops, here as in every other one
  throw SimulationError(std::string(label) + ": the force ratio did not fall below " +
                        number_text(tol) + " in " + std::to_string(max_steps) + " steps (ratio " +
                        number_text(mean_force_ratio()) + ")");
}

std::vector<int> Vessel::contact_counts() const {
  std::vector<int> c(x.size(), 0);
  for (std::size_t k = 0; k < pi_.size(); ++k) {
    const auto i = pi_[k], j = pj_[k];
    if (r[i] + r[j] - std::hypot(x[j] - x[i], y[j] - y[i]) > 0.0) {
      ++c[i];
      ++c[j];
    }
  }
  return c;
}

std::vector<double> Vessel::neighbour_gaps(std::uint32_t i) const {
  // Search the cells around i directly: the Verlet list holds only near pairs.
  std::vector<double> g;
  const double reach = 4.0 * r[i];
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (j == i) continue;
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    if (std::abs(dx) > reach || std::abs(dy) > reach) continue;
    g.push_back(std::hypot(dx, dy) - r[i] - r[j]);
  }
  std::sort(g.begin(), g.end());
  return g;
}

}  // namespace bpm::detail
