// Verlet lists (verlet_list.h): after moves below half the skin the list still holds every
// pair within the support (the same set as brute force); a move beyond half the skin asks for
// a rebuild; unreachable dummies get no row, and skipping them changes no real particle.
#include "kernel.h"
#include "pair_gradients.h"
#include "scene.h"
#include "sph_solver.h"
#include "verlet_list.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <set>

namespace {

constexpr double kSupport = 0.1, kSkin = 0.02;

sph::Particles random_set(std::mt19937& rng, int n, double side) {
  std::uniform_real_distribution<double> u(0.0, side);
  sph::Particles p;
  for (int i = 0; i < n; ++i) p.add(sph::Kind::real, u(rng), u(rng), 1.0, 1.0);
  p.xr = p.x;
  p.yr = p.y;
  return p;
}

// Moves every particle by at most `reach` in a random direction.
void jiggle(std::mt19937& rng, sph::Particles& p, double reach) {
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI), length(0.0, reach);
  for (size_t i = 0; i < p.size(); ++i) {
    const double a = angle(rng), l = length(rng);
    p.x[i] += l * std::cos(a);
    p.y[i] += l * std::sin(a);
  }
}

}  // namespace

TEST(VerletList, HoldsTheBruteForceNeighboursAfterMovesBelowHalfTheSkin) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 4; ++trial) {
    const double side = 1.0 + 0.3 * trial;
    sph::Particles p = random_set(rng, 900, side);
    sph::VerletList list(-0.2, side + 0.2, -0.2, side + 0.2, kSupport, kSkin);
    list.build(p, p.xr, p.yr);
    for (int move = 0; move < 3; ++move) {
      jiggle(rng, p, 0.16 * kSkin);  // three moves: at most 0.48 skin in all
      ASSERT_FALSE(list.needs_rebuild(p));
      const auto brute = sph::brute_force_neighbours(p, kSupport);
      size_t pairs = 0;
      for (size_t i = 0; i < p.size(); ++i) {
        std::vector<uint32_t> within;
        for (uint32_t k = list.begin(i); k < list.end(i); ++k) {
          const uint32_t j = list.neighbours()[k];
          const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
          if (dx * dx + dy * dy < kSupport * kSupport) within.push_back(j);
        }
        std::vector<uint32_t> b = brute[i];
        std::sort(within.begin(), within.end());
        std::sort(b.begin(), b.end());
        ASSERT_EQ(within, b) << "particle " << i << ", move " << move;
        pairs += b.size();
      }
      EXPECT_GT(pairs, p.size());  // not vacuous
    }
  }
}

TEST(VerletList, RowsAreTheBruteForceSetWithinSupportPlusSkin) {
  std::mt19937 rng(5);
  sph::Particles p = random_set(rng, 700, 1.0);
  sph::VerletList list(0.0, 1.0, 0.0, 1.0, kSupport, kSkin);
  list.build(p, p.xr, p.yr);
  const auto brute = sph::brute_force_neighbours(p, kSupport + kSkin);
  for (size_t i = 0; i < p.size(); ++i) {
    std::vector<uint32_t> row(list.neighbours() + list.begin(i), list.neighbours() + list.end(i));
    std::sort(row.begin(), row.end());
    std::vector<uint32_t> b = brute[i];
    std::sort(b.begin(), b.end());
    ASSERT_EQ(row, b) << "particle " << i;
  }
}

// The mirrored entries of real pairs get their partner's negated gradient: bit for bit what
// evaluating them gives.
TEST(VerletList, MirroredGradientsEqualTheEvaluatedOnesBitForBit) {
  std::mt19937 rng(8);
  sph::Particles p = random_set(rng, 800, 1.0);
  for (size_t i = 0; i < p.size(); i += 7) p.kind[i] = sph::Kind::dummy;  // mixed rows
  sph::VerletList list(0.0, 1.0, 0.0, 1.0, kSupport, kSkin);
  list.build(p, p.xr, p.yr);
  jiggle(rng, p, 0.4 * kSkin);
  const sph::CubicSpline kernel(0.5 * kSupport);
  sph::PairGradients g;
  g.compute(p, list, kernel, true);
  size_t mirrored = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    mirrored += list.end(i) - list.mirror_begin(i);
    for (uint32_t k = list.begin(i); k < list.end(i); ++k) {
      const uint32_t j = list.neighbours()[k];
      const double rx = p.x[i] - p.x[j], ry = p.y[i] - p.y[j], r2 = rx * rx + ry * ry;
      const double f = r2 < kSupport * kSupport ? kernel.F(std::sqrt(r2)) : 0.0;
      const double gx = f * rx, gy = f * ry;
      ASSERT_EQ(0, std::memcmp(&gx, &g.gx[k], sizeof(double))) << "entry " << k;
      ASSERT_EQ(0, std::memcmp(&gy, &g.gy[k], sizeof(double))) << "entry " << k;
    }
  }
  EXPECT_GT(2 * mirrored, list.entries() / 2);  // most pairs are real-real and evaluated once
}

