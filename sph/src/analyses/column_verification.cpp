#include "column_verification.h"

#include "reference_solutions.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace sph {

ColumnErrors gravity_column_errors(const Particles& p, const slope::Scene& scene, double dx) {
  const slope::exact::GravityColumn column(scene);
  const double base = column.base;
  ColumnErrors e;
  e.k0 = column.k0;

  double num_yy = 0, num_xx = 0, den_yy = 0, den_xx = 0;
  std::array<double, 3> sum{}, sum2{};
  std::array<size_t, 3> cnt{};
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::real) continue;
    const slope::exact::Stress exact_stress = column.stress(p.y0[i]);
    const double exact = exact_stress.yy;
    const double dyy = p.syy[i] - exact, dxx = p.sxx[i] - exact_stress.xx;
    num_yy += dyy * dyy;
    den_yy += exact * exact;
    num_xx += dxx * dxx;
    den_xx += e.k0 * e.k0 * exact * exact;
    ++e.particles;
    const int row = static_cast<int>(std::floor((p.y0[i] - base) / dx));
    if (row >= 0 && row < 3) {
      e.bottom_rows_max_rel_dev = std::max(e.bottom_rows_max_rel_dev, std::abs(dyy / exact));
      sum[row] += p.syy[i];
      sum2[row] += p.syy[i] * p.syy[i];
      ++cnt[row];
    }
  }
  e.sigma_yy_rel_l2 = std::sqrt(num_yy / den_yy);
  e.sigma_xx_rel_l2 = den_xx > 0 ? std::sqrt(num_xx / den_xx) : 0.0;
  for (int r = 0; r < 3; ++r) {
    if (cnt[r] < 2) continue;
    const double mean = sum[r] / cnt[r];
    const double var = std::max(0.0, sum2[r] / cnt[r] - mean * mean);
    e.bottom_rows_cv = std::max(e.bottom_rows_cv, std::sqrt(var) / std::abs(mean));
  }
  return e;
}

void set_exact_column_stress(Particles& p, const slope::Scene& scene) {
  const slope::exact::GravityColumn column(scene);
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::real) continue;
    const slope::exact::Stress e = column.stress(p.y0[i]);
    p.sxx[i] = e.xx;
    p.syy[i] = e.yy;
    p.szz[i] = e.zz;
    p.sxy[i] = e.xy;
  }
}

}  // namespace sph
