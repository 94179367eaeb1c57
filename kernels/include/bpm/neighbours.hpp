// Neighbour search on a cell grid, and the update of the persistent contact
// list. Pairs closer than r_i + r_j + skin become contacts; history (shear
// force, bond) of pairs already in the list is carried over; bonded pairs are
// kept however far apart they move, because a bond carries tension.
#pragma once
#include <vector>

#include "bpm/model.hpp"

namespace bpm {

// Candidate pairs (i < j, sorted by i then j) with gap below `skin`.
std::vector<std::pair<std::uint32_t, std::uint32_t>> find_pairs(const Particles& p,
                                                                 double skin);

// Rebuild model.contacts from a fresh search, keeping history.
void update_contacts(Model& m, double skin);

// Re-order particles along a cell grid, row by row, so that neighbours are
// close in memory, and re-map contacts. Returns the permutation applied.
// The rows are row_height (m) high; 0 means one mean diameter. A lattice
// passes its row spacing, so that each of its rows is one row of the sort.
std::vector<std::uint32_t> spatial_sort(Model& m, double row_height = 0.0);

}  // namespace bpm
