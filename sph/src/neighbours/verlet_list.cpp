#include "verlet_list.h"

#include "parallel.h"

#include <algorithm>
#include <cmath>

namespace sph {

namespace {
// Rows of the list build handed out dynamically (their cost varies; the build is rare).
constexpr int kBuildChunk = 128;
}  // namespace

VerletList::VerletList(double xmin, double xmax, double ymin, double ymax, double support,
                       double skin)
    : xmin_(xmin), ymin_(ymin), support_(support), skin_(skin),
      inv_cell_(2.0 / (support + skin)) {
  nx_ = std::max(1, static_cast<int>(std::ceil((xmax - xmin) * inv_cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((ymax - ymin) * inv_cell_)));
}

void VerletList::bin(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  bin_of_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const int cx = std::clamp(static_cast<int>((x[i] - xmin_) * inv_cell_), 0, nx_ - 1);
    const int cy = std::clamp(static_cast<int>((y[i] - ymin_) * inv_cell_), 0, ny_ - 1);
    bin_of_[i] = static_cast<uint32_t>(cy * nx_ + cx);
  }
  counting_sort(bin_of_, static_cast<size_t>(nx_) * ny_, bin_start_, binned_, count_);
}

template <typename F>
void VerletList::for_each_bin_row(double px, double py, F&& f) const {
  const int cx = std::clamp(static_cast<int>((px - xmin_) * inv_cell_), 0, nx_ - 1);
  const int cy = std::clamp(static_cast<int>((py - ymin_) * inv_cell_), 0, ny_ - 1);
  const int x_lo = std::max(cx - 2, 0), x_hi = std::min(cx + 2, nx_ - 1);
  const int y_lo = std::max(cy - 2, 0), y_hi = std::min(cy + 2, ny_ - 1);
  for (int yy = y_lo; yy <= y_hi; ++yy) f(bin_start_[yy * nx_ + x_lo], bin_start_[yy * nx_ + x_hi + 1]);
}

void VerletList::build(const Particles& p, const std::vector<double>& x,
                       const std::vector<double>& y, bool all_dummies) {
  const size_t n = p.size();
  bin(x, y);
  const double r2max = radius() * radius();
  row_count_.resize(n);  // every row written by the scan below
  own_count_.resize(n);
  auto fluid_like = [&](uint32_t j) {
    return p.kind[j] == Kind::real ||
           (p.kind[j] == Kind::ghost && p.kind[static_cast<size_t>(p.source[j])] == Kind::real);
  };
  auto mirrored = [&](size_t i, uint32_t j) {
    return j < i && p.kind[i] == Kind::real && p.kind[j] == Kind::real;
  };
  // Pre-cracks: the particles near a centre line, and the test of a pair (from the reference
  // positions, so both rows of a pair give the same answer).
  const bool cuts = !faces_.empty();
  if (cuts) {
    near_crack_.resize(n);
    for (size_t i = 0; i < n; ++i)
      near_crack_[i] = p.kind[i] != Kind::ghost && faces_.near(p.x0[i], p.y0[i]);
  }
  auto cut = [&](size_t i, uint32_t j) {
    return cuts && near_crack_[i] && near_crack_[j] &&
           faces_.separates(p.x0[i], p.y0[i], p.x0[j], p.y0[j]);
  };
  size_t cut_entries = 0;
  // Pass 1, one scan of the candidates: every thread takes a contiguous range of rows and
  // writes them, in order, into its own buffer: each row's own (not mirrored) entries, then
  // its mirrored ones, each in the order of the candidates (zero entries for ghosts and
  // unreachable dummies). The ranges follow each other, so the list is the buffers one after
  // the other, the same for any number of threads. The first thread's buffer is the storage
  // of the previous list and the second's that of the previous partners (both are rewritten
  // below): a rebuild reuses memory that is already mapped. With buffers of their own, above
  // some 1e5 particles (malloc's mmap threshold) every build mapped a list's worth of fresh
  // pages, faulted them in and unmapped them again.
  const int team = parallel(n) ? team_size() : 1;
  std::vector<std::vector<uint32_t>> row_buffers(team);
  row_buffers[0].swap(nbr_);
  row_buffers[0].clear();
  if (team > 1) {
    row_buffers[1].swap(partner_);
    row_buffers[1].clear();
  }
  std::vector<size_t> buffer_end(team + 1, 0);
  int used = team;  // the threads OpenMP gave the scan
#pragma omp parallel num_threads(team) reduction(+ : cut_entries)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    if (t == 0) used = nt;
    const size_t first = n * t / nt, last = n * (t + 1) / nt;
    std::vector<uint32_t>& buf = row_buffers[t];
    std::vector<uint32_t> within, mirrored_part;
    for (size_t i = first; i < last; ++i) {
      row_count_[i] = own_count_[i] = 0;
      if (p.kind[i] == Kind::ghost) continue;
      const double xi = x[i], yi = y[i];
      // (a) The candidates within the radius, in candidate order, kept without a branch (a
      // branch on the distance test is mispredicted about one time in two).
      size_t m = 0;
      for_each_bin_row(xi, yi, [&](uint32_t b, uint32_t e) {
        if (within.size() < m + (e - b)) within.resize(m + (e - b));
        for (uint32_t k = b; k < e; ++k) {
          const uint32_t j = binned_[k];
          const double rx = xi - x[j], ry = yi - y[j];
          within[m] = j;
          m += static_cast<size_t>((rx * rx + ry * ry < r2max) & (j != i));
        }
      });
      // (b) Those into own and mirrored entries, both in candidate order, the pre-cracks' pairs
      // left out.
      const size_t row_begin = buf.size();
      buf.resize(row_begin + m);
      mirrored_part.resize(m);
      uint32_t* own = buf.data() + row_begin;
      size_t n_own = 0, n_mirrored = 0;
      bool reachable = p.kind[i] == Kind::real || all_dummies;
      for (size_t q = 0; q < m; ++q) {
        const uint32_t j = within[q];
        if (cut(i, j)) {
          ++cut_entries;
          continue;
        }
        const bool mirror = mirrored(i, j);
        own[n_own] = j;
        mirrored_part[n_mirrored] = j;
        n_own += !mirror;
        n_mirrored += mirror;
        if (!reachable && fluid_like(j)) reachable = true;
      }
      if (!reachable) {
        buf.resize(row_begin);
        continue;
      }
      buf.resize(row_begin + n_own);
      own_count_[i] = static_cast<uint32_t>(n_own);
      buf.insert(buf.end(), mirrored_part.begin(), mirrored_part.begin() + static_cast<std::ptrdiff_t>(n_mirrored));
      row_count_[i] = static_cast<uint32_t>(buf.size() - row_begin);
    }
    buffer_end[t + 1] = buf.size();
  }
  start_.resize(n + 1);
  start_[0] = 0;
  reachable_dummies_ = unreachable_dummies_ = 0;
  for (size_t i = 0; i < n; ++i) {
    start_[i + 1] = start_[i] + row_count_[i];
    if (p.kind[i] == Kind::dummy) ++(row_count_[i] > 0 ? reachable_dummies_ : unreachable_dummies_);
  }
  for (int t = 0; t < used; ++t) buffer_end[t + 1] += buffer_end[t];
  // Pass 2: the buffers into the list (the first is in place already), and where each row's
  // mirrored part begins.
  nbr_.swap(row_buffers[0]);
  nbr_.resize(start_[n]);
  mirror_.resize(n);
#pragma omp parallel for num_threads(team) schedule(static, 1)
  for (int t = 0; t < used; ++t) {
    if (t > 0) {
      std::vector<uint32_t>& buf = row_buffers[t];
      std::copy(buf.begin(), buf.end(), nbr_.begin() + static_cast<std::ptrdiff_t>(buffer_end[t]));
      if (t > 1) std::vector<uint32_t>().swap(buf);  // freed as soon as copied
    }
    for (size_t i = n * t / used, last = n * (t + 1) / used; i < last; ++i)
      mirror_[i] = start_[i] + own_count_[i];
  }
  if (team > 1) partner_.swap(row_buffers[1]);
  partner_.resize(start_[n]);
  // Pass 3: the partner (j, i) of each mirrored entry, among the own entries of row j (the
  // distance test is symmetric, so it is there).
#pragma omp parallel for schedule(dynamic, kBuildChunk) num_threads(team_size()) if (parallel(n))
  for (size_t i = 0; i < n; ++i) {
    for (uint32_t k = mirror_[i]; k < start_[i + 1]; ++k) {
      const uint32_t j = nbr_[k];
      uint32_t q = start_[j];
      while (nbr_[q] != i) ++q;
      partner_[k] = q;
    }
  }
  cut_entries_ = cut_entries;
  step_work_.assign(n, [&](size_t i) -> uint64_t {
    return p.kind[i] == Kind::real ? kParticleCost + row_count_[i] : 0;
  });
  dummy_work_.assign(n, [&](size_t i) -> uint64_t {
    return p.kind[i] == Kind::dummy ? row_count_[i] : 0;
  });
  ++builds_;
}

