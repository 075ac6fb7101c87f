// Wall boundary conditions (boundary.h).
//
// Dummy particles of a fixed wall: the treated wall's stress is the kernel (Shepard) average
// of the nearby material's stress plus the weight of the material between each neighbour and
// the dummy on the wall's normal stress, sigma_d = sum W [sigma_f + rho_f g.(x_f - x_d) n n] /
// sum W. That is exact for the gravity column's normal stress whatever the weights (the
// correction cancels the difference sigma_f - sigma(x_d) term by term) and for any field that
// is constant, or, on a symmetric neighbourhood, linear along the wall; a stress that varies
// along the normal without the weight term (the column's K0 lateral stress) gets the value
// at the neighbours' kernel-weighted centroid, inside the material, not the extrapolation to
// the dummy. A dummy with no material within the kernel support is stress-free (at h = 1.2 dx
// the whole third layer: 3 dx from the first real row, beyond 2h = 2.4 dx). The untreated wall
// leaves the dummies stress-free. Dummies never move.
//
// Ghost particles of a free-slip wall: every real or dummy particle closer than the range to
// the wall (on the material side, within the wall's length plus a margin) gets a mirror image
// across it, with velocity M v and stress M sigma M, M = I - 2 n n: the normal velocity
// reversed, the tangential one kept; normal stresses kept and the shear stress on the wall
// flipped. The solver's range is sph.ghost_range h (2h by default).
#include "boundary.h"
#include "cell_list.h"
#include "kernel.h"
#include "particle_generator.h"
#include "random_state.h"
#include "reference_solutions.h"
#include "scene.h"
#include "sph_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace {

constexpr double kRho = 1850.0, kG = 9.81, kDx = 0.04, kH = 1.2 * kDx;

// A 1.0 m x 0.4 m block (25 x 10 particles at dx = 0.04) on a fixed base, plane strain, elastic.
slope::Scene block_scene() {
  slope::Scene s;
  s.polygon = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.4}, {0.0, 0.4}};
  slope::Wall base;
  base.type = slope::WallType::fixed;
  base.a = {0.0, 0.0};
  base.b = {1.0, 0.0};
  s.walls = {base};
  s.gravity = {0.0, -kG};
  s.material.density = kRho;
  s.material.poisson_ratio = 0.3;
  s.material.youngs_modulus = 1e7;
  s.sph.dx = kDx;
  return s;
}

struct Block {
  slope::Scene scene = block_scene();
  sph::Particles p;
  Block() {
    sph::generate_real_particles(scene, kDx, p);
    sph::generate_dummy_particles(scene, kDx, p);
  }
};

// Sorts the particles into a grid like the solver's (cells of side h, reach 2) and sets the
// dummies' stress.
void update_dummies(sph::Particles& p, slope::BoundaryTreatment treatment, const slope::Vec2& g,
                    double height) {
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  for (size_t i = 0; i < p.size(); ++i) {
    xmin = std::min(xmin, p.x[i]);
    xmax = std::max(xmax, p.x[i]);
    ymin = std::min(ymin, p.y[i]);
    ymax = std::max(ymax, p.y[i]);
  }
  const double margin = 4.0 * kH;
  sph::CellList cells(xmin - margin, xmax + margin, ymin - margin, ymax + margin, kH, 2);
  cells.sort(p);
  sph::DummyWallBoundary(treatment, g, kDx, height).update_stress(p, cells, sph::CubicSpline(kH));
}

// Whether any real particle lies within the kernel support of particle d. At h = 1.2 dx the
// third dummy layer (2.5 dx behind the wall, 3 dx from the first real row) is out of reach:
// its Shepard sum is empty and the promise is zero stress there.
bool reached(const sph::Particles& p, size_t d) {
  for (size_t f = 0; f < p.size(); ++f)
    if (p.kind[f] == sph::Kind::real && std::hypot(p.x[f] - p.x[d], p.y[f] - p.y[d]) < 2.0 * kH)
      return true;
  return false;
}

