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

// Adds the real particles; returns how many.
size_t generate_real_particles(const slope::Scene& scene, double dx, Particles& p);
// Adds kDummyLayers layers of dummy particles behind every fixed wall (and its run-out
// extensions), each carrying its wall's outward normal; returns how many.
size_t generate_dummy_particles(const slope::Scene& scene, double dx, Particles& p);

}  // namespace sph