bool VerletList::needs_rebuild(const Particles& p) const {
  const size_t n = p.size();
  const double limit2 = 0.25 * skin_ * skin_;
  int far = 0;
#pragma omp parallel reduction(max : far) num_threads(team_size()) if (parallel(n))
  {
    const auto [first, last] = step_work_.block(omp_get_thread_num(), omp_get_num_threads(), n);
    for (size_t i = first; i < last; ++i) {
      if (p.kind[i] != Kind::real) continue;
      const double dx = p.x[i] - p.xr[i], dy = p.y[i] - p.yr[i];
      // Written so that NaN asks for a rebuild too (whose cell sort then reports it).
      if (!(dx * dx + dy * dy <= limit2)) far = 1;
    }
  }
  return far != 0;
}

size_t VerletList::bytes() const {
  return 4 * (start_.capacity() + nbr_.capacity() + mirror_.capacity() + partner_.capacity() + bin_start_.capacity() + binned_.capacity() +
              bin_of_.capacity() + count_.capacity() + row_count_.capacity() +
              own_count_.capacity()) + near_crack_.capacity();
}

VerletList list_within_support(const Particles& p, const CellList& cells, double support) {
  VerletList list(cells.xmin(), cells.xmax(), cells.ymin(), cells.ymax(), support, 0.0);
  list.build(p, p.x, p.y, true);
  return list;
}

}  // namespace sph
