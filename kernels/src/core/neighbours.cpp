#include "bpm/core/neighbours.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <numeric>

#include "bpm/core/stepper.hpp"  // SimulationError

namespace bpm {

namespace {

// A uniform grid of cells over the particles' bounding box, or, across an
// x-periodic model, over one period: then nx cells of width W / nx >= size
// tile it and the first and last columns are neighbours.
struct CellGrid {
  double x0, y0, size, size_x;
  int nx, ny;
  bool wraps = false;
  std::vector<std::uint32_t> cell_begin, members;  // CSR: members of each cell

  CellGrid(const Particles& p, double cell_size, const PeriodicX& per = {})
      : size(cell_size), size_x(cell_size) {
    const Box b = bounding_box(p);
    x0 = b.xmin;
    y0 = b.ymin;
    const double columns_needed = std::ceil(b.width() / size), rows_needed = std::ceil(b.height() / size);
    // A ball thrown far out by an unstable run would make a grid of more
    // cells than memory holds (or than an int counts): stop and say so. The
    // limit, 16 cells a ball plus 4M (16 MB of cell starts), is far above any
    // specimen's grid: a packed one has about one cell a ball.
    const double cell_limit = 16.0 * static_cast<double>(p.size()) + 4194304.0;
    if (!(columns_needed * rows_needed <= cell_limit))
      throw SimulationError("the balls span " + number_text(b.width()) + " m x " +
                            number_text(b.height()) + " m, " + number_text(columns_needed) +
                            " x " + number_text(rows_needed) + " neighbour cells of " +
                            number_text(size) + " m for " + std::to_string(p.size()) +
                            " balls: a ball has left the model (the run is unstable)");
    nx = std::max(1, static_cast<int>(columns_needed));
    ny = std::max(1, static_cast<int>(rows_needed));
    if (per.on()) {
      // three distinct columns around every cell, or pairs would be found twice
      nx = static_cast<int>(std::floor(per.width / size));
      if (nx < 3)
        throw InputError("an x-periodic model " + number_text(per.width) +
                         " m wide is narrower than three neighbour cells of " +
                         number_text(size) + " m (2 r_max + skin)");
      x0 = per.x0;
      size_x = per.width / nx;
      wraps = true;
    }
    cell_begin.assign(static_cast<std::size_t>(nx) * ny + 1, 0);
    std::vector<std::uint32_t> cell(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      cell[i] = cell_of(p.x[i], p.y[i]);
      ++cell_begin[cell[i] + 1];
    }
    std::partial_sum(cell_begin.begin(), cell_begin.end(), cell_begin.begin());
    members.resize(p.size());
    auto fill = cell_begin;
    for (std::uint32_t i = 0; i < p.size(); ++i) members[fill[cell[i]]++] = i;
  }
  int clamp_x(double x) const {
    return std::clamp(static_cast<int>((x - x0) / size_x), 0, nx - 1);
  }
  int clamp_y(double y) const {
    return std::clamp(static_cast<int>((y - y0) / size), 0, ny - 1);
  }
  std::uint32_t cell_of(double x, double y) const {
    return static_cast<std::uint32_t>(clamp_y(y) * nx + clamp_x(x));
  }
  // The members of the cells around `home` (and of home), as up to nine
  // runs [begin, end) of `members`; returns how many.
  int neighbour_runs(std::size_t home, std::pair<std::uint32_t, std::uint32_t>* runs) const {
    const int hx = static_cast<int>(home % static_cast<std::size_t>(nx));
    const int hy = static_cast<int>(home / static_cast<std::size_t>(nx));
    int cols[3];
    const int n_cols = columns(hx, cols);
    int n = 0;
    for (int gy = std::max(0, hy - 1); gy <= std::min(ny - 1, hy + 1); ++gy)
      for (int c = 0; c < n_cols; ++c) {
        const auto cell = static_cast<std::size_t>(gy) * nx + cols[c];
        runs[n++] = {cell_begin[cell], cell_begin[cell + 1]};
      }
    return n;
  }
  // The columns next to cx (and cx), in increasing order, as up to three
  // indices; across a period they wrap round.
  int columns(int cx, int out[3]) const {
    int n = 0;
    if (wraps) {
      int c[3] = {(cx + nx - 1) % nx, cx, (cx + 1) % nx};
      std::sort(c, c + 3);
      for (int k = 0; k < 3; ++k) out[n++] = c[k];
      return n;
    }
    for (int gx = std::max(0, cx - 1); gx <= std::min(nx - 1, cx + 1); ++gx) out[n++] = gx;
    return n;
  }
};

double max_radius(const Particles& p) {
  double r = 0.0;
  for (double ri : p.radius) r = std::max(r, ri);
  return r;
}

}  // namespace

void PairSearch::find(const Particles& p, double skin, const PeriodicX& per,
                      std::vector<PairImage>& pairs) {
  pairs.clear();
  const std::size_t n = p.size();
  if (n < 2) return;
  const CellGrid grid(p, 2.0 * max_radius(p) + skin, per);
  // Positions and radii copied in cell order: a cell's candidates, and the
  // three cells of a row, are then contiguous in memory. Balls are visited
  // cell by cell for the same reason (their indices may be in any order),
  // and each ball's pairs are moved to its place in i order at the end.
  auto& cx = x_, &cy = y_, &cr = r_;
  cx.resize(n);
  cy.resize(n);
  cr.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t j = grid.members[k];
    cx[k] = p.x[j];
    cy[k] = p.y[j];
    cr[k] = p.radius[j];
  }
  auto& found = found_, &near = near_;
  found.clear();
  near.resize(n);
  auto& place = place_;  // pairs of ball i start at place[i]
  place.assign(n + 1, 0);
  // the candidates of every ball of one cell: up to nine runs of cells,
  // found again only when the next ball is in another cell (so that a grid
  // with many empty cells, a ball far out, costs nothing per empty cell)
  std::array<std::pair<std::uint32_t, std::uint32_t>, 9> runs;
  int n_runs = 0;
  std::size_t runs_of = SIZE_MAX;
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t home = grid.cell_of(cx[a], cy[a]);
    if (home != runs_of) {
      runs_of = home;
      n_runs = grid.neighbour_runs(home, runs.data());
    }
    const std::uint32_t i = grid.members[a];
    std::size_t count = 0;
    for (int r = 0; r < n_runs; ++r)
      for (auto k = runs[r].first; k < runs[r].second; ++k) {
        // written always and kept when it is a pair: the tests are
        // unpredictable, so they select rather than branch
        const std::uint32_t j = grid.members[k];
        const double cut = cr[a] + cr[k] + skin;
        double dx = cx[k] - cx[a];
        const std::int8_t image = per.nearest_image(dx);
        if (image) dx += image * per.width;
        const double dy = cy[k] - cy[a];
        near[count] = {i, j, image};
        count += (j > i) & (dx * dx + dy * dy < cut * cut);
      }
    std::sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(count),
              [](const PairImage& u, const PairImage& v) { return u.j < v.j; });
    place[i + 1] = count;
    found.insert(found.end(), near.begin(), near.begin() + static_cast<std::ptrdiff_t>(count));
  }
  std::partial_sum(place.begin(), place.end(), place.begin());
  pairs.resize(found.size());
  for (const auto& f : found) pairs[place[f.i]++] = f;
}