TEST(VerletList, AMoveBeyondHalfTheSkinAsksForARebuild) {
  std::mt19937 rng(11);
  sph::Particles p = random_set(rng, 200, 1.0);
  sph::VerletList list(0.0, 1.0, 0.0, 1.0, kSupport, kSkin);
  list.build(p, p.xr, p.yr);
  EXPECT_FALSE(list.needs_rebuild(p));
  p.x[17] += 0.49 * kSkin;
  EXPECT_FALSE(list.needs_rebuild(p));
  p.x[17] += 0.02 * kSkin;
  EXPECT_TRUE(list.needs_rebuild(p));
  p.x[17] = p.xr[17];
  p.y[42] = NAN;  // a diverged particle is reported by the rebuild's cell sort
  EXPECT_TRUE(list.needs_rebuild(p));
}

TEST(VerletList, UnreachableDummiesHaveNoRow) {
  sph::Particles p;
  p.add(sph::Kind::real, 0.5, 0.5, 1.0, 1.0);
  const size_t near = p.add(sph::Kind::dummy, 0.5 + 0.9 * (kSupport + kSkin), 0.5, 1.0, 1.0);
  const size_t far = p.add(sph::Kind::dummy, 0.5 + 1.1 * (kSupport + kSkin), 0.5, 1.0, 1.0);
  p.xr = p.x;
  p.yr = p.y;
  sph::VerletList list(0.0, 1.0, 0.0, 1.0, kSupport, kSkin);
  list.build(p, p.xr, p.yr);
  EXPECT_EQ(list.end(near) - list.begin(near), 2u);  // the real particle and the other dummy
  EXPECT_EQ(list.end(far) - list.begin(far), 0u);
  EXPECT_EQ(list.reachable_dummies(), 1u);
  EXPECT_EQ(list.unreachable_dummies(), 1u);
  list.build(p, p.xr, p.yr, true);
  EXPECT_EQ(list.end(far) - list.begin(far), 1u);
}

// The solver's skip of unreachable dummies is exact: every real particle ends bit for bit
// where it ends when every dummy is interpolated. The one-crack slope (dummies under the floor
// and beside the walls, most beyond the material's reach), elastic and with the correction.
TEST(VerletList, SkippingUnreachableDummiesChangesNoRealParticle) {
  for (const char* correction : {"\"none\"", "\"bonet_lok\""}) {
    const slope::Scene scene = slope::read_scene(
        std::string(SLOPE_SCENES) + "/slope_one_crack.toml",
        {"sph.dx = 0.16", std::string("sph.kernel_correction = ") + correction});
    sph::SphSolver skip(scene), all(scene);
    all.set_interpolate_all_dummies(true);
    skip.setup();
    all.setup();
    EXPECT_GT(skip.neighbour_list().unreachable_dummies(), 0u);
    EXPECT_EQ(all.neighbour_list().unreachable_dummies(), 0u);
    for (int i = 0; i < 200; ++i) {
      skip.step();
      all.step();
    }
    const sph::Particles& a = skip.particles();
    const sph::Particles& b = all.particles();
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      if (a.kind[i] != sph::Kind::real) continue;
      ASSERT_EQ(0, std::memcmp(&a.x[i], &b.x[i], sizeof(double))) << correction << " particle " << i;
      ASSERT_EQ(0, std::memcmp(&a.vy[i], &b.vy[i], sizeof(double))) << correction << " particle " << i;
      ASSERT_EQ(0, std::memcmp(&a.syy[i], &b.syy[i], sizeof(double))) << correction << " particle " << i;
      ASSERT_EQ(0, std::memcmp(&a.sxy[i], &b.sxy[i], sizeof(double))) << correction << " particle " << i;
    }
  }
}
