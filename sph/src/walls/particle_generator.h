// Initial particle layout: real particles on a square lattice inside the scene's material, and
// the layers of dummy particles behind its fixed walls.
//
// Lattice points sit at cell centres, (xmin + (i + 1/2) dx, ymin + (j + 1/2) dx), so that a
// 4.0 m x 2.0 m block at dx = 0.04 m holds the paper's 100 x 50 = 5000 particles and every
// particle carries the mass rho dx^2 of its own lattice cell.
#pragma once

#include "particles.h"
#include "scene.h"

namespace sph {

constexpr int kDummyLayers = 3;  // section 3.1: three layers of dummy particles on fixed walls

// The layers of dummy particles behind a fixed wall: the paper's three, or ceil(2 h / dx) where
// the kernel's support 2h is deeper than three layers (h / dx > 1.5), so that the band of
// dummies is at least as deep as the support.
int dummy_layers(double h_over_dx);

// The lattice's cover of the domain's bounding box L_x x L_y: n_x dx x n_y dx with
// n = round(L / dx). Where dx does not divide L the material the particles carry differs from
// the scene's (the 2 m slope at dx 0.0566 m is 1.981 m high, at 0.0283 m 2.009 m), which
// changes a factor of safety by more than the step from one resolution to the next: a
// resolution study needs spacings that divide the box (docs/verification.md).
struct LatticeCover {
  double length_x, length_y;  // the box, m
  int n_x, n_y;               // lattice columns and rows, round(L / dx)
  double cover_x, cover_y;    // n dx, m
  bool fits() const;          // both within 1e-9 of the box
};
LatticeCover lattice_cover(const slope::Scene& scene, double dx);

// Adds the real particles; returns how many.
size_t generate_real_particles(const slope::Scene& scene, double dx, Particles& p);
// Adds dummy_layers(h / dx) layers of dummy particles behind every fixed wall (and its run-out
// extensions), each carrying its wall's outward normal; returns how many.
size_t generate_dummy_particles(const slope::Scene& scene, double dx, Particles& p);

}  // namespace sph