bool stress_free(const sph::Particles& p, size_t d) {
  return p.sxx[d] == 0.0 && p.syy[d] == 0.0 && p.sxy[d] == 0.0 && p.szz[d] == 0.0;
}

}  // namespace

// The gravity column's stress on the real particles; the dummies' sigma_yy must be the exact
// column stress at their own (negative) height, to rounding, on every dummy, corners included.
TEST(DummyWall, TreatedWallExtendsTheColumnsNormalStressExactly) {
  Block b;
  const slope::exact::GravityColumn column(b.scene);
  for (size_t i = 0; i < b.p.size(); ++i) {
    if (b.p.kind[i] != sph::Kind::real) {
      b.p.sxx[i] = b.p.syy[i] = b.p.szz[i] = 1e9;  // stale values, must be overwritten
      b.p.vx[i] = b.p.vy[i] = 1.0;                 // dummies never move
      continue;
    }
    const slope::exact::Stress e = column.stress(b.p.y[i]);
    b.p.sxx[i] = e.xx;
    b.p.syy[i] = e.yy;
    b.p.szz[i] = e.zz;
  }
  update_dummies(b.p, slope::BoundaryTreatment::treated, b.scene.gravity, b.scene.height());
  double max_err = 0, deepest = 0;
  size_t dummies = 0, out_of_reach = 0, zero = 0;
  for (size_t i = 0; i < b.p.size(); ++i) {
    if (b.p.kind[i] != sph::Kind::dummy) continue;
    EXPECT_EQ(b.p.vx[i], 0.0);
    EXPECT_EQ(b.p.vy[i], 0.0);
    if (!reached(b.p, i)) {
      ++out_of_reach;
      zero += stress_free(b.p, i);
      continue;
    }
    ++dummies;
    const double exact = column.stress(b.p.y[i]).yy;
    max_err = std::max(max_err, std::abs(b.p.syy[i] - exact));
    deepest = std::min(deepest, b.p.syy[i]);
  }
  const double scale = kRho * kG * 0.4;  // stress at the base, 7259 Pa
  std::printf("%zu dummies within reach of the material: max |sigma_yy - exact| = %.3g Pa (%.2g of "
              "rho g H = %.1f Pa); deepest of them sigma_yy = %.2f Pa (exact at y = -1.5 dx: %.2f); "
              "%zu out of reach (third layer), %zu of them stress-free\n", dummies, max_err,
              max_err / scale, scale, deepest, column.stress(-1.5 * kDx).yy, out_of_reach, zero);
  ASSERT_EQ(dummies, 50u);  // two layers of 25
  EXPECT_EQ(out_of_reach, 25u);
  EXPECT_EQ(zero, out_of_reach);
  EXPECT_LT(max_err, 1e-10 * scale);
}

// The treated wall's density is the Shepard average of the material's: a uniformly compressed
// material gives its density to every dummy within reach (to rounding); the third layer, out of
// reach, keeps the rest density; the untreated wall leaves the rest density everywhere.
TEST(DummyWall, TreatedWallTakesTheDensityOfTheCompressedMaterial) {
  for (const auto treatment : {slope::BoundaryTreatment::treated, slope::BoundaryTreatment::untreated}) {
    Block b;
    const double compressed = 1.015 * kRho;
    for (size_t i = 0; i < b.p.size(); ++i)
      if (b.p.kind[i] == sph::Kind::real) b.p.rho[i] = compressed;
    update_dummies(b.p, treatment, b.scene.gravity, b.scene.height());
    size_t reached_count = 0;
    double max_dev = 0.0;
    for (size_t i = 0; i < b.p.size(); ++i) {
      if (b.p.kind[i] != sph::Kind::dummy) continue;
      const bool takes = treatment == slope::BoundaryTreatment::treated && reached(b.p, i);
      reached_count += takes;
      max_dev = std::max(max_dev, std::abs(b.p.rho[i] - (takes ? compressed : kRho)));
    }
    std::printf("%s wall: %zu dummies take the material's density; max deviation %.3g kg/m^3\n",
                treatment == slope::BoundaryTreatment::treated ? "treated" : "untreated", reached_count, max_dev);
    EXPECT_EQ(reached_count, treatment == slope::BoundaryTreatment::treated ? 50u : 0u);
    EXPECT_LT(max_dev, 1e-9 * kRho);
  }
}

