// Small-strain stepping (SphSolver::set_small_strain, the strength-reduction runs' default
// kinematics): the configuration stays that of the start state while velocities and stresses
// evolve, and the feature particle's displacement is the time integral of its velocity.
#include "scene.h"
#include "sph_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace {

// The one-crack slope, coarse, at an SRF at which it moves (its FOS is about 3.5).
slope::Scene moving_slope() {
  return slope::read_scene(std::string(SLOPE_SCENES) + "/slope_one_crack.toml",
                           {"sph.dx = 0.16", "strength_reduction.srf = 6.0"});
}

bool same(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// A field of the real particles in the order of their ids (a rebuild of the neighbour list sorts
// the particles by cell).
std::vector<double> by_id(const sph::Particles& p, const std::vector<double>& field) {
  std::vector<double> out;
  for (size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sph::Kind::real) {
      if (out.size() <= p.id[i]) out.resize(p.id[i] + 1, NAN);
      out[p.id[i]] = field[i];
    }
  return out;
}

}  // namespace

TEST(SmallStrain, PositionsAndDensityStayWhileVelocityAndStressEvolve) {
  const slope::Scene scene = moving_slope();
  sph::SphSolver solver(scene);
  solver.setup();
  solver.set_strength_reduction(6.0);
  for (int i = 0; i < 50; ++i) solver.step();  // under way: the slope is loaded
  const sph::Particles before = solver.particles();
  solver.set_small_strain(true);
  double vmax = 0.0;
  for (int i = 0; i < 200; ++i) vmax = solver.step().vmax;
  const sph::Particles& after = solver.particles();
  EXPECT_TRUE(same(by_id(before, before.x), by_id(after, after.x)));
  EXPECT_TRUE(same(by_id(before, before.y), by_id(after, after.y)));
  EXPECT_TRUE(same(by_id(before, before.rho), by_id(after, after.rho)));
  EXPECT_FALSE(same(by_id(before, before.vx), by_id(after, after.vx)));
  EXPECT_FALSE(same(by_id(before, before.syy), by_id(after, after.syy)));
  EXPECT_GT(vmax, 1e-3);
  std::printf("max speed after 200 small-strain steps: %.4g m/s\n", vmax);
}

TEST(SmallStrain, FeatureDisplacementIsTheIntegralOfItsVelocity) {
  const slope::Scene scene = moving_slope();
  sph::SphSolver solver(scene);
  solver.setup();
  solver.set_strength_reduction(6.0);
  solver.set_small_strain(true);
  const std::array<double, 2> x0 = solver.feature_position();
  const size_t f = solver.feature_index();
  double ux = 0.0, uy = 0.0;
  for (int i = 0; i < 300; ++i) {
    const double dt = solver.step().dt;
    ux += dt * solver.particles().vx[f];  // symplectic Euler: the drift takes the new velocity
    uy += dt * solver.particles().vy[f];
  }
  const std::array<double, 2> x1 = solver.feature_position();
  EXPECT_EQ(solver.feature_index(), f);  // no particle is re-sorted
  // The same sum, less the rounding of adding it to the position.
  EXPECT_NEAR(x1[0] - x0[0], ux, 1e-12 * (std::abs(x0[0]) + std::abs(ux)));
  EXPECT_NEAR(x1[1] - x0[1], uy, 1e-12 * (std::abs(x0[1]) + std::abs(uy)));
  EXPECT_GT(std::hypot(ux, uy), 1e-6);
  std::printf("feature displacement after 300 steps: (%.4g, %.4g) m\n", ux, uy);
}

// Large strain (the default of the solver) is what it was: the particles move.
TEST(SmallStrain, OffByDefaultAndTheParticlesMove) {
  const slope::Scene scene = moving_slope();
  sph::SphSolver solver(scene);
  solver.setup();
  EXPECT_FALSE(solver.small_strain());
  solver.set_strength_reduction(6.0);
  const sph::Particles before = solver.particles();
  for (int i = 0; i < 50; ++i) solver.step();
  EXPECT_FALSE(same(before.y, solver.particles().y));
  const size_t f = solver.feature_index();
  EXPECT_EQ(solver.feature_position()[1], solver.particles().y[f]);
}

// The frozen list and kernel gradients of a small-strain run are those a fresh evaluation gives:
// a run restored from a mid-run state (which rebuilds the list and evaluates the gradients
// again) continues bit for bit.
TEST(SmallStrain, RestoredRunContinuesBitwise) {
  const slope::Scene scene = moving_slope();
  sph::SphSolver original(scene);
  original.setup();
  original.set_strength_reduction(6.0);
  original.set_small_strain(true);
  for (int i = 0; i < 100; ++i) original.step();
  const sph::SphSolver::State saved = original.save_state();

  sph::SphSolver restored(scene);
  restored.setup();
  restored.set_strength_reduction(6.0);
  restored.restore_state(saved);
  restored.set_small_strain(true);
  for (int i = 0; i < 100; ++i) {
    original.step();
    restored.step();
  }
  EXPECT_TRUE(same(original.particles().vx, restored.particles().vx));
  EXPECT_TRUE(same(original.particles().sxx, restored.particles().sxx));
  EXPECT_TRUE(same(original.particles().eps_p, restored.particles().eps_p));
}
