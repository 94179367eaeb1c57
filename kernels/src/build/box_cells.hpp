// The balls inside a square box around a ball of the genesis vessel
// (internal), found on a grid of cells as wide as the box's half-width, so
// that a box meets at most the 3 x 3 cells around its centre. The floater
// reduction asks this for every floater and moves balls as it goes.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "genesis_vessel.hpp"

namespace bpm::detail {

class BoxCells {
 public:
  BoxCells(const Vessel& v, double half) : half_(half), width_(v.width), height_(v.height) {
    nx_ = std::max(1, static_cast<int>(v.width / half));
    ny_ = std::max(1, static_cast<int>(v.height / half));
    cells_.resize(static_cast<std::size_t>(nx_) * ny_);
    home_.resize(v.size());
    for (std::uint32_t i = 0; i < v.size(); ++i) {
      home_[i] = cell(v.x[i], v.y[i]);
      cells_[home_[i]].push_back(i);
    }
  }
  // Balls j != i with |x_j - x_i| < half and |y_j - y_i| < half, ascending.
  void near(const Vessel& v, std::uint32_t i, std::vector<std::uint32_t>& out) const {
    out.clear();
    const int cx = column(v.x[i]), cy = row(v.y[i]);
    for (int gy = std::max(0, cy - 1); gy <= std::min(ny_ - 1, cy + 1); ++gy)
      for (int gx = std::max(0, cx - 1); gx <= std::min(nx_ - 1, cx + 1); ++gx)
        for (auto j : cells_[static_cast<std::size_t>(gy) * nx_ + gx])
          if (j != i && std::abs(v.x[j] - v.x[i]) < half_ && std::abs(v.y[j] - v.y[i]) < half_)
            out.push_back(j);
    std::sort(out.begin(), out.end());
  }
  // Ball i has moved: file it under the cell it is now in.
  void moved(const Vessel& v, std::uint32_t i) {
    const auto now = cell(v.x[i], v.y[i]);
    if (now == home_[i]) return;
    auto& old = cells_[home_[i]];
    old.erase(std::find(old.begin(), old.end(), i));
    cells_[now].push_back(i);
    home_[i] = now;
  }

 private:
  // Cells are at least `half` wide; a ball outside the vessel is filed in
  // the edge cell, which only puts it further from the boxes that scan it.
  int column(double x) const { return std::clamp(static_cast<int>(x / cell_w()), 0, nx_ - 1); }
  int row(double y) const { return std::clamp(static_cast<int>(y / cell_h()), 0, ny_ - 1); }
  double cell_w() const { return width_ / nx_; }
  double cell_h() const { return height_ / ny_; }
  std::uint32_t cell(double x, double y) const {
    return static_cast<std::uint32_t>(row(y) * nx_ + column(x));
  }
  double half_, width_, height_;  // m
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::uint32_t>> cells_;
  std::vector<std::uint32_t> home_;
};

}  // namespace bpm::detail