// Shepard average: a constant stress is reproduced exactly; a shear stress linear along the
// wall is reproduced on the dummies whose neighbourhood is symmetric (2h from the wall's ends);
// the K0 lateral stress, linear along the normal with no weight term, comes out as the stress
// at the kernel-weighted centroid of the neighbours, which lies inside the material: checked
// against a brute-force average over all real particles.
TEST(DummyWall, ShepardAverageOfConstantAndLinearFields) {
  Block b;
  const slope::exact::GravityColumn column(b.scene);
  const double szz0 = -1234.5, slope_xy = 800.0;  // Pa, Pa/m
  for (size_t i = 0; i < b.p.size(); ++i) {
    if (b.p.kind[i] != sph::Kind::real) continue;
    b.p.sxx[i] = column.stress(b.p.y[i]).xx;
    b.p.szz[i] = szz0;
    b.p.sxy[i] = slope_xy * (b.p.x[i] - 0.5);
  }
  update_dummies(b.p, slope::BoundaryTreatment::treated, b.scene.gravity, b.scene.height());
  const sph::CubicSpline k(kH);
  double err_zz = 0, err_xy = 0, err_xx = 0, centroid_min = INFINITY, centroid_max = -INFINITY;
  double gap_first_layer = 0;
  size_t symmetric = 0;
  for (size_t d = 0; d < b.p.size(); ++d) {
    if (b.p.kind[d] != sph::Kind::dummy) continue;
    if (!reached(b.p, d)) {
      EXPECT_TRUE(stress_free(b.p, d));
      continue;
    }
    err_zz = std::max(err_zz, std::abs(b.p.szz[d] - szz0));
    if (b.p.x[d] > k.support() && b.p.x[d] < 1.0 - k.support()) {
      ++symmetric;
      err_xy = std::max(err_xy, std::abs(b.p.sxy[d] - slope_xy * (b.p.x[d] - 0.5)));
    }
    double w = 0, wy = 0, wxx = 0;
    for (size_t f = 0; f < b.p.size(); ++f) {
      if (b.p.kind[f] != sph::Kind::real) continue;
      const double r = std::hypot(b.p.x[f] - b.p.x[d], b.p.y[f] - b.p.y[d]);
      if (r >= k.support()) continue;
      w += k.W(r);
      wy += k.W(r) * b.p.y[f];
      wxx += k.W(r) * b.p.sxx[f];
    }
    err_xx = std::max(err_xx, std::abs(b.p.sxx[d] - wxx / w));
    const double centroid = wy / w;
    centroid_min = std::min(centroid_min, centroid);
    centroid_max = std::max(centroid_max, centroid);
    if (std::abs(b.p.y[d] + 0.5 * kDx) < 1e-9 && std::abs(b.p.x[d] - 0.5) < 1e-9)
      gap_first_layer = b.p.sxx[d] - column.stress(b.p.y[d]).xx;
  }
  std::printf("constant sigma_zz: max error %.3g Pa; linear sigma_xy along the wall on %zu "
              "symmetric dummies: max error %.3g Pa; sigma_xx vs brute-force Shepard: %.3g Pa; "
              "neighbour centroid y in [%.4f, %.4f] m; first-layer dummy at x = 0.50: sigma_xx "
              "- K0 sigma_yy(y_d) = %+.2f Pa (the centroid's stress, not the extrapolation)\n",
              err_zz, symmetric, err_xy, err_xx, centroid_min, centroid_max, gap_first_layer);
  EXPECT_LT(err_zz, 1e-9);
  EXPECT_EQ(symmetric, 42u);  // x = 0.10 .. 0.90: 21 columns x 2 layers
  EXPECT_LT(err_xy, 1e-9);
  EXPECT_LT(err_xx, 1e-9);
  EXPECT_GT(centroid_min, 0.0);     // inside the material ...
  EXPECT_LT(centroid_max, kH);      // ... within about a smoothing length of the wall
  EXPECT_GT(gap_first_layer, 0.0);  // less compressive than the exact value at the dummy
}

