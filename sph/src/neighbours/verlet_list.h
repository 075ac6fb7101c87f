// Verlet neighbour lists: the neighbours of each particle within the kernel support plus a
// skin, kept over many steps and rebuilt only when a particle has moved too far.
//
// Owns the lists and the rebuild rule. Built from reference positions x^b (the solver passes
// Particles::xr, yr, the positions at the last rebuild, which travel with the state, so that a
// restored state rebuilds the very same list):
//   j in list(i)  <=>  j != i  and  |x^b_i - x^b_j| < radius = support + skin.
// The list holds every pair within the support as long as
//   max_i |x_i - x^b_i| <= skin / 2,
// since two particles then approach each other by at most the skin. Entries beyond the support
// stay in the list; the pair passes give them a zero kernel gradient (pair_gradients.h).
//
// Rows (compressed: the neighbours of i are neighbours()[begin(i) .. end(i))):
//  - real particles: neighbours of every kind;
//  - dummy particles: only when a real particle, or a ghost of one, lies within the radius
//    ("reachable"). No real particle comes within the support of an unreachable dummy while
//    the list is valid, so its interpolated stress is zero and its correction matrix is never
//    read (nor its ghost's: mirroring does not bring a point closer to the material): its row
//    is left empty, which skips both (boundary.h, interactions.h);
//  - ghosts: no row (they only appear as neighbours).
// Pre-cracks (set_crack_faces, crack_faces.h): a pair that a pre-crack separates in the
// reference configuration is left out of both rows, as if it were beyond the radius.
// Mirrored entries: where i and j are both real, the pair appears in both rows, and
// grad_j W_ji = -grad_i W_ij bit for bit (x_j - x_i = -(x_i - x_j) exactly in floating point, and
// so is everything after it). A row therefore lists first its own entries (candidate order),
// then, from mirror_begin(i), the real j < i whose gradient is copied, negated, from the
// partner entry (j, i) in row j (pair_gradients.h): each such pair is evaluated once.
// The candidates are binned in cells of side radius / 2 and searched two cells out, in a
// stable counting sort, so a row depends only on the positions and the particle order, not on
// the number of threads.
// Work partitions (parallel.h), set at every build, by which the step's loops split the
// particles between threads:
//  - step_work(): every loop of the step but one (the pair passes, the stress update, the
//    time integration, the ghosts' refresh), weight kParticleCost + the row's length of a
//    real particle (its per-particle work, as many pair entries' worth), 0 for the others:
//    one partition, so that each particle stays on one core through the step (separate
//    blocks balanced for the per-particle loops moved the particles between the two split
//    points from core to core twice a step);
//  - dummy_work(): the dummies' stress interpolation, weight the row's length of a dummy;
// their shares follow the threads' measured speed (rebalance_work), which the weights alone
// do not predict (pairs with dummies and ghosts, plastic particles cost more), loop by loop
// (parallel.h): the split points of the loops differ only by what evens out each loop's
// times, not by a different weighting.
#pragma once

#include "cell_list.h"
#include "crack_faces.h"
#include "parallel.h"
#include "particles.h"

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace sph {

class VerletList {
public:
  // Covers [xmin, xmax] x [ymin, ymax] (positions outside are clamped into the edge cells).
  VerletList(double xmin, double xmax, double ymin, double ymax, double support, double skin);

  double support() const { return support_; }
  double skin() const { return skin_; }
  double radius() const { return support_ + skin_; }

  // Builds the rows from positions (x, y) (one per particle of p). all_dummies: give every
  // dummy a row, reachable or not (tests, and the measurement of what the skip saves).
  void build(const Particles& p, const std::vector<double>& x, const std::vector<double>& y,
             bool all_dummies = false);

  // The pre-cracks whose faces do not interact (empty: none); takes effect at the next build.
  void set_crack_faces(CrackFaces faces) { faces_ = std::move(faces); }
  // Pairs (entries, both rows counted) left out at the last build because a pre-crack
  // separates them.
  size_t cut_entries() const { return cut_entries_; }

  // True when a real particle has moved more than skin / 2 from (xr, yr) or is not finite.
  bool needs_rebuild(const Particles& p) const;

  uint32_t begin(size_t i) const { return start_[i]; }
  uint32_t end(size_t i) const { return start_[i + 1]; }
  // First mirrored entry of row i (begin(i) <= mirror_begin(i) <= end(i)).
  uint32_t mirror_begin(size_t i) const { return mirror_[i]; }
  // For a mirrored entry k = (i, j): the entry (j, i) in row j.
  const uint32_t* partners() const { return partner_.data(); }
  const uint32_t* neighbours() const { return nbr_.data(); }
  size_t entries() const { return nbr_.size(); }
  size_t rows() const { return start_.empty() ? 0 : start_.size() - 1; }
  size_t builds() const { return builds_; }
  size_t reachable_dummies() const { return reachable_dummies_; }
  size_t unreachable_dummies() const { return unreachable_dummies_; }
  size_t bytes() const;

  // Per-particle work of a pass over a real particle, in pair entries.
  static constexpr std::uint64_t kParticleCost = 4;
  const WorkPartition& step_work() const { return step_work_; }
  const WorkPartition& dummy_work() const { return dummy_work_; }
  // Corrects the two partitions' shares by the threads' times in the loops since the last
  // call (WorkPartition::rebalance); the solver calls it once per step.
  void rebalance_work() {
    step_work_.rebalance();
    dummy_work_.rebalance();
  }

private:
  double xmin_, ymin_, support_, skin_, inv_cell_;
  int nx_, ny_;
  std::vector<uint32_t> start_, nbr_, mirror_, partner_;
  std::vector<uint32_t> bin_start_, binned_, bin_of_, count_;
  std::vector<uint32_t> row_count_, own_count_;
  size_t builds_ = 0, reachable_dummies_ = 0, unreachable_dummies_ = 0, cut_entries_ = 0;
  CrackFaces faces_;
  std::vector<uint8_t> near_crack_;  // by particle: X within the radius of a centre line
  WorkPartition step_work_, dummy_work_;
  void bin(const std::vector<double>& x, const std::vector<double>& y);
  // Visits the candidates of a point, the particles in the 5 x 5 cells around it, as the
  // ranges of binned_ they make, one per row of cells: f(begin, end).
  template <typename F>
  void for_each_bin_row(double px, double py, F&& f) const;
};

// A list without skin over the current positions, every dummy with a row, on the domain of
// `cells` (the pair passes of tests and benchmarks that search with a cell list).
VerletList list_within_support(const Particles& p, const CellList& cells, double support);

}  // namespace sph
