#include "bpm/build/flat_joint.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "bpm/core/boundary.hpp"

namespace bpm {

namespace {

constexpr double kSin60 = 0.86602540378443864676;  // sqrt(3) / 2
constexpr double kCos60 = 0.5;

double row_spacing(double r) { return std::sqrt(3.0) * r; }

// Row index of every ball of an unloaded hexagonal lattice (0 at the bottom).
std::vector<long> row_of_balls(const Model& m, double r) {
  const auto& p = m.particles;
  const double y0 = bounding_box(p).ymin + r, a = row_spacing(r);
  std::vector<long> row(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double k = (p.y[i] - y0) / a;
    row[i] = std::lround(k);
    if (std::abs(k - static_cast<double>(row[i])) > 1e-6)
      throw InputError("the model is not an unloaded hexagonal lattice with horizontal rows");
  }
  return row;
}

long row_count(const std::vector<long>& row) {
  return row.empty() ? 0 : *std::max_element(row.begin(), row.end()) + 1;
}

std::vector<std::size_t> balls_per_row(const std::vector<long>& row) {
  std::vector<std::size_t> n(row_count(row), 0);
  for (long k : row) ++n[k];
  return n;
}

void check_column_shape(const Model& m, const LatticeParams& lp) {
  const auto row = row_of_balls(m, lp.radius);
  const long rows = row_count(row);
  const auto per_row = balls_per_row(row);
  if (rows < 4 || rows % 2 != 0)
    throw InputError("the mirror column needs an even number of rows (at least 4), so that its "
                     "top strip is a short row; height " + std::to_string(lp.height) + " m gives " +
                     std::to_string(rows));
  if (per_row[0] < 2 || per_row[1] + 1 != per_row[0])
    throw InputError("the mirror column needs long rows of N balls and short rows of N - 1 "
                     "(width 2 r N)");
  if (!(lp.strip_depth < lp.radius))
    throw InputError("the mirror column needs strips one ball deep (strip_depth below r)");
}

}  // namespace

double hexagonal_layer_stiffness(double kn, double ks, double radius) {
  // per ball of a row: two contacts, each kn sin^2(60) + ks cos^2(60) vertically
  return 2.0 * (kn * kSin60 * kSin60 + ks * kCos60 * kCos60) / (2.0 * radius * kThickness);
}

double flat_joint_stiffness(double kn, double ks, double radius, double d_ki) {
  // 1/K = 1/K_layer(d_ki kn, d_ki ks) - 1/K_layer(kn, ks)
  return hexagonal_layer_stiffness(kn, ks, radius) * d_ki / (1.0 - d_ki);
}

Model build_mirror_column(const LatticeParams& lp) {
  if (lp.kind != "hexagonal")
    throw InputError("the mirror column is a hexagonal lattice, not " + lp.kind);
  Model m = build_lattice(lp);
  check_column_shape(m, lp);
  auto& p = m.particles;
  const Box b = bounding_box(p);
  const double W = b.width(), r = lp.radius;
  for (std::size_t i = 0; i < p.size(); ++i) {
    // the outer balls of the long rows: centres r from the box edge
    const bool on_plane = std::abs(p.x[i] - b.xmin - r) < 1e-6 * r ||
                          std::abs(b.xmax - p.x[i] - r) < 1e-6 * r;
    if (!on_plane) continue;
    p.mass[i] *= 0.5;
    p.inertia[i] *= 0.5 * kHeldInertiaFactor;
    p.inv_mass[i] = 1.0 / p.mass[i];
    p.inv_inertia[i] = 1.0 / p.inertia[i];
  }
  m.meta["mirror_walls"] = true;
  m.meta["chain_width_fraction"] = (W - 2.0 * r) / W;
  return m;
}

namespace {

// Law 1 for the contacts across the gap above row k (unbonded), the pair
// rule for contacts that form there, and the groups; returns the count.
std::size_t install_joint_law(Model& m, const std::vector<long>& row, long k,
                              const JointBilinearLaw::Params& law) {
  auto& p = m.particles;
  const GroupMask above = m.groups.add("above"), below = m.groups.add("below");
  const GroupMask upper = m.groups.add("joint_upper"), lower = m.groups.add("joint_lower");
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.groups[i] |= row[i] > k ? above : below;
    if (row[i] == k + 1) p.groups[i] |= upper;
    if (row[i] == k) p.groups[i] |= lower;
  }
  m.laws.push_back(JointBilinearLaw{law});
  m.pair_rules.push_back({above, below, static_cast<std::uint8_t>(m.laws.size() - 1)});
  std::size_t switched = 0;
  auto& c = m.edit_contacts();
  for (std::size_t q = 0; q < c.size(); ++q) {
    if ((row[c.i[q]] > k) == (row[c.j[q]] > k)) continue;
    c.law[q] = static_cast<std::uint8_t>(m.laws.size() - 1);
    c.bonded[q] = 0;
    c.shear_force[q] = 0.0;
    ++switched;
  }
  return switched;
}

}  // namespace