// The same block turned by 30 degrees, gravity with it: the stress is a constant tensor S plus
// the column's normal stress s(depth) n n with n the wall's normal; every component of the
// dummies' stress must be R S R^T + s(depth_d) n n, to rounding (the n n weight term of an
// inclined wall).
TEST(DummyWall, InclinedWallWithGravityAlongItsNormal) {
  Block b;
  const double th = 30.0 * M_PI / 180.0, c = std::cos(th), s = std::sin(th);
  auto rot = [&](double x, double y) { return std::array<double, 2>{c * x - s * y, s * x + c * y}; };
  const double Sxx = -3000, Syy = -1000, Sxy = 500;  // S in the block's own axes
  // R S R^T
  const double Rxx = c * c * Sxx - 2 * c * s * Sxy + s * s * Syy;
  const double Ryy = s * s * Sxx + 2 * c * s * Sxy + c * c * Syy;
  const double Rxy = c * s * (Sxx - Syy) + (c * c - s * s) * Sxy;
  const std::array<double, 2> n = rot(0.0, 1.0);  // the wall's normal, turned
  const slope::Vec2 g{-kG * n[0], -kG * n[1]};
  auto sn = [&](double depth_y) { return -kRho * kG * (0.4 - depth_y); };  // column's normal stress
  std::vector<double> y_block(b.p.size());
  for (size_t i = 0; i < b.p.size(); ++i) {
    y_block[i] = b.p.y[i];
    const auto q = rot(b.p.x[i], b.p.y[i]);
    b.p.x[i] = q[0];
    b.p.y[i] = q[1];
    if (b.p.kind[i] == sph::Kind::dummy) {
      const auto m = rot(b.p.nx[i], b.p.ny[i]);
      b.p.nx[i] = m[0];
      b.p.ny[i] = m[1];
      continue;
    }
    const double v = sn(y_block[i]);
    b.p.sxx[i] = Rxx + v * n[0] * n[0];
    b.p.syy[i] = Ryy + v * n[1] * n[1];
    b.p.sxy[i] = Rxy + v * n[0] * n[1];
  }
  // y_block travels with the particles through the sort: keep it in a field that is permuted.
  for (size_t i = 0; i < b.p.size(); ++i) b.p.eps_p[i] = y_block[i];
  update_dummies(b.p, slope::BoundaryTreatment::treated, g, 0.4);
  double err = 0;
  size_t dummies = 0;
  for (size_t i = 0; i < b.p.size(); ++i) {
    if (b.p.kind[i] != sph::Kind::dummy) continue;
    if (!reached(b.p, i)) {
      EXPECT_TRUE(stress_free(b.p, i));
      continue;
    }
    ++dummies;
    const double v = sn(b.p.eps_p[i]);
    err = std::max({err, std::abs(b.p.sxx[i] - (Rxx + v * n[0] * n[0])),
                    std::abs(b.p.syy[i] - (Ryy + v * n[1] * n[1])),
                    std::abs(b.p.sxy[i] - (Rxy + v * n[0] * n[1]))});
  }
  std::printf("wall at 30 degrees, %zu dummies within reach: max component error %.3g Pa\n",
              dummies, err);
  EXPECT_EQ(dummies, 50u);
  EXPECT_LT(err, 1e-8);
}

