// Neighbour search on a cell grid, and the update of the persistent contact
// list. Pairs closer than r_i + r_j + skin become contacts; history (shear
// force, bond) of pairs already in the list is carried over; bonded pairs are
// kept however far apart they move, because a bond carries tension.
#pragma once
#include <vector>

#include "bpm/core/model.hpp"

namespace bpm {

// Candidate pairs (i < j, sorted by i then j) with gap below `skin`.
std::vector<std::pair<std::uint32_t, std::uint32_t>> find_pairs(const Particles& p,
                                                                 double skin);

// The same across an x-periodic model (centres in [x0, x0 + W)): each pair
// with the x image of j that brings it nearest to i. `per` off: the pairs
// above, all with image 0. Throws InputError when W holds fewer than three
// neighbour cells (2 r_max + skin), where one pair could touch twice.
struct PairImage {
  std::uint32_t i, j;
  std::int8_t image;
};
std::vector<PairImage> find_pairs(const Particles& p, double skin, const PeriodicX& per);

// The same search, keeping its work arrays between calls, for a caller that
// searches often: the genesis vessel rebuilds its list every few steps while
// the disks compact. `pairs` is overwritten.
class PairSearch {
 public:
  void find(const Particles& p, double skin, const PeriodicX& per, std::vector<PairImage>& pairs);

 private:
  std::vector<double> x_, y_, r_;  // m, in cell order
  std::vector<PairImage> found_, near_;
  std::vector<std::size_t> place_;
};

// x-periodic models: moves every centre into [x0, x0 + W) and gives every
// contact its nearest image again (docs/periodic_boundaries.md#wrapping).
// Does nothing to other models.
void wrap_into_period(Model& m);

// Rebuild model.contacts() from a fresh search, keeping history. Wraps an
// x-periodic model first (wrap_into_period).
void update_contacts(Model& m, double skin);

// Re-order particles along a cell grid, row by row, so that neighbours are
// close in memory, and re-map contacts. Returns the permutation applied.
// The rows are row_height (m) high; 0 means one mean diameter. A lattice
// passes its row spacing, so that each of its rows is one row of the sort.
std::vector<std::uint32_t> spatial_sort(Model& m, double row_height = 0.0);

}  // namespace bpm
