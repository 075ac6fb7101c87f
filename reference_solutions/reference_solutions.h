// Exact and closed-form reference solutions, the one home for them in slope-sph.
//
// This module owns the formulas the solvers are verified against, so that the SPH and FEM
// error figures, the unit tests, the benchmarks' initial states and (through `slope-exact`'s
// JSON) the report all use the same ones:
//  - the gravity column: a laterally constrained linear-elastic column of unit weight
//    gamma = rho |g| on a fixed base, free at its top y_top,
//      sigma_yy(Y) = -gamma (y_top - Y),   sigma_xx = K0 sigma_yy,
//      sigma_zz    = nu (sigma_xx + sigma_yy) in plane strain, 0 in plane stress,
//    K0 = nu / (1 - nu) in plane strain and nu in plane stress; Y is the reference (initial)
//    height of the material point (the weight above it does not change as the column settles);
//  - the infinite slope (dry, planar slip surface parallel to the face at vertical depth z):
//      FOS = c / (gamma z cos^2(beta) tan(beta)) + tan(phi) / tan(beta).
// docs/verification.md states where each is used and why it is exact.
#pragma once

#include "scene.h"

namespace slope::exact {

// Lateral stress ratio sigma_xx / sigma_yy of a column that cannot strain sideways.
double k0(double poisson_ratio, PlaneMode plane);

struct Stress {
  double xx = 0.0, yy = 0.0, zz = 0.0, xy = 0.0;  // Pa, tension positive
};

// The gravity column of a scene (its polygon's top and base, material, gravity, plane mode).
struct GravityColumn {
  double unit_weight = 0.0;  // gamma = rho |g|, N/m^3
  double top = 0.0;          // y of the free surface, m
  double base = 0.0;         // y of the fixed base, m
  double poisson_ratio = 0.0;
  PlaneMode plane = PlaneMode::strain;
  double k0 = 0.0;

  explicit GravityColumn(const Scene& scene);
  // Exact stress at reference height y0.
  Stress stress(double y0) const;
  double height() const { return top - base; }
};

// Factor of safety of a dry infinite slope of inclination beta (radians) on a slip plane at
// vertical depth z (m), for cohesion c (Pa), friction angle phi (radians), unit weight gamma.
double infinite_slope_fos(double cohesion, double friction_angle, double unit_weight,
                          double depth, double inclination);

}  // namespace slope::exact