// The untreated wall: dummies carry no stress (they act through the repulsion of strength
// D = |g| H and range dx instead).
TEST(DummyWall, UntreatedWallLeavesDummiesStressFree) {
  Block b;
  for (size_t i = 0; i < b.p.size(); ++i) b.p.sxx[i] = b.p.syy[i] = b.p.sxy[i] = b.p.szz[i] = -500.0;
  update_dummies(b.p, slope::BoundaryTreatment::untreated, b.scene.gravity, 0.4);
  double largest = 0;
  for (size_t i = 0; i < b.p.size(); ++i)
    if (b.p.kind[i] == sph::Kind::dummy)
      largest = std::max({largest, std::abs(b.p.sxx[i]), std::abs(b.p.syy[i]),
                          std::abs(b.p.sxy[i]), std::abs(b.p.szz[i])});
  const sph::DummyWallBoundary w(slope::BoundaryTreatment::untreated, {0.0, -kG}, kDx, 0.4);
  std::printf("untreated: largest dummy stress %.3g Pa; repulsion D = %.4f m^2/s^2 (|g| H = "
              "3.924), r0 = %.3f m\n", largest, w.repulsion_strength(), w.repulsion_range());
  EXPECT_EQ(largest, 0.0);
  EXPECT_FALSE(w.treated());
  EXPECT_NEAR(w.repulsion_strength(), kG * 0.4, 1e-12);
  EXPECT_EQ(w.repulsion_range(), kDx);
}

namespace {

// One free-slip wall from a = (0.3, -0.2) at 35 degrees, 2 m long; material on its left.
struct InclinedWall {
  double tx = std::cos(35.0 * M_PI / 180.0), ty = std::sin(35.0 * M_PI / 180.0);
  double nx = -ty, ny = tx;  // into the material
  double ax = 0.3, ay = -0.2, length = 2.0;
  slope::Scene scene;
  InclinedWall() {
    slope::Wall w;
    w.type = slope::WallType::free_slip;
    w.a = {ax, ay};
    w.b = {ax + length * tx, ay + length * ty};
    scene.walls = {w};
  }
  // Point at distance s along the wall and d into the material.
  std::array<double, 2> at(double s, double d) const {
    return {ax + s * tx + d * nx, ay + s * ty + d * ny};
  }
  double along(double x, double y) const { return (x - ax) * tx + (y - ay) * ty; }
  double into(double x, double y) const { return (x - ax) * nx + (y - ay) * ny; }
};

}  // namespace

// Which particles are mirrored: closer than the range 2h, on the material side, within the
// wall plus the margin; real and dummy particles, never ghosts of ghosts. Regenerating
// replaces the ghosts instead of adding to them.
TEST(FreeSlipGhosts, MirrorsParticlesWithinRangeOfTheWall) {
  const InclinedWall w;
  const double range = 2.0 * kH, margin = 0.1;
  struct Case {
    double s, d;
    sph::Kind kind;
    bool mirrored;
  };
  const std::vector<Case> cases = {
      {0.50, 0.30 * kH, sph::Kind::real, true},    {1.00, 1.999 * kH, sph::Kind::real, true},
      {1.20, 2.001 * kH, sph::Kind::real, false},  {1.40, -0.1 * kH, sph::Kind::real, false},
      {-0.05, 0.5 * kH, sph::Kind::real, true},    {-0.11, 0.5 * kH, sph::Kind::real, false},
      {2.09, 0.5 * kH, sph::Kind::real, true},     {2.11, 0.5 * kH, sph::Kind::real, false},
      {0.70, 1.0 * kH, sph::Kind::dummy, true},    {0.90, 5.0 * kH, sph::Kind::real, false}};
  sph::Particles p;
  size_t expected = 0;
  for (const Case& c : cases) {
    const auto q = w.at(c.s, c.d);
    p.add(c.kind, q[0], q[1], 1.0, kRho);
    expected += c.mirrored;
  }
  const sph::FreeSlipGhosts ghosts(w.scene, range, margin);
  ASSERT_FALSE(ghosts.empty());
  ghosts.generate(p);
  std::vector<bool> has_ghost(cases.size(), false);
  size_t count = 0;
  for (size_t g = cases.size(); g < p.size(); ++g) {
    ASSERT_EQ(p.kind[g], sph::Kind::ghost);
    has_ghost[static_cast<size_t>(p.source[g])] = true;
    ++count;
  }
  std::printf("range 2h = %.4f m, margin %.2f m: %zu ghosts of %zu particles (expected %zu)\n",
              range, margin, count, cases.size(), expected);
  EXPECT_EQ(count, expected);
  for (size_t i = 0; i < cases.size(); ++i)
    EXPECT_EQ(has_ghost[i], cases[i].mirrored)
        << "s = " << cases[i].s << ", d = " << cases[i].d / kH << " h";
  ghosts.generate(p);  // again: the old ghosts go, none is mirrored again
  EXPECT_EQ(p.size(), cases.size() + expected);
}

