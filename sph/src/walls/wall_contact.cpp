#include "wall_contact.h"

#include <cmath>

namespace sph {

WallContact::WallContact(const slope::Scene& scene, double dx, int dummy_layers)
    : d_c_(kContactDistance * dx), depth_((dummy_layers + 1) * dx) {
  for (const slope::Wall& wall : scene.walls) {
    ContactLine l;
    l.ax = wall.a[0];
    l.ay = wall.a[1];
    const double ex = wall.b[0] - wall.a[0], ey = wall.b[1] - wall.a[1];
    const double len = std::hypot(ex, ey);
    l.tx = ex / len;
    l.ty = ey / len;
    l.nx = -l.ty;  // inward: the material lies on the left of a -> b (particle_generator.cpp)
    l.ny = l.tx;
    l.s_min = -wall.extend_a;
    l.s_max = len + wall.extend_b;
    lines_.push_back(l);
  }
}

}  // namespace sph
