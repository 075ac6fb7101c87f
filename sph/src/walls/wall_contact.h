// Wall contact: the kinematic guarantee that no real particle passes through a wall.
//
// Owns the contact lines of the scene's walls (fixed and free-slip, each with its run-out
// `extend`) and the contact rule applied after the drift of every step. The walls' dummy
// stress and ghosts (boundary.h) are what holds the material in the ordinary case: a particle
// next to a wall sits at dx / 2 from it, where the lattice put it. When they do not (a fast
// thin flow arriving on a run-out whose dummies carry no stress yet, a particle of a
// cohesionless material whose neighbours exert next to no pressure), the contact does:
//   d_i = (x_i - a) . n                 distance of particle i from the wall line, n its
//                                       inward unit normal, a its first end
//   s_i = (x_i - a) . t                 position along it, t the unit tangent
// For every wall with s_i in [-extend_a, L + extend_b] and -depth < d_i < d_c:
//   x_i += (d_c - d_i) n                the particle is put back at the contact distance,
//   v_i -= min(v_i . n, 0) n            and its velocity into the wall removed
// (a perfectly inelastic normal contact; the tangential velocity is the material's, whose
// friction at a no-slip wall comes from the dummies' stress). d_c = kContactDistance dx.
// depth = (dummy_layers + 1) dx: a particle deeper than the dummy layers has already left the
// material and is not pulled back (it is reported as having left the domain).
// The contact distance lies well inside the first lattice row (dx / 2) so that it never acts
// on material at rest (the gravity column, a settled slope: no contact, bit for bit the step
// without it); each contact is counted and its depth d_c - d_i kept, so a run reports how
// often the wall's stress alone did not hold a particle (summary.json "wall_contact").
#pragma once

#include "particles.h"
#include "scene.h"

#include <cstddef>
#include <vector>

namespace sph {

struct ContactLine {
  double ax, ay;  // first end of the wall
  double tx, ty;  // unit tangent a -> b
  double nx, ny;  // unit normal into the material
  double s_min, s_max;  // extent along t: [-extend_a, L + extend_b]
};


class WallContact {
public:
  // Fraction of dx at which a particle is held off a wall line.
  static constexpr double kContactDistance = 0.25;

  WallContact(const slope::Scene& scene, double dx, int dummy_layers);

  bool empty() const { return lines_.empty(); }
  double contact_distance() const { return d_c_; }
  const std::vector<ContactLine>& lines() const { return lines_; }

  // Applies the rule to real particle i (the solver calls it in its integration loop, after
  // the drift). Returns the number of contacts (0 unless a line held it) and raises
  // `max_depth` (m) to the deepest of them.
  int apply(Particles& p, size_t i, double& max_depth) const {
    int n = 0;
    for (const ContactLine& l : lines_) {
      const double rx = p.x[i] - l.ax, ry = p.y[i] - l.ay;
      const double d = rx * l.nx + ry * l.ny;
      if (!(d < d_c_) || !(d > -depth_)) continue;
      const double s = rx * l.tx + ry * l.ty;
      if (s < l.s_min || s > l.s_max) continue;
      const double push = d_c_ - d;
      p.x[i] += push * l.nx;
      p.y[i] += push * l.ny;
      const double vn = p.vx[i] * l.nx + p.vy[i] * l.ny;
      if (vn < 0.0) {
        p.vx[i] -= vn * l.nx;
        p.vy[i] -= vn * l.ny;
      }
      if (push > max_depth) max_depth = push;
      ++n;
    }
    return n;
  }

private:
  std::vector<ContactLine> lines_;
  double d_c_, depth_;
};

}  // namespace sph
