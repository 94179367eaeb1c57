#include "bpm/neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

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
    nx = std::max(1, static_cast<int>(std::ceil(b.width() / size)));
    ny = std::max(1, static_cast<int>(std::ceil(b.height() / size)));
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

std::vector<PairImage> find_pairs(const Particles& p, double skin, const PeriodicX& per) {
  std::vector<PairImage> pairs;
  if (p.size() < 2) return pairs;
  const CellGrid grid(p, 2.0 * max_radius(p) + skin, per);
  std::vector<PairImage> near;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    near.clear();
    const int cx = grid.clamp_x(p.x[i]), cy = grid.clamp_y(p.y[i]);
    int cols[3];
    const int n_cols = grid.columns(cx, cols);
    for (int gy = std::max(0, cy - 1); gy <= std::min(grid.ny - 1, cy + 1); ++gy)
      for (int c = 0; c < n_cols; ++c) {
        const auto cell = static_cast<std::size_t>(gy) * grid.nx + cols[c];
        for (auto k = grid.cell_begin[cell]; k < grid.cell_begin[cell + 1]; ++k) {
          const std::uint32_t j = grid.members[k];
          if (j <= i) continue;
          const double cut = p.radius[i] + p.radius[j] + skin;
          double dx = p.x[j] - p.x[i];
          const std::int8_t image = per.nearest_image(dx);
          if (image) dx += image * per.width;
          const double dy = p.y[j] - p.y[i];
          if (dx * dx + dy * dy < cut * cut) near.push_back({i, j, image});
        }
      }
    std::sort(near.begin(), near.end(),
              [](const PairImage& a, const PairImage& b) { return a.j < b.j; });
    pairs.insert(pairs.end(), near.begin(), near.end());
  }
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
  auto& c = m.contacts;
  const auto& p = m.particles;
  for (std::size_t k = 0; k < c.size(); ++k)
    c.image[k] = m.periodic_x.nearest_image(p.x[c.j[k]] - p.x[c.i[k]]);
}

void update_contacts(Model& m, double skin) {
  wrap_into_period(m);
  const auto pairs = find_pairs(m.particles, skin, m.periodic_x);
  // the step loop keeps contacts in its own order; merge needs (i, j) order
  Contacts old;
  {
    const auto& c = m.contacts;
    std::vector<std::size_t> idx(c.size());
    std::iota(idx.begin(), idx.end(), std::size_t{0});
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
      return c.i[a] != c.i[b] ? c.i[a] < c.i[b] : c.j[a] < c.j[b];
    });
    for (auto k : idx) old.push_from(c, k);
  }
  Contacts& c = m.contacts;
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
  auto& c = m.contacts;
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
