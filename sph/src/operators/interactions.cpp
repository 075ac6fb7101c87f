#include "interactions.h"

#include <algorithm>

namespace sph {

void StressOverRho2::compute(const Particles& p, double eps, bool corrected,
                             const WorkPartition& part) {
  const size_t n = p.size();
  xx.resize(n);
  yy.resize(n);
  xy.resize(n);
  compressed.resize(n);
  if (eps > 0) {
    rxx.resize(n);
    ryy.resize(n);
    rxy.resize(n);
  } else {
    rxx.clear();
    ryy.clear();
    rxy.clear();
  }
  for (auto* v : {&sxx, &sxy, &syx, &syy}) {
    if (corrected)
      v->resize(n);
    else
      v->clear();
  }
  for_each_block(part, n, [&](size_t first, size_t last) {
    for (size_t i = first; i < last; ++i) {
      const double inv = 1.0 / (p.rho[i] * p.rho[i]);
      xx[i] = p.sxx[i] * inv;
      yy[i] = p.syy[i] * inv;
      xy[i] = p.sxy[i] * inv;
      compressed[i] = in_compression(p.sxx[i], p.syy[i]);
      if (corrected) {
        // S = (sigma / rho^2) C with sigma / rho^2 = [[xx, xy], [xy, yy]].
        sxx[i] = xx[i] * p.cxx[i] + xy[i] * p.cyx[i];
        sxy[i] = xx[i] * p.cxy[i] + xy[i] * p.cyy[i];
        syx[i] = xy[i] * p.cxx[i] + yy[i] * p.cyx[i];
        syy[i] = xy[i] * p.cxy[i] + yy[i] * p.cyy[i];
      }
      if (eps > 0) {
        // Gray et al. (2001): in the principal frame R' = -eps sigma' / rho^2 where sigma' > 0.
        const double c = 0.5 * (p.sxx[i] + p.syy[i]);
        const double d = 0.5 * (p.sxx[i] - p.syy[i]);
        const double rad = std::sqrt(d * d + p.sxy[i] * p.sxy[i]);
        const double s1 = c + rad, s2 = c - rad;
        const double theta = 0.5 * std::atan2(2.0 * p.sxy[i], p.sxx[i] - p.syy[i]);
        const double r1 = s1 > 0 ? -eps * s1 * inv : 0.0;
        const double r2 = s2 > 0 ? -eps * s2 * inv : 0.0;
        const double cs = std::cos(theta), sn = std::sin(theta);
        rxx[i] = r1 * cs * cs + r2 * sn * sn;
        ryy[i] = r1 * sn * sn + r2 * cs * cs;
        rxy[i] = (r1 - r2) * cs * sn;
      }
    }
  });
}

}  // namespace sph
