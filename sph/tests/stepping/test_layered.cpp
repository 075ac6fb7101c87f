// Materials by region in the SPH solver (docs/scenes.md, docs/sph_method.md): each particle
// carries the material of the region it starts in, with that material's density, mass, elastic
// moduli and strength; the time step takes the fastest material's sound speed.
//   - the particle generator's materials and masses, counted by hand;
//   - a two-layer elastic column under gravity, a light soft layer over a heavy stiff one,
//     against the exact self-weight stress sigma_yy(Y) = -g * integral_Y^H rho dy;
//   - two identical materials are the one-material scene bit for bit.
#include "geostatic_stage.h"
#include "scene.h"
#include "sph_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

namespace {

const std::string kColumn = std::string(SLOPE_SCENES) + "/gravity_column.toml";

// The 4 m x 2 m column in two layers split at y = 1 m: `top` over `bottom` (inline TOML tables).
std::vector<std::string> two_layers(const std::string& top, const std::string& bottom, double dx) {
  return {"material = [{name = 'top', model = 'elastic', " + top + "}, {name = 'bottom', model = 'elastic', " +
              bottom + "}]",
          "region = [{material = 'top', bottom = [[0.0, 1.0], [4.0, 1.0]]}, "
          "{material = 'bottom', top = [[0.0, 1.0], [4.0, 1.0]]}]",
          "sph.dx = " + std::to_string(dx), "scene.verification = 'none'"};
}

}  // namespace

TEST(Layered, ParticlesTakeTheirRegionsMaterialAndMass) {
  const double dx = 0.1;
  const slope::Scene scene = slope::read_scene(
      kColumn, two_layers("density = 1000.0, youngs_modulus = 1.8e6, poisson_ratio = 0.3",
                          "density = 2000.0, youngs_modulus = 7.2e6, poisson_ratio = 0.3", dx));
  sph::SphSolver solver(scene);
  solver.setup();
  const sph::Particles& p = solver.particles();
  size_t top = 0, bottom = 0, dummies_bottom = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == sph::Kind::ghost) continue;
    const int expected = p.y0[i] >= 1.0 ? 0 : 1;  // a dummy below the base lies in the bottom band
    ASSERT_EQ(p.material[i], expected) << "at y0 = " << p.y0[i];
    ASSERT_DOUBLE_EQ(p.mass[i], (expected == 0 ? 1000.0 : 2000.0) * dx * dx);
    if (p.kind[i] == sph::Kind::real) (expected == 0 ? top : bottom)++;
    else dummies_bottom += expected == 1;
  }
  // 40 x 10 rows of cell centres in each layer; every dummy (below the base) is of the bottom.
  EXPECT_EQ(top, 400u);
  EXPECT_EQ(bottom, 400u);
  EXPECT_EQ(dummies_bottom, solver.dummy_count());
  // The time step's sound speed is the stiff layer's: sqrt(M / rho), M = E (1 - nu) / ((1 + nu)(1 - 2 nu)).
  const double M = 7.2e6 * 0.7 / (1.3 * 0.4);
  EXPECT_DOUBLE_EQ(solver.sound_speed(), std::sqrt(M / 2000.0));
}

// The exact self-weight stress of the column in two layers split at y_i = 1 m:
//   sigma_yy = -g rho_t (H - Y) above y_i,  -g [rho_t (H - y_i) + rho_b (y_i - Y)] below it,
// against the particles' sigma_yy at their reference heights Y after the geostatic stage, in the
// relative L2 norm. dx divides y_i so that the interface falls between two rows of particles (a
// row on it would belong to the upper band and move the interface by dx/2).
namespace {
double two_layer_column_error(const std::string& top, const std::string& bottom, double rho_t, double rho_b,
                              double dx) {
  const double H = 2.0, yi = 1.0, g = 9.81;
  const slope::Scene scene = slope::read_scene(kColumn, two_layers(top, bottom, dx));
  sph::SphSolver solver(scene);
  solver.setup();
  sph::run_stage(solver, sph::geostatic_stage(scene, solver), true);
  const sph::Particles& p = solver.particles();
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != sph::Kind::real) continue;
    const double Y = p.y0[i];
    const double e = Y >= yi ? -g * rho_t * (H - Y) : -g * (rho_t * (H - yi) + rho_b * (yi - Y));
    num += (p.syy[i] - e) * (p.syy[i] - e);
    den += e * e;
  }
  return std::sqrt(num / den);
}
}  // namespace

// A light layer over a heavy one (1000 over 2000 kg/m3, the same E): within 2 % in the relative
// L2 norm at dx 0.1 m, the one-material column's criterion for the treated boundary
// (docs/verification.md). Measured when written: 1.39 % (the one-material column: 0.50 %); with
// the plain sigma_i/rho_i^2 + sigma_j/rho_j^2 across the interface (no density-jump form) 8.2 %.
TEST(Layered, DensityJumpColumnCarriesTheExactSelfWeight) {
  const double e = two_layer_column_error("density = 1000.0, youngs_modulus = 1.8e6, poisson_ratio = 0.3",
                                          "density = 2000.0, youngs_modulus = 1.8e6, poisson_ratio = 0.3",
                                          1000.0, 2000.0, 0.1);
  std::printf("density jump 1000/2000 kg/m3, dx 0.1 m: sigma_yy relative L2 error %.3f %%\n", 100 * e);
  EXPECT_LT(e, 0.02);
}

// A soft layer over one four times stiffer (the same density). The stress is the same as for one
// material, but the strain jumps by four across the interface and the SPH velocity gradient
// smooths it over the kernel: the soft layer settles with a row-pair oscillation of its stress
// (docs/sph_method.md, Materials by region). Measured when written: 2.55 % and 1.77 % at dx
// 0.1 and 0.05 m (order about 0.5). The test asks that the error fall with dx.
TEST(Layered, StiffnessJumpColumnConvergesWithDx) {
  const std::string soft = "density = 1850.0, youngs_modulus = 1.8e6, poisson_ratio = 0.3";
  const std::string stiff = "density = 1850.0, youngs_modulus = 7.2e6, poisson_ratio = 0.3";
  const double coarse = two_layer_column_error(soft, stiff, 1850.0, 1850.0, 0.1);
  const double fine = two_layer_column_error(soft, stiff, 1850.0, 1850.0, 0.05);
  std::printf("stiffness jump x4: sigma_yy relative L2 error %.3f %% at dx 0.1 m, %.3f %% at dx 0.05 m\n",
              100 * coarse, 100 * fine);
  EXPECT_LT(fine, coarse);
  EXPECT_LT(coarse, 0.05);  // the stress of a column, not a failure of the layered update
}

TEST(Layered, TwoIdenticalMaterialsAreTheOneMaterialSceneBitForBit) {
  const std::string m = "density = 1850.0, youngs_modulus = 1.8e6, poisson_ratio = 0.3";
  const slope::Scene layered = slope::read_scene(kColumn, two_layers(m, m, 0.1));
  const slope::Scene single = slope::read_scene(kColumn, {"sph.dx = 0.1", "scene.verification = 'none'"});
  sph::SphSolver a(layered), b(single);
  a.setup();
  b.setup();
  for (int k = 0; k < 200; ++k) {
    a.step();
    b.step();
  }
  const sph::Particles &p = a.particles(), &q = b.particles();
  ASSERT_EQ(p.size(), q.size());
  EXPECT_EQ(0, std::memcmp(p.y.data(), q.y.data(), p.size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(p.syy.data(), q.syy.data(), p.size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(p.rho.data(), q.rho.data(), p.size() * sizeof(double)));
}