// The mirror image of a particle across a wall of arbitrary direction: position x - 2 d n,
// velocity M v, stress M sigma M; checked on the wall's own components (normal velocity and
// shear on the wall reversed, the rest kept) and on the invariants, and after the source
// changes (refresh).
TEST(FreeSlipGhosts, GhostCarriesTheMirroredState) {
  const InclinedWall w;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  sph::Particles p;
  const int n = 12;
  for (int k = 0; k < n; ++k) {
    const auto q = w.at(0.1 + 0.15 * k, (0.05 + 0.15 * k) * kH);
    const size_t i = p.add(k % 4 == 3 ? sph::Kind::dummy : sph::Kind::real, q[0], q[1],
                           2.96 * (1 + 0.1 * u(rng)), kRho * (1 + 0.01 * u(rng)));
    p.x0[i] += 0.01 * u(rng);
    p.y0[i] += 0.01 * u(rng);
  }
  auto randomise = [&] {
    for (int i = 0; i < n; ++i) sph::testing::randomise_state(p, i, rng);
  };
  randomise();
  const sph::FreeSlipGhosts ghosts(w.scene, 2.0 * kH, 0.0);
  ghosts.generate(p);
  ASSERT_EQ(p.size(), 2u * n);  // all within 2h (d up to 1.7 h)
  auto check = [&](const char* when) {
    double pos = 0, vel = 0, str = 0, inv = 0;
    for (size_t g = n; g < p.size(); ++g) {
      const size_t i = static_cast<size_t>(p.source[g]);
      const double di = w.into(p.x[i], p.y[i]);
      pos = std::max({pos, std::abs(w.into(p.x[g], p.y[g]) + di),
                      std::abs(w.along(p.x[g], p.y[g]) - w.along(p.x[i], p.y[i]))});
      const double vt = p.vx[i] * w.tx + p.vy[i] * w.ty, vn = p.vx[i] * w.nx + p.vy[i] * w.ny;
      vel = std::max({vel, std::abs(p.vx[g] * w.tx + p.vy[g] * w.ty - vt),
                      std::abs(p.vx[g] * w.nx + p.vy[g] * w.ny + vn)});
      auto comp = [&](size_t k, double ax, double ay, double bx, double by) {
        return ax * (p.sxx[k] * bx + p.sxy[k] * by) + ay * (p.sxy[k] * bx + p.syy[k] * by);
      };
      str = std::max({str, std::abs(comp(g, w.tx, w.ty, w.tx, w.ty) - comp(i, w.tx, w.ty, w.tx, w.ty)),
                      std::abs(comp(g, w.nx, w.ny, w.nx, w.ny) - comp(i, w.nx, w.ny, w.nx, w.ny)),
                      std::abs(comp(g, w.tx, w.ty, w.nx, w.ny) + comp(i, w.tx, w.ty, w.nx, w.ny))});
      const double det_g = p.sxx[g] * p.syy[g] - p.sxy[g] * p.sxy[g];
      const double det_i = p.sxx[i] * p.syy[i] - p.sxy[i] * p.sxy[i];
      inv = std::max({inv, std::abs(p.sxx[g] + p.syy[g] - p.sxx[i] - p.syy[i]),
                      std::abs(det_g - det_i) / 1e4});
      EXPECT_EQ(p.szz[g], p.szz[i]);
      EXPECT_EQ(p.rho[g], p.rho[i]);
      EXPECT_EQ(p.mass[g], p.mass[i]);
      EXPECT_EQ(p.eps_p[g], p.eps_p[i]);
      EXPECT_EQ(p.state[g], p.state[i]);
      EXPECT_EQ(p.cracked[g], p.cracked[i]);
      EXPECT_EQ(p.id[g], p.id[i]);
      EXPECT_EQ(p.x0[g], p.x0[i]);
      EXPECT_EQ(p.y0[g], p.y0[i]);
    }
    std::printf("%s: wall at 35 degrees, %d ghosts: position error %.2g m, velocity %.2g m/s, "
                "stress components on the wall %.2g Pa, invariants %.2g Pa\n",
                when, n, pos, vel, str, inv);
    EXPECT_LT(pos, 1e-14);
    EXPECT_LT(vel, 1e-14);
    EXPECT_LT(str, 1e-10);
    EXPECT_LT(inv, 1e-10);
  };
  check("generate");
  randomise();
  ghosts.refresh(p);
  check("refresh");
}

