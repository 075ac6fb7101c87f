// Wall boundary conditions of section 3.1.
//
// DummyWallBoundary owns the state of the fixed-wall dummy particles. Their velocity is zero.
// Their stress is either
//  - treated (the paper's kernel interpolation, with the weight correction of Adami et al. 2012):
//      sigma_d = sum_f W_df [sigma_f + rho_f (g . (x_f - x_d)) n n] / sum_f W_df
//      rho_d   = sum_f W_df rho_f / sum_f W_df
//    over the real particles f near dummy d, n the wall's outward normal; the correction adds
//    the weight of the material between f and d to the normal stress on the wall. Where the
//    solver carries a body force b(X) besides gravity (SphSolver::set_body_force), g is the
//    local load g + b(X_f) of particle f (a ghost's mirrored from its source's). The density
//    follows the material's compression as the stress does (Adami et al. derive the wall
//    density from the extrapolated pressure for the same reason): with the rest density the
//    dummy's sigma_d / rho_d^2 term is weighted as if the material at the wall were
//    uncompressed, which leaves a row oscillation of the stress near the wall (docs/sph_method.md,
//    Boundary density). A dummy with no real neighbour keeps its density;
//  - untreated: zero, the wall acting only through a Lennard-Jones repulsion (Monaghan 1994)
//      a_i += D [(r0/r)^12 - (r0/r)^4] (x_i - x_d) / r^2,  r < r0 = dx,  D = |g| H,
//    which gives the layered stress oscillation of the paper's Fig. 4B.
//
// Only the dummies with a row in the Verlet list (verlet_list.h: reachable by a real particle
// or its ghost) are interpolated; the others have an empty row and get zero stress, as the
// interpolation would give them (no real particle within their support).
//
// FreeSlipGhosts owns the ghost particles of free-slip (roller) walls: each real or dummy
// particle within k h of such a wall is mirrored across it. The ghost keeps the tangential
// velocity and reverses the normal one (eq. 18a, corrected), and carries the mirrored stress
// M sigma M, M = I - 2 n n: normal stresses kept, shear stress flipped (eq. 18b).
// With Verlet lists the ghosts are generated at a rebuild for a band widened by the skin (a
// particle moves less than half the skin before the next rebuild) and refreshed every step:
// position mirrored from the source, state copied. A ghost whose source lies outside the band
// of k h (and of the wall's ends) at the step weighs nothing (mass zero, not fluid-like), so
// the pair sums see exactly the ghosts that a generation at this step would make.
#pragma once

#include "cell_list.h"
#include "parallel.h"
#include "particles.h"
#include "scene.h"
#include "verlet_list.h"

#include <cmath>
#include <vector>

namespace sph {

class DummyWallBoundary {
public:
  DummyWallBoundary(slope::BoundaryTreatment treatment, const slope::Vec2& gravity, double dx,
                    double height);

  bool treated() const { return treatment_ == slope::BoundaryTreatment::treated; }
  // Repulsion of the untreated wall: strength D (m^2/s^2) and range r0 (m).
  double repulsion_strength() const { return repulsion_D_; }
  double repulsion_range() const { return r0_; }

  // Sets the stress of every dummy particle (velocity stays zero) from the real particles
  // (and their ghosts) in its row of `list`.
  // `body_x`, `body_y`: the body force b(X) besides gravity, indexed by particle id, or null.
  template <typename Kernel>
  void update_stress(Particles& p, const VerletList& list, const Kernel& kernel,
                     const double* body_x = nullptr, const double* body_y = nullptr) const {
    if (body_x)
      update_stress_with<true>(p, list, kernel, body_x, body_y);
    else
      update_stress_with<false>(p, list, kernel, nullptr, nullptr);
  }
  // The same with the neighbours of a cell list (tests).
  template <typename Kernel>
  void update_stress(Particles& p, const CellList& cells, const Kernel& kernel) const {
    update_stress(p, list_within_support(p, cells, kernel.support()), kernel);
  }

private:
  template <bool BodyForce, typename Kernel>
  void update_stress_with(Particles& p, const VerletList& list, const Kernel& kernel,
                          const double* body_x, const double* body_y) const;