Model build_flat_joint_lattice(const LatticeParams& lp, const FlatJointParams& fj,
                               FlatJoint* info) {
  if (!(fj.d_ki > 0.0 && fj.d_ki < 1.0))
    throw ParamError("d_ki must lie in (0, 1) for a joint softer than the rock");
  Model m = build_mirror_column(lp);
  const double r = lp.radius, a = row_spacing(r);
  const auto row = row_of_balls(m, r);
  const long rows = row_count(row);
  // the gap between rows k and k + 1 lies r + a (k + 1/2) above the bottom
  const long k = std::lround((fj.joint_height - r) / a - 0.5);
  if (k < 1 || k + 2 > rows - 1)
    throw InputError("joint_height " + std::to_string(fj.joint_height) +
                     " m leaves no free row on one side of the joint");
  const std::size_t switched = install_joint_law(
      m, row, k, {lp.rock.kn, lp.rock.ks, fj.d_ki, fj.d_kf, fj.d_radius, fj.friction});
  FlatJoint fl;
  fl.joint_height = r + a * (static_cast<double>(k) + 0.5);
  fl.contacts = switched;
  fl.long_row_balls = balls_per_row(row).front();
  fl.chain_width_fraction = m.meta["chain_width_fraction"].get<double>();
  fl.K = flat_joint_stiffness(lp.rock.kn, lp.rock.ks, r, fj.d_ki);
  fl.K_nominal = fl.K * fl.chain_width_fraction;
  m.meta["joint"] = {{"kind", "flat_joint"},         {"joint_height_m", fl.joint_height},
                     {"d_ki", fj.d_ki},              {"joint_contacts", switched},
                     {"K_Pa_per_m", fl.K},           {"K_nominal_Pa_per_m", fl.K_nominal}};
  if (info) *info = fl;
  return m;
}

