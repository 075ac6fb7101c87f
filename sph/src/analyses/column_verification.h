// Error figures of the SPH gravity column against its exact solution (paper section 3.2).
//
// The exact self-weight stress, sigma_yy = -rho g (H - Y), sigma_xx = K0 sigma_yy, comes from
// the one home of exact solutions (reference_solutions/reference_solutions.h); Y is the
// particle's reference (initial) height.
#pragma once

#include "particles.h"
#include "scene.h"

namespace sph {

struct ColumnErrors {
  double sigma_yy_rel_l2 = 0.0;          // ||s_yy - exact|| / ||exact|| over real particles
  double sigma_xx_rel_l2 = 0.0;          // against K0 * exact
  double bottom_rows_max_rel_dev = 0.0;  // max |s_yy - exact| / |exact|, 3 rows next to the base
  double bottom_rows_cv = 0.0;           // largest coefficient of variation of s_yy along a row
  double k0 = 0.0;
  size_t particles = 0;
};

ColumnErrors gravity_column_errors(const Particles& p, const slope::Scene& scene, double dx);

// Sets the exact column stress (the K0 geostatic state) on the real particles, at their
// reference heights: a loaded start for tests and benchmarks. Dummies and ghosts get theirs in
// the next step.
void set_exact_column_stress(Particles& p, const slope::Scene& scene);

}  // namespace sph
