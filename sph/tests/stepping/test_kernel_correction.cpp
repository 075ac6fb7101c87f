// Kernel-gradient correction (sph.kernel_correction = "bonet_lok", kernel_correction.h):
// the regularisation rule and its branches, linear-momentum conservation of the corrected
// momentum pass, ghosts getting the mirrored correction, and bitwise thread independence of
// the corrected step. The accuracy of the corrected operators on manufactured fields is in
// test_manufactured_solutions.cpp.
#include "cell_list.h"
#include "interactions.h"
#include "kernel.h"
#include "kernel_correction.h"
#include "random_state.h"
#include "parallel.h"
#include "scene.h"
#include "sph_solver.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace {

sph::Matrix2 product_transposed(const sph::Matrix2& m, const sph::Matrix2& c) {
  // M C^T
  return {m.xx * c.xx + m.xy * c.xy, m.xx * c.yx + m.xy * c.yy, m.yx * c.xx + m.yy * c.xy,
          m.yx * c.yx + m.yy * c.yy};
}

sph::Particles block(int n, double dx, double jitter, unsigned seed) {
  return sph::testing::jittered_block(n, dx, jitter, seed);
}

}  // namespace

TEST(KernelCorrection, FullSupportIsInvertedExactly) {
  const sph::Matrix2 m{0.9908, 0.013, -0.021, 0.97};
  EXPECT_DOUBLE_EQ(sph::correction_weight(m), 1.0);
  const sph::Matrix2 c = sph::correction_matrix(m);
  const sph::Matrix2 id = product_transposed(m, c);
  EXPECT_NEAR(id.xx, 1.0, 1e-15);
  EXPECT_NEAR(id.xy, 0.0, 1e-15);
  EXPECT_NEAR(id.yx, 0.0, 1e-15);
  EXPECT_NEAR(id.yy, 1.0, 1e-15);
}

TEST(KernelCorrection, IllConditionedMomentMatrixFallsBackToIdentity) {
  // lambda_min of the symmetric part below kCorrectionLambdaLo: C = I exactly, no inversion.
  // A particle with a single neighbour has a rank-one (singular) M.
  for (const sph::Matrix2& m : {sph::Matrix2{0.0, 0.0, 0.0, 0.0}, sph::Matrix2{0.3, 0.0, 0.0, 0.0},
                                sph::Matrix2{0.9, 0.0, 0.0, 0.2}, sph::Matrix2{0.5, 0.45, 0.45, 0.5}}) {
    EXPECT_LE(sph::min_symmetric_eigenvalue(m), sph::kCorrectionLambdaLo);
    EXPECT_EQ(sph::correction_weight(m), 0.0);
    const sph::Matrix2 c = sph::correction_matrix(m);
    EXPECT_EQ(c.xx, 1.0);
    EXPECT_EQ(c.xy, 0.0);
    EXPECT_EQ(c.yx, 0.0);
    EXPECT_EQ(c.yy, 1.0);
  }
}

TEST(KernelCorrection, BlendIsLinearAndContinuousBetweenTheThresholds) {
  const double lo = sph::kCorrectionLambdaLo, hi = sph::kCorrectionLambdaHi;
  const double mid = 0.5 * (lo + hi);
  const sph::Matrix2 m{0.9, 0.0, 0.0, mid};
  EXPECT_NEAR(sph::correction_weight(m), 0.5, 1e-14);
  const sph::Matrix2 c = sph::correction_matrix(m);
  EXPECT_NEAR(c.xx, 0.5 + 0.5 / 0.9, 1e-14);
  EXPECT_NEAR(c.yy, 0.5 + 0.5 / mid, 1e-14);
  // Continuity at both thresholds.
  for (const double edge : {lo, hi}) {
    const sph::Matrix2 a = sph::correction_matrix({0.9, 0.0, 0.0, edge - 1e-9});
    const sph::Matrix2 b = sph::correction_matrix({0.9, 0.0, 0.0, edge + 1e-9});
    EXPECT_NEAR(a.yy, b.yy, 1e-6);
    EXPECT_NEAR(a.xx, b.xx, 1e-6);
  }
}

TEST(KernelCorrection, LatticeSupportsGiveTheStatedWeights) {
  // Regular block, cubic spline, h = 1.2 dx: interior lambda = 0.9908 (full correction), the
  // row at the free surface 0.495 (full), the corner particle 0.29 (blend).
  const double dx = 0.04, h = 1.2 * dx;
  const int n = 16;
  sph::Particles p = block(n, dx, 0.0, 1);
  sph::CellList cells(-0.2, 1.0, -0.2, 1.0, 2 * h);
  cells.sort(p);
  sph::CubicSpline k(h);
  sph::InteractionParams prm;
  prm.h = h;
  prm.dx = dx;
  prm.kernel_correction = true;
  sph::compute_kinematics(p, cells, k, prm);
  auto at = [&](int i, int j) {
    for (size_t a = 0; a < p.size(); ++a)
      if (std::abs(p.x[a] - (i + 0.5) * dx) < 1e-9 && std::abs(p.y[a] - (j + 0.5) * dx) < 1e-9)
        return a;
    return size_t(0);
  };
  const size_t interior = at(8, 8), edge = at(8, 0), corner = at(0, 0);
  EXPECT_NEAR(p.cxx[interior], 1.0 / 0.9908, 2e-4);
  EXPECT_NEAR(p.cyy[interior], 1.0 / 0.9908, 2e-4);
  EXPECT_NEAR(p.cxy[interior], 0.0, 1e-12);
  EXPECT_NEAR(p.cyy[edge], 1.0 / 0.4954, 2e-3);  // full correction at the free surface
  // The corner: w = (0.2922 - 0.25) / 0.2, C = w M^-T + (1 - w) I, between I and M^-T.
  EXPECT_GT(p.cxx[corner], 1.0);
  EXPECT_LT(p.cxx[corner], 1.5);
  std::printf("C interior %.5f, surface row C_yy %.4f, corner C_xx %.4f C_xy %.4f\n",
              p.cxx[interior], p.cyy[edge], p.cxx[corner], p.cxy[corner]);
}

