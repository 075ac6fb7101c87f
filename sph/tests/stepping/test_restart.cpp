// Restarting from a saved state (what every strength-reduction run does): a solver restored
// from a state saved mid-run, while particles move, continues bit for bit like the original.
#include "scene.h"
#include "sph_solver.h"

#include <gtest/gtest.h>

#include <cstring>

TEST(Restart, RestoredStateContinuesBitwiseLikeTheOriginal) {
  const slope::Scene scene = slope::read_scene(
      std::string(SLOPE_SCENES) + "/slope_one_crack.toml",
      {"sph.dx = 0.16", "strength_reduction.srf = 4.0"});
  sph::SphSolver original(scene);
  original.setup();
  original.set_strength_reduction(4.0);
  for (int i = 0; i < 300; ++i) original.step();  // falling under gravity: particles cross cells
  const sph::SphSolver::State saved = original.save_state();
  ASSERT_GT(original.step().vmax, 1e-3);

  sph::SphSolver restored(scene);
  restored.setup();
  restored.set_strength_reduction(4.0);
  restored.restore_state(saved);
  restored.step();
  for (int i = 0; i < 50; ++i) {
    original.step();
    restored.step();
  }
  const sph::Particles& a = original.particles();
  const sph::Particles& b = restored.particles();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(original.time(), restored.time());
  EXPECT_EQ(0, std::memcmp(a.x.data(), b.x.data(), a.size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(a.syy.data(), b.syy.data(), a.size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(a.eps_p.data(), b.eps_p.data(), a.size() * sizeof(double)));
}