// The solver's ghosts on the gravity column at dx = 0.04: range 2h = 2.4 dx takes the two
// columns of particles nearest each free-slip side (x = 0.5 dx, 1.5 dx), 50 real and 3 dummy
// rows each: 2 x 2 x 53 = 212 ghosts. With sph.ghost_range = 3 (3.6 dx), four columns: 424.
TEST(FreeSlipGhosts, SolverMirrorsWithinGhostRangeTimesH) {
  for (const auto& [range, expected] : {std::pair{2.0, 212u}, std::pair{3.0, 424u}}) {
    const slope::Scene scene = slope::read_scene(
        std::string(SLOPE_SCENES) + "/gravity_column.toml",
        {"sph.ghost_range = " + std::to_string(range)});
    sph::SphSolver solver(scene);
    solver.setup();
    const sph::Particles& p = solver.particles();
    const double h = scene.sph.h_over_dx * scene.sph.dx, xmax = 4.0;
    // The solver mirrors a band widened by the Verlet skin; the ghosts beyond the range
    // weigh nothing (mass zero) until the particles move.
    const double skin = solver.neighbour_list().skin();
    size_t ghosts = 0, within = 0;
    double farthest = 0;
    for (size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] == sph::Kind::ghost) {
        const size_t s = static_cast<size_t>(p.source[i]);
        const double d = std::min(p.x[s], xmax - p.x[s]);
        EXPECT_LT(d, range * h + skin);
        if (p.mass[i] == 0.0) {
          EXPECT_GE(d, range * h);
          continue;
        }
        ++ghosts;
        farthest = std::max(farthest, d);
        EXPECT_NEAR(p.x[i], p.x[s] < 2.0 ? -p.x[s] : 2 * xmax - p.x[s], 1e-12);
        EXPECT_EQ(p.y[i], p.y[s]);
      } else if (std::min(p.x[i], xmax - p.x[i]) < range * h) {
        ++within;
      }
    }
    std::printf("ghost_range %.0f h = %.3f m: %zu ghosts (expected %u), %zu real/dummy particles "
                "within range, farthest source %.3f m from its wall\n",
                range, range * h, ghosts, expected, within, farthest);
    EXPECT_EQ(ghosts, expected);
    EXPECT_EQ(within, expected);
    EXPECT_LT(farthest, range * h);
  }
}