std::vector<PairImage> find_pairs(const Particles& p, double skin, const PeriodicX& per) {
  std::vector<PairImage> pairs;
  PairSearch().find(p, skin, per, pairs);
  return pairs;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> find_pairs(const Particles& p,
                                                                 double skin) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (const auto& q : find_pairs(p, skin, PeriodicX{})) pairs.emplace_back(q.i, q.j);
  return pairs;
}

void wrap_into_period(Model& m) {
  if (!m.periodic_x.on()) return;
  for (double& x : m.particles.x) x = m.periodic_x.wrap(x);
  auto& c = m.edit_contacts();
  const auto& p = m.particles;
  for (std::size_t k = 0; k < c.size(); ++k)
    c.image[k] = m.periodic_x.nearest_image(p.x[c.j[k]] - p.x[c.i[k]]);
}

void update_contacts(Model& m, double skin) {
  wrap_into_period(m);
  const auto pairs = find_pairs(m.particles, skin, m.periodic_x);
  // a list built or read elsewhere may be in any order; the merge needs (i, j) order
  Contacts old;
  {
    const auto& c = m.contacts();
    std::vector<std::size_t> idx(c.size());
    std::iota(idx.begin(), idx.end(), std::size_t{0});
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
      return c.i[a] != c.i[b] ? c.i[a] < c.i[b] : c.j[a] < c.j[b];
    });
    for (auto k : idx) old.push_from(c, k);
  }
  Contacts& c = m.edit_contacts();
  c.clear();
  std::size_t a = 0;  // cursor in old
  auto key = [](std::uint32_t i, std::uint32_t j) {
    return (static_cast<std::uint64_t>(i) << 32) | j;
  };
  for (const auto& [i, j, image] : pairs) {
    const auto k = key(i, j);
    // old bonded contacts that the search no longer finds are kept: they hold tension
    for (; a < old.size() && key(old.i[a], old.j[a]) < k; ++a)
      if (old.bonded[a]) c.push_from(old, a);
    if (a < old.size() && key(old.i[a], old.j[a]) == k) {
      c.push_from(old, a, i, j);
      ++a;
    } else {
      c.push(i, j, 0.0, 0, m.law_for_pair(i, j), image);
    }
  }
  for (; a < old.size(); ++a)
    if (old.bonded[a]) c.push_from(old, a);
}

std::vector<std::uint32_t> spatial_sort(Model& m, double row_height) {
  auto& p = m.particles;
  const std::size_t n = p.size();
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  if (n == 0) return order;
  // rows one mean diameter high: neighbours are then at most ~2 rows apart
  const CellGrid grid(p, row_height > 0.0 ? row_height : 2.0 * m.mean_radius());
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) key[i] = grid.cell_of(p.x[i], p.y[i]);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return key[a] != key[b] ? key[a] < key[b] : p.x[a] < p.x[b];
  });
  p.permute(order);
  std::vector<std::uint32_t> new_index(n);
  for (std::uint32_t k = 0; k < n; ++k) new_index[order[k]] = k;
  // Swapping i and j leaves the stored shear component unchanged: both the
  // force on "i" and the tangent t flip sign.
  auto& c = m.edit_contacts();
  std::vector<std::size_t> idx(c.size());
  // The x image is that of j seen from i: it flips with them.
  for (std::size_t k = 0; k < c.size(); ++k) {
    auto a = new_index[c.i[k]], b = new_index[c.j[k]];
    c.i[k] = std::min(a, b);
    c.j[k] = std::max(a, b);
    if (a > b) c.image[k] = static_cast<std::int8_t>(-c.image[k]);
  }
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    return c.i[a] != c.i[b] ? c.i[a] < c.i[b] : c.j[a] < c.j[b];
  });
  Contacts sorted;
  for (auto k : idx) sorted.push_from(c, k);
  c = std::move(sorted);
  return order;
}

}  // namespace bpm