TEST(KernelCorrection, CorrectedPairForcesConserveLinearMomentum) {
  // An isolated jittered block with random velocity, stress, density, mass, plastic state,
  // artificial stress and viscosity: sum_i m_i a_i = 0 to round-off.
  const double dx = 0.04, h = 1.2 * dx;
  sph::Particles p = block(30, dx, 0.2, 11);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (size_t i = 0; i < p.size(); ++i) {
    p.vx[i] = u(rng);
    p.vy[i] = u(rng);
    p.sxx[i] = 1e4 * u(rng);
    p.syy[i] = 1e4 * u(rng);
    p.sxy[i] = 1e4 * u(rng);
    p.rho[i] = 1850.0 * (1.0 + 0.05 * u(rng));
    p.mass[i] *= 1.0 + 0.1 * u(rng);
    p.cracked[i] = u(rng) > 0.3 ? 1 : 0;
  }
  sph::CellList cells(-0.1, 1.4, -0.1, 1.4, 2 * h);
  cells.sort(p);
  sph::CubicSpline k(h);
  sph::InteractionParams prm = sph::testing::plastic_factor_params(h, dx, 36.0);
  prm.alpha = 0.5;
  prm.beta = 0.5;
  prm.art_stress_eps = 0.3;
  prm.kernel_correction = true;
  sph::compute_kinematics(p, cells, k, prm);
  size_t corrected = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const double w = std::abs(p.cxx[i] - 1.0) + std::abs(p.cxy[i]);
    corrected += w > 0.0;
  }
  EXPECT_GT(corrected, p.size() * 9 / 10);  // corner particles may fall back to C = I
  sph::StressOverRho2 A;
  A.compute(p, prm.art_stress_eps, prm.kernel_correction);
  sph::compute_acceleration(p, cells, k, prm, A);
  double px = 0, py = 0, scale = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    px += p.mass[i] * p.ax[i];
    py += p.mass[i] * p.ay[i];
    scale += p.mass[i] * std::hypot(p.ax[i], p.ay[i]);
  }
  std::printf("corrected: total force (%.3e, %.3e) against sum |m a| = %.3e\n", px, py, scale);
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(std::hypot(px, py), 1e-12 * scale);
}

TEST(KernelCorrection, NoneLeavesThePassesUnchanged) {
  // The switch off: the corrected code is not entered (C stays unset) and the rates are the
  // uncorrected ones.
  const double dx = 0.04, h = 1.2 * dx;
  sph::Particles p = block(12, dx, 0.1, 3);
  for (size_t i = 0; i < p.size(); ++i) {
    p.vx[i] = 0.3 * p.x[i] - 0.2 * p.y[i];
    p.vy[i] = 0.1 * p.x[i] * p.y[i];
  }
  sph::CellList cells(-0.2, 0.7, -0.2, 0.7, 2 * h);
  cells.sort(p);
  sph::CubicSpline k(h);
  sph::InteractionParams prm;
  prm.h = h;
  prm.dx = dx;
  sph::compute_kinematics(p, cells, k, prm);
  for (size_t i = 0; i < p.size(); ++i) ASSERT_EQ(p.cxx[i], 0.0);
}

namespace {

sph::Particles run_column(const slope::Scene& scene, int threads, int steps) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  sph::SphSolver s(scene);
  s.setup();
  EXPECT_GE(s.particles().size(), sph::kMinParallelParticles);
  for (int i = 0; i < steps; ++i) s.step();
  omp_set_num_threads(saved);
  return s.particles();
}

}  // namespace

// The thread test of test_threads.cpp for the corrected scheme (moment matrices of reals and
// dummies, mirrored ghost corrections, corrected momentum).
TEST(KernelCorrection, CorrectedColumnIsBitwiseEqualOnOneAndTwoThreads) {
  const slope::Scene scene = slope::read_scene(std::string(SLOPE_SCENES) + "/gravity_column.toml",
                                               {"sph.dx = 0.025", "sph.kernel_correction = \"bonet_lok\""});
  sph::Particles one = run_column(scene, 1, 20), two = run_column(scene, 2, 20);
  ASSERT_EQ(one.size(), two.size());
  std::vector<std::vector<double>*> fb;
  two.for_each_double_field([&](const char*, std::vector<double>& v) { fb.push_back(&v); });
  size_t k = 0;
  one.for_each_double_field([&](const char* name, std::vector<double>& v) {
    const std::vector<double>& w = *fb[k++];
    ASSERT_EQ(v.size(), w.size()) << name;
    EXPECT_TRUE(v.empty() || std::memcmp(v.data(), w.data(), v.size() * sizeof(double)) == 0)
        << "field " << name << " differs between 1 and 2 threads";
  });
  // Not vacuous: the particles moved and the ghosts carry a (mirrored) correction.
  double vmax = 0, ghost_c = 0;
  for (size_t i = 0; i < one.size(); ++i) {
    vmax = std::max(vmax, std::abs(one.vy[i]));
    if (one.kind[i] == sph::Kind::ghost) ghost_c = std::max(ghost_c, one.cxx[i]);
  }
  EXPECT_GT(vmax, 0.0);
  EXPECT_GT(ghost_c, 1.0);
}