namespace {

// What a layer's contacts are on the first branch: stiffnesses, and the
// overlap limit of that branch (infinite for the rock).
struct LayerContact {
  double kn = 0, ks = 0;  // N/m
  double overlap_limit = kInf;  // m
};

LayerContact layer_contact(const ContactLaw& law, double r) {
  if (const auto* l = std::get_if<LinearBondedLaw>(&law)) return {l->p.kn, l->p.ks, kInf};
  if (const auto* j = std::get_if<JointBilinearLaw>(&law))
    return {j->p.d_ki * j->p.kn, j->p.d_ki * j->p.ks, j->p.d_radius * r};
  // the prestress below is solved for these two laws' first branches only
  throw InputError("the flat joint's prestress supports the linear_bonded and joint_bilinear "
                   "laws, not " + law_name(law));
}

// Vertical force (N) a diagonal contact passes between two rows h apart
// (centres r apart horizontally) with shear force magnitude S: the normal
// force along the line of centres plus the shear force across it.
double vertical_force(const LayerContact& c, double r, double h, double S) {
  const double d = std::hypot(r, h);
  return (c.kn * (2.0 * r - d) * h + S * r) / d;
}

// The row gap h at which the contact passes F: vertical_force falls with h
// (less overlap), so bisect between touching (h = sqrt(3) r) and an
// overlap far beyond any first branch, to the last representable digit.
double gap_for_force(const LayerContact& c, double r, double F, double S) {
  double hi = row_spacing(r), lo = hi - 0.5 * r;
  for (int it = 0; it < 200 && hi - lo > 0.0; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (vertical_force(c, r, mid, S) > F ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The law of each row gap's contacts (all the same within a gap).
std::vector<int> row_gap_laws(const Model& m, const std::vector<long>& row) {
  const auto& c = m.contacts();
  std::vector<int> law(row_count(row) - 1, -1);
  for (std::size_t q = 0; q < c.size(); ++q) {
    const long lo = std::min(row[c.i[q]], row[c.j[q]]);
    const long span = std::abs(row[c.i[q]] - row[c.j[q]]);
    if (span > 1) throw InputError("a contact spans more than one row gap");
    if (span == 0) continue;
    if (law[lo] >= 0 && law[lo] != c.law[q])
      throw InputError("the contacts of one row gap have different laws");
    law[lo] = c.law[q];
  }
  return law;
}

struct RowGap {
  double gap = 0;    // m between the row centres
  double shear = 0;  // N, shear force magnitude of its contacts
};

// The row gaps at which every diagonal contact passes the vertical force F.
std::vector<RowGap> loaded_row_gaps(const Model& m, const std::vector<long>& row, double F,
                                    Prestress& report) {
  const double r = m.particles.radius.at(0);
  std::vector<RowGap> gaps;
  for (int law : row_gap_laws(m, row)) {
    const LayerContact lc = layer_contact(m.laws.at(law), r);
    // the shear that loading along the first branch leaves: ks times the
    // shear part, cos 60, of the rows' approach F / (kn sin^2 + ks cos^2)
    RowGap g;
    g.shear = lc.ks * kCos60 * F / (lc.kn * kSin60 * kSin60 + lc.ks * kCos60 * kCos60);
    g.gap = gap_for_force(lc, r, F, g.shear);
    const double overlap = 2.0 * r - std::hypot(r, g.gap);
    if (overlap >= lc.overlap_limit)
      throw InputError("the prestress puts joint contacts past the law's first branch");
    if (std::isfinite(lc.overlap_limit))
      report.max_joint_overlap_ratio =
          std::max(report.max_joint_overlap_ratio, overlap / lc.overlap_limit);
    gaps.push_back(g);
  }
  return gaps;
}

// Rows at the loaded gaps (the bottom row stays), at rest, and each
// contact's shear history.
void place_rows(Model& m, const std::vector<long>& row, const std::vector<RowGap>& gaps) {
  auto& p = m.particles;
  std::vector<double> row_y(gaps.size() + 1, bounding_box(p).ymin + p.radius.at(0));
  for (std::size_t k = 1; k < row_y.size(); ++k) row_y[k] = row_y[k - 1] + gaps[k - 1].gap;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.y[i] = row_y[row[i]];
    p.vx[i] = p.vy[i] = p.omega[i] = 0.0;
  }
  auto& c = m.edit_contacts();
  for (std::size_t q = 0; q < c.size(); ++q) {
    const auto i = c.i[q], j = c.j[q];
    if (row[i] == row[j]) {
      c.shear_force[q] = 0.0;  // the rows keep their length: no force along them
      continue;
    }
    // the shear force on i along t = (-ny, nx) resists the approach: on the
    // lower ball it points down, on the upper ball up (docs/flat_joint.md)
    const double sx = p.x[j] > p.x[i] ? 1.0 : -1.0;
    const double S = gaps[std::min(row[i], row[j])].shear;
    c.shear_force[q] = row[i] < row[j] ? -S * sx : S * sx;
  }
}

}  // namespace

Prestress install_uniaxial_prestress(Model& m, double stress) {
  const auto& p = m.particles;
  const double r = p.radius.at(0);
  const auto row = row_of_balls(m, r);
  const auto top = m.members("top");
  for (auto i : top)
    if (row[i] != row_count(row) - 1 || top.size() + 1 != balls_per_row(row).front())
      throw InputError("the prestress needs a mirror column: the top strip must be a short row");
  // each top ball carries the Eq. 7 force on its two contacts
  const double W = bounding_box(p).width();
  Prestress out;
  out.contact_vertical_force = strip_bf_depth(m, "top", W) * stress * 2.0 * r * kThickness / 2.0;
  place_rows(m, row, loaded_row_gaps(m, row, out.contact_vertical_force, out));
  return out;
}

}  // namespace bpm
