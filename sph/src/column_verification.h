// Error figures of the gravity column against its exact solution (paper section 3.2).
//
// Exact self-weight stress of a laterally constrained column of height H on a fixed base:
//   sigma_yy = -rho g (H - Y),   sigma_xx = K0 sigma_yy,
// K0 = nu / (1 - nu) in plane strain and nu in plane stress, Y the reference (initial) height
// of the particle: the weight above a material point does not change as the column settles.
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

}  // namespace sph
