// Initial particle layout (particle_generator.h): real particles on the lattice of cell centres
// inside the material, pre-cracks cut out as open slots, every particle of mass rho dx^2, and
// dummy_layers(h / dx) layers of dummy particles behind each fixed wall (three at the default
// h / dx), corners filled once, run-out
// extensions included. Expected counts and positions are worked out by hand in the comments.
#include "particle_generator.h"
#include "scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

std::string scenes(const std::string& f) { return std::string(SLOPE_SCENES) + "/" + f; }

// Lattice index of a coordinate that should be (k + 1/2) dx: k, or a huge value if it is not
// within 1e-9 dx of such a point.
long lattice_index(double v, double dx) {
  const double k = v / dx - 0.5;
  const double r = std::round(k);
  return std::abs(k - r) < 1e-9 ? static_cast<long>(r) : 1L << 40;
}

// A scene built by hand (no file): only what the generator reads.
slope::Scene hand_scene(std::vector<slope::Vec2> polygon, double density) {
  slope::Scene s;
  s.polygon = std::move(polygon);
  s.material.density = density;
  return s;
}

slope::Wall fixed_wall(slope::Vec2 a, slope::Vec2 b, double extend_a = 0, double extend_b = 0) {
  slope::Wall w;
  w.type = slope::WallType::fixed;
  w.a = a;
  w.b = b;
  w.extend_a = extend_a;
  w.extend_b = extend_b;
  return w;
}

}  // namespace

// The gravity column, 4.0 m x 2.0 m at dx = 0.04 m: 100 x 50 = 5000 particles, one at the centre
// of every lattice cell, each of mass rho dx^2 = 1850 * 0.0016 = 2.96 kg/m, at rest and
// stress-free, ids 0..4999.
TEST(ParticleGenerator, GravityColumnIsTheFullLatticeOfCellCentres) {
  const slope::Scene scene = slope::read_scene(scenes("gravity_column.toml"));
  const double dx = scene.sph.dx;
  sph::Particles p;
  const size_t n = sph::generate_real_particles(scene, dx, p);
  std::printf("gravity column at dx = %g: %zu real particles (expected 100 x 50 = 5000)\n", dx, n);
  ASSERT_EQ(n, 5000u);
  ASSERT_EQ(p.size(), 5000u);
  std::set<std::pair<long, long>> cells;
  double max_mass_error = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const long ci = lattice_index(p.x[i], dx), cj = lattice_index(p.y[i], dx);
    ASSERT_TRUE(ci >= 0 && ci < 100 && cj >= 0 && cj < 50)
        << "particle " << i << " at (" << p.x[i] << ", " << p.y[i] << ") is not a cell centre";
    cells.insert({ci, cj});
    EXPECT_EQ(p.kind[i], sph::Kind::real);
    EXPECT_EQ(p.id[i], i);
    EXPECT_EQ(p.x0[i], p.x[i]);
    EXPECT_EQ(p.y0[i], p.y[i]);
    EXPECT_EQ(p.rho[i], 1850.0);
    EXPECT_EQ(p.vx[i], 0.0);
    EXPECT_EQ(p.syy[i], 0.0);
    max_mass_error = std::max(max_mass_error, std::abs(p.mass[i] - 2.96));
  }
  std::printf("distinct cells %zu, max |mass - 2.96 kg/m| = %.3g\n", cells.size(), max_mass_error);
  EXPECT_EQ(cells.size(), 5000u);  // every cell exactly once
  EXPECT_LT(max_mass_error, 1e-12);
}

// A trapezoid whose face never passes through a lattice point: (0,0), (1.5,0), (1,1), (0,1) at
// dx = 0.1. Row j (y = (j + 1/2) dx) holds the i with (i + 1/2) dx < 1.5 - y/2, i.e.
// i < 14.25 - j/2: 15, 14, 14, 13, 13, 12, 12, 11, 11, 10 particles, 125 in all.
TEST(ParticleGenerator, SlopedFaceKeepsTheLatticePointsInside) {
  const slope::Scene scene = hand_scene({{0.0, 0.0}, {1.5, 0.0}, {1.0, 1.0}, {0.0, 1.0}}, 2000.0);
  sph::Particles p;
  const size_t n = sph::generate_real_particles(scene, 0.1, p);
  std::vector<int> per_row(10, 0);
  for (size_t i = 0; i < p.size(); ++i) {
    const long cj = lattice_index(p.y[i], 0.1);
    ASSERT_TRUE(cj >= 0 && cj < 10);
    ++per_row[cj];
    EXPECT_NEAR(p.mass[i], 2000.0 * 0.01, 1e-12);
  }
  std::printf("trapezoid at dx = 0.1: %zu particles (expected 125), rows:", n);
  for (int c : per_row) std::printf(" %d", c);
  std::printf("\n");
  EXPECT_EQ(n, 125u);
  EXPECT_EQ(per_row, (std::vector<int>{15, 14, 14, 13, 13, 12, 12, 11, 11, 10}));
}