  slope::BoundaryTreatment treatment_;
  double gx_, gy_, r0_, repulsion_D_;
};

struct MirrorLine {
  double ax, ay;  // a point on the wall
  double nx, ny;  // unit normal pointing into the material
  double tx, ty;  // unit tangent
  double length;
};

class FreeSlipGhosts {
public:
  // `range`: mirror particles within this distance of a wall (k h); `margin`: how far beyond
  // a wall's ends (along it) particles are still mirrored, to cover corners.
  FreeSlipGhosts(const slope::Scene& scene, double range, double margin);

  bool empty() const { return lines_.empty(); }
  // Removes the previous ghosts and appends a mirror of every real or dummy particle within
  // range of a free-slip wall, the range and the ends widened by `skin` (Verlet lists).
  void generate(Particles& p, double skin = 0.0) const;
  // Mirrors the position and copies the mirrored state (velocity, stress, density, plastic
  // state, kernel-gradient correction) from the sources; a ghost whose source is outside the
  // unwidened band gets mass zero.
  void refresh(Particles& p) const { refresh(p, WorkPartition{}); }
  // The same over the blocks of `part` (the step's: VerletList::step_work()).
  void refresh(Particles& p, const WorkPartition& part) const;

private:
  std::vector<MirrorLine> lines_;
  std::vector<int16_t> wall_index_;
  double range_, margin_;
};

// ---- implementation of the template ----

template <bool BodyForce, typename Kernel>
void DummyWallBoundary::update_stress_with(Particles& p, const VerletList& list,
                                           const Kernel& kernel, const double* body_x,
                                           const double* body_y) const {
  const size_t n = p.size();
  const double support2 = kernel.support() * kernel.support();
  const uint32_t* nb = list.neighbours();
  for_each_block(list.dummy_work(), n, [&](size_t first, size_t last) {
    for (size_t d = first; d < last; ++d) {
      if (p.kind[d] != Kind::dummy) continue;
      double sxx = 0, syy = 0, sxy = 0, szz = 0, rho = 0, wsum = 0;
      if (treated()) {
        const double xd = p.x[d], yd = p.y[d], nnx = p.nx[d], nny = p.ny[d];
        for (uint32_t k = list.begin(d); k < list.end(d); ++k) {
          const uint32_t f = nb[k];
          const bool fluid_like = p.kind[f] == Kind::real ||
                                  (p.kind[f] == Kind::ghost && p.kind[p.source[f]] == Kind::real &&
                                   p.mass[f] > 0.0);
          if (!fluid_like) continue;
          const double rx = p.x[f] - xd, ry = p.y[f] - yd;
          const double r2 = rx * rx + ry * ry;
          if (r2 >= support2) continue;
          const double w = kernel.W(std::sqrt(r2));
          double gfx = gx_, gfy = gy_;  // the load of f
          if constexpr (BodyForce) {
            double bx = body_x[p.id[f]], by = body_y[p.id[f]];
            if (p.kind[f] == Kind::ghost) {
              // Mirrored: b - 2 (b . m) m, m the unit normal of the mirror line, along source - ghost.
              const size_t s = static_cast<size_t>(p.source[f]);
              const double mx = p.x[s] - p.x[f], my = p.y[s] - p.y[f];
              const double m2 = mx * mx + my * my;
              const double bm = m2 > 0.0 ? (bx * mx + by * my) / m2 : 0.0;
              bx -= 2.0 * bm * mx;
              by -= 2.0 * bm * my;
            }
            gfx += bx;
            gfy += by;
          }
          const double weight = p.rho[f] * (gfx * rx + gfy * ry);  // rho_f g . (x_f - x_d)
          sxx += w * (p.sxx[f] + weight * nnx * nnx);
          syy += w * (p.syy[f] + weight * nny * nny);
          sxy += w * (p.sxy[f] + weight * nnx * nny);
          szz += w * p.szz[f];
          rho += w * p.rho[f];
          wsum += w;
        }
      }
      if (wsum > 0) {
        const double inv = 1.0 / wsum;
        p.sxx[d] = sxx * inv;
        p.syy[d] = syy * inv;
        p.sxy[d] = sxy * inv;
        p.szz[d] = szz * inv;
        p.rho[d] = rho * inv;
      } else {
        p.sxx[d] = p.syy[d] = p.sxy[d] = p.szz[d] = 0.0;
      }
      p.vx[d] = p.vy[d] = 0.0;
    }
  });
}

}  // namespace sph
