// Cell-linked-list neighbour search, with particles sorted by cell (DualSPHysics style).
//
// Owns the background grid and the cell ranges. With cells of side support / reach, the
// neighbours of a particle lie in the (2 reach + 1)^2 cells around it; the solver uses
// reach 2 (cells of side h), which tests 30 % fewer candidates than cells of side 2h. `sort()` computes
// each particle's cell, counting-sorts them and reorders every particle field, so that the
// particles of a cell, and of a row of three neighbouring cells, are contiguous in memory.
// A brute-force search is kept for tests.
#pragma once

#include "particles.h"

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace sph {

// Raised when a particle leaves the grid: the run has diverged.
struct ParticleEscaped : std::runtime_error {
  size_t index;
  explicit ParticleEscaped(size_t i, const std::string& what) : std::runtime_error(what), index(i) {}
};

class CellList {
public:
  // Grid covering [xmin, xmax] x [ymin, ymax] with square cells of side `cell`; neighbours
  // within reach * cell are found.
  CellList(double xmin, double xmax, double ymin, double ymax, double cell, int reach = 1);

  // Sorts the particles by cell (reordering all their fields) and builds the cell ranges.
  // Throws ParticleEscaped if a particle lies outside the grid or is not finite.
  void sort(Particles& p);

  int cell_x(double x) const { return static_cast<int>((x - xmin_) * inv_cell_); }
  int cell_y(double y) const { return static_cast<int>((y - ymin_) * inv_cell_); }
  int nx() const { return nx_; }
  double xmin() const { return xmin_; }
  double ymin() const { return ymin_; }
  double xmax() const { return xmin_ + nx_ * cell_; }
  double ymax() const { return ymin_ + ny_ * cell_; }
  int ny() const { return ny_; }

  // Calls f(j) for every particle j in the cells within `reach` of (px, py)'s cell; j may be
  // i itself. The cells of one row are contiguous in memory: one range per row.
  template <typename F>
  void for_each_candidate(double px, double py, F&& f) const {
    const int cx = cell_x(px), cy = cell_y(py);
    const int x_lo = cx > reach_ ? cx - reach_ : 0, x_hi = cx + reach_ < nx_ ? cx + reach_ : nx_ - 1;
    const int y_lo = cy > reach_ ? cy - reach_ : 0, y_hi = cy + reach_ < ny_ ? cy + reach_ : ny_ - 1;
    for (int yy = y_lo; yy <= y_hi; ++yy) {
      const uint32_t begin = start_[yy * nx_ + x_lo], end = start_[yy * nx_ + x_hi + 1];
      for (uint32_t j = begin; j < end; ++j) f(j);
    }
  }

  // Number of particles per cell range start (size nx*ny + 1).
  const std::vector<uint32_t>& starts() const { return start_; }

private:
  double xmin_, ymin_, cell_, inv_cell_;
  int nx_, ny_, reach_;
  std::vector<uint32_t> start_;
  std::vector<uint32_t> cell_of_, order_, count_;
  void compute_cells(const Particles& p);
};

// Stable counting sort of the indices 0..n-1 by key[i] < nkeys: start (size nkeys + 1) gets the
// first position of each key, order the indices in key order; count is scratch.
void counting_sort(const std::vector<uint32_t>& key, size_t nkeys, std::vector<uint32_t>& start,
                   std::vector<uint32_t>& order, std::vector<uint32_t>& count);

// All j != i with |x_i - x_j| < radius, by testing every pair: the reference for tests.
std::vector<std::vector<uint32_t>> brute_force_neighbours(const Particles& p, double radius);

}  // namespace sph