// The one-crack slope at dx = 0.04: face x = 4 - y/2 leaves 100 - m particles in row 2m and
// 99 - m in row 2m + 1 (m = 0..24), 2200 + 2175 = 4375; the crack (x = 2.70, y from 1.72 to
// 2.0, width 0.04) removes the lattice column x = 2.70 (i = 67) in rows y = 1.74 .. 1.98
// (j = 43..49): 7 particles, 4368 left. Its neighbours 0.04 m to each side (outside the
// half-width 0.02 m) and the particle just below its buried tip (y = 1.70) remain.
TEST(ParticleGenerator, CrackRemovesTheParticlesInsideItsSlot) {
  const slope::Scene scene = slope::read_scene(scenes("slope_one_crack.toml"));
  const double dx = scene.sph.dx;
  sph::Particles p;
  const size_t n = sph::generate_real_particles(scene, dx, p);
  std::set<std::pair<long, long>> cells;
  for (size_t i = 0; i < p.size(); ++i) cells.insert({lattice_index(p.x[i], dx), lattice_index(p.y[i], dx)});
  size_t in_slot = 0, beside = 0;
  for (long j = 43; j <= 49; ++j) {
    in_slot += cells.count({67, j});
    beside += cells.count({66, j}) + cells.count({68, j});
  }
  std::printf("one-crack slope at dx = %g: %zu particles (expected 4375 - 7 = 4368); "
              "in the slot %zu (expected 0), beside it %zu (expected 14), below the tip %zu\n",
              dx, n, in_slot, beside, cells.count({67, 42}));
  EXPECT_EQ(n, 4368u);
  EXPECT_EQ(cells.size(), n);
  EXPECT_EQ(in_slot, 0u);
  EXPECT_EQ(beside, 14u);
  EXPECT_EQ(cells.count({67, 42}), 1u);
  for (size_t i = 0; i < p.size(); ++i)
    EXPECT_FALSE(slope::point_in_crack(scene.cracks[0], {p.x[i], p.y[i]})) << "particle " << i;

  // Without the crack, the same lattice has the 7 back.
  slope::Scene uncracked = scene;
  uncracked.cracks.clear();
  sph::Particles q;
  EXPECT_EQ(sph::generate_real_particles(uncracked, dx, q), 4375u);
}

// The gravity column's one fixed wall, the base (0,0)-(4,0), with free-slip sides (no corner
// extension): 100 columns x 3 layers = 300 dummies at ((k + 1/2) dx, -(l + 1/2) dx), outward
// normal (0, -1), wall index 0, mass rho dx^2.
TEST(ParticleGenerator, DummyLayersBehindAFixedWall) {
  const slope::Scene scene = slope::read_scene(scenes("gravity_column.toml"));
  const double dx = scene.sph.dx;
  sph::Particles p;
  const size_t n = sph::generate_dummy_particles(scene, dx, p);
  std::printf("gravity column base at dx = %g: %zu dummies (expected 100 x %d = 300)\n", dx, n,
              sph::kDummyLayers);
  ASSERT_EQ(sph::kDummyLayers, 3);
  ASSERT_EQ(n, 300u);
  std::set<std::pair<long, long>> cells;
  for (size_t i = 0; i < p.size(); ++i) {
    const long k = lattice_index(p.x[i], dx), l = lattice_index(-p.y[i], dx);
    EXPECT_TRUE(k >= 0 && k < 100 && l >= 0 && l < 3) << p.x[i] << ", " << p.y[i];
    cells.insert({k, l});
    EXPECT_EQ(p.kind[i], sph::Kind::dummy);
    EXPECT_EQ(p.nx[i], 0.0);
    EXPECT_EQ(p.ny[i], -1.0);
    EXPECT_EQ(p.wall[i], 0);
    EXPECT_NEAR(p.mass[i], 1850.0 * dx * dx, 1e-12);
  }
  EXPECT_EQ(cells.size(), 300u);
}

// The layer count follows the kernel's support 2h where it reaches past the paper's three
// layers: ceil(2 h / dx), at least 3. At h / dx = 1.2 (the default) and 1.5 (support 3 dx
// exactly) three layers; 1.7 four (support 3.4 dx); 2.4 five (4.8 dx). The gravity column's
// base at h / dx = 2 has 100 columns x 4 layers, its deepest row at -(3 + 1/2) dx.
TEST(ParticleGenerator, DummyLayersCoverTheKernelSupport) {
  EXPECT_EQ(sph::dummy_layers(1.2), 3);
  EXPECT_EQ(sph::dummy_layers(1.5), 3);
  EXPECT_EQ(sph::dummy_layers(1.7), 4);
  EXPECT_EQ(sph::dummy_layers(2.0), 4);
  EXPECT_EQ(sph::dummy_layers(2.4), 5);
  slope::Scene scene = slope::read_scene(scenes("gravity_column.toml"));
  scene.sph.h_over_dx = 2.0;
  const double dx = scene.sph.dx;
  sph::Particles p;
  const size_t n = sph::generate_dummy_particles(scene, dx, p);
  std::printf("gravity column base at h/dx 2: %zu dummies (expected 100 x 4 = 400)\n", n);
  EXPECT_EQ(n, 400u);
  double deepest = 0.0;
  for (size_t i = 0; i < p.size(); ++i) deepest = std::min(deepest, p.y[i]);
  EXPECT_NEAR(deepest, -3.5 * dx, 1e-12);
}

