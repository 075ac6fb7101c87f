#include "cell_list.h"

#include <cmath>
#include <sstream>

namespace sph {

CellList::CellList(double xmin, double xmax, double ymin, double ymax, double cell, int reach)
    : xmin_(xmin), ymin_(ymin), cell_(cell), inv_cell_(1.0 / cell), reach_(reach) {
  nx_ = std::max(1, static_cast<int>(std::ceil((xmax - xmin) / cell)));
  ny_ = std::max(1, static_cast<int>(std::ceil((ymax - ymin) / cell)));
  start_.assign(static_cast<size_t>(nx_) * ny_ + 1, 0);
}

void CellList::compute_cells(const Particles& p) {
  const size_t n = p.size();
  cell_of_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const double px = p.x[i], py = p.y[i];
    const double fx = (px - xmin_) * inv_cell_, fy = (py - ymin_) * inv_cell_;
    // Written so that NaN fails the test too.
    if (!(fx >= 0.0 && fx < nx_ && fy >= 0.0 && fy < ny_)) {
      std::ostringstream msg;
      msg << "particle " << p.id[i] << " left the domain at (" << px << ", " << py << ")";
      throw ParticleEscaped(i, msg.str());
    }
    cell_of_[i] = static_cast<uint32_t>(static_cast<int>(fy) * nx_ + static_cast<int>(fx));
  }
}

void counting_sort(const std::vector<uint32_t>& key, size_t nkeys, std::vector<uint32_t>& start,
                   std::vector<uint32_t>& order, std::vector<uint32_t>& count) {
  const size_t n = key.size();
  count.assign(nkeys + 1, 0);
  for (size_t i = 0; i < n; ++i) ++count[key[i] + 1];
  for (size_t c = 0; c < nkeys; ++c) count[c + 1] += count[c];
  start = count;
  order.resize(n);
  for (size_t i = 0; i < n; ++i) order[count[key[i]]++] = static_cast<uint32_t>(i);
}

void CellList::sort(Particles& p) {
  compute_cells(p);
  counting_sort(cell_of_, static_cast<size_t>(nx_) * ny_, start_, order_, count_);
  p.permute(order_);
}

std::vector<std::vector<uint32_t>> brute_force_neighbours(const Particles& p, double radius) {
  const size_t n = p.size();
  std::vector<std::vector<uint32_t>> nb(n);
  const double r2 = radius * radius;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
      if (dx * dx + dy * dy < r2) nb[i].push_back(static_cast<uint32_t>(j));
    }
  return nb;
}

}  // namespace sph
