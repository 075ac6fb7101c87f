#include "reference_solutions.h"

#include <cmath>

namespace slope::exact {

double k0(double poisson_ratio, PlaneMode plane) {
  return plane == PlaneMode::strain ? poisson_ratio / (1.0 - poisson_ratio) : poisson_ratio;
}

GravityColumn::GravityColumn(const Scene& scene)
    : unit_weight(scene.material.density * std::hypot(scene.gravity[0], scene.gravity[1])),
      poisson_ratio(scene.material.poisson_ratio),
      plane(scene.plane),
      k0(exact::k0(scene.material.poisson_ratio, scene.plane)) {
  const BoundingBox box = bounding_box(scene.polygon);
  top = box.ymax;
  base = box.ymin;
}

Stress GravityColumn::stress(double y0) const {
  Stress s;
  s.yy = -unit_weight * (top - y0);
  s.xx = k0 * s.yy;
  s.zz = plane == PlaneMode::strain ? poisson_ratio * (s.xx + s.yy) : 0.0;
  return s;
}

double infinite_slope_fos(double cohesion, double friction_angle, double unit_weight,
                          double depth, double inclination) {
  const double cb = std::cos(inclination), tb = std::tan(inclination);
  return cohesion / (unit_weight * depth * cb * cb * tb) + std::tan(friction_angle) / tb;
}

}  // namespace slope::exact