// Two fixed walls meeting at the corner (0,0) of the unit square, dx = 0.1: each is extended by
// 3 dx beyond the shared corner. Base (0,0)->(1,0): columns k = -3..9, 13 x 3 = 39 dummies;
// left (0,1)->(0,0) (counter-clockwise): 13 x 3 = 39, of which its 3 x 3 beyond the corner
// coincide with the base's and are placed once: 69 in all, the corner square filled.
TEST(ParticleGenerator, DummyCornerOfTwoFixedWallsIsFilledOnce) {
  slope::Scene scene = hand_scene({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}, 2000.0);
  scene.walls = {fixed_wall({0.0, 0.0}, {1.0, 0.0}), fixed_wall({0.0, 1.0}, {0.0, 0.0})};
  const double dx = 0.1;
  sph::Particles p;
  const size_t n = sph::generate_dummy_particles(scene, dx, p);
  std::set<std::pair<long, long>> expected, got;
  for (long k = -3; k < 10; ++k)
    for (long l = 0; l < 3; ++l) expected.insert({k, -1 - l});  // base strip, corner included
  for (long k = 0; k < 10; ++k)
    for (long l = 0; l < 3; ++l) expected.insert({-1 - l, k});  // left strip
  size_t base = 0, left = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    got.insert({lattice_index(p.x[i], dx), lattice_index(p.y[i], dx)});
    if (p.wall[i] == 0) {
      ++base;
      EXPECT_EQ(p.nx[i], 0.0);
      EXPECT_EQ(p.ny[i], -1.0);
    } else {
      ++left;
      EXPECT_EQ(p.nx[i], -1.0);
      EXPECT_NEAR(p.ny[i], 0.0, 1e-15);
      EXPECT_GT(p.y[i], 0.0);  // the corner went to the base, placed first
    }
  }
  std::printf("corner of two fixed walls at dx = 0.1: %zu dummies (expected 69: base %zu of 39, "
              "left %zu of 30), distinct positions %zu\n", n, base, left, got.size());
  EXPECT_EQ(n, 69u);
  EXPECT_EQ(got, expected);
}

// The same corner at h / dx = 2: four layers, each wall extended by 4 dx beyond the corner.
// Base: columns k = -4..9, 14 x 4 = 56; left: 14 x 4 = 56, of which the 4 x 4 beyond the
// corner coincide with the base's: 40; 96 in all, the corner square 4 x 4.
TEST(ParticleGenerator, DummyCornerFollowsTheLayerCount) {
  slope::Scene scene = hand_scene({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}, 2000.0);
  scene.walls = {fixed_wall({0.0, 0.0}, {1.0, 0.0}), fixed_wall({0.0, 1.0}, {0.0, 0.0})};
  scene.sph.h_over_dx = 2.0;
  const double dx = 0.1;
  sph::Particles p;
  const size_t n = sph::generate_dummy_particles(scene, dx, p);
  std::set<std::pair<long, long>> expected, got;
  for (long k = -4; k < 10; ++k)
    for (long l = 0; l < 4; ++l) expected.insert({k, -1 - l});
  for (long k = 0; k < 10; ++k)
    for (long l = 0; l < 4; ++l) expected.insert({-1 - l, k});
  for (size_t i = 0; i < p.size(); ++i) got.insert({lattice_index(p.x[i], dx), lattice_index(p.y[i], dx)});
  std::printf("corner of two fixed walls at h/dx 2: %zu dummies (expected 96), distinct positions %zu\n", n,
              got.size());
  EXPECT_EQ(n, 96u);
  EXPECT_EQ(got, expected);
}

// A run-out extension: the one-crack slope's base (0,0)-(4,0) runs on 26 m beyond (4,0), so its
// dummies cover x in [0, 30] m: 750 columns x 3 layers = 2250 at dx = 0.04, the last column at
// x = 29.98 m.
TEST(ParticleGenerator, DummiesCoverTheRunOutExtension) {
  const slope::Scene scene = slope::read_scene(scenes("slope_one_crack.toml"));
  const double dx = scene.sph.dx;
  sph::Particles p;
  const size_t n = sph::generate_dummy_particles(scene, dx, p);
  double xmin = INFINITY, xmax = -INFINITY;
  for (size_t i = 0; i < p.size(); ++i) {
    xmin = std::min(xmin, p.x[i]);
    xmax = std::max(xmax, p.x[i]);
  }
  std::printf("one-crack base with 26 m run-out at dx = %g: %zu dummies (expected 2250), "
              "x from %.4f to %.4f m (expected 0.02 to 29.98)\n", dx, n, xmin, xmax);
  EXPECT_EQ(n, 2250u);
  EXPECT_NEAR(xmin, 0.02, 1e-9);
  EXPECT_NEAR(xmax, 29.98, 1e-9);
}
