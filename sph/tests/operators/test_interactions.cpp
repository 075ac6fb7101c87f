// Pair sums: the momentum equation conserves linear momentum, and a uniform stress field
// gives zero acceleration on interior particles.
#include "cell_list.h"
#include "interactions.h"
#include "random_state.h"
#include "kernel.h"

#include <gtest/gtest.h>

#include <random>

namespace {

struct Block {
  double dx = 0.04, h = 0.048;  // declared before p: its initialiser uses them
  int n = 30;
  sph::Particles p;
  explicit Block(double jitter, unsigned seed) : p(sph::testing::jittered_block(n, dx, jitter, seed)) {}
};

sph::InteractionParams params(double h, double dx) {
  sph::InteractionParams prm;
  prm.h = h;
  prm.dx = dx;
  prm.sound_speed = 36.0;
  prm.alpha = 0.5;
  prm.beta = 0.5;
  return prm;
}

}  // namespace

TEST(Momentum, PairForcesConserveLinearMomentum) {
  Block b(0.2, 11);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (size_t i = 0; i < b.p.size(); ++i) {
    b.p.vx[i] = u(rng);
    b.p.vy[i] = u(rng);
    b.p.sxx[i] = 1e4 * u(rng);
    b.p.syy[i] = 1e4 * u(rng);
    b.p.sxy[i] = 1e4 * u(rng);
    b.p.rho[i] = 1850.0 * (1.0 + 0.05 * u(rng));
    b.p.mass[i] *= 1.0 + 0.1 * u(rng);
    b.p.state[i] = u(rng) > 0.3 ? 1 : 0;
  }
  sph::CellList cells(-0.1, 1.4, -0.1, 1.4, 2 * b.h);
  cells.sort(b.p);
  sph::CubicSpline k(b.h);
  sph::InteractionParams prm = params(b.h, b.dx);
  prm.plastic_factor = true;
  prm.art_stress_eps = 0.3;
  sph::StressOverRho2 A;
  A.compute(b.p, prm.art_stress_eps);
  sph::compute_acceleration(b.p, cells, k, prm, A);
  double px = 0, py = 0, scale = 0;
  for (size_t i = 0; i < b.p.size(); ++i) {
    px += b.p.mass[i] * b.p.ax[i];
    py += b.p.mass[i] * b.p.ay[i];
    scale += b.p.mass[i] * std::hypot(b.p.ax[i], b.p.ay[i]);
  }
  std::printf("total force (%.3e, %.3e) against sum |m a| = %.3e\n", px, py, scale);
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(std::hypot(px, py), 1e-12 * scale);
}

TEST(Momentum, UniformStressGivesZeroInteriorAcceleration) {
  Block b(0.0, 1);
  for (size_t i = 0; i < b.p.size(); ++i) {
    b.p.sxx[i] = -2e4;
    b.p.syy[i] = -5e4;
    b.p.sxy[i] = 1e4;
  }
  sph::CellList cells(-0.1, 1.4, -0.1, 1.4, 2 * b.h);
  cells.sort(b.p);
  sph::WendlandC2 k(b.h);
  sph::StressOverRho2 A;
  A.compute(b.p, 0.0);
  sph::compute_acceleration(b.p, cells, k, params(b.h, b.dx), A);
  // Scale of one neighbour's contribution: |sigma| / (rho dx).
  const double scale = 5e4 / (1850.0 * b.dx);
  double worst_interior = 0, worst_edge = 0;
  const double lo = 2 * b.h, hi = b.n * b.dx - 2 * b.h;
  for (size_t i = 0; i < b.p.size(); ++i) {
    const double a = std::hypot(b.p.ax[i], b.p.ay[i]);
    const bool interior = b.p.x[i] > lo && b.p.x[i] < hi && b.p.y[i] > lo && b.p.y[i] < hi;
    (interior ? worst_interior : worst_edge) = std::max(interior ? worst_interior : worst_edge, a);
  }
  std::printf("max |a|: interior %.3e, edge %.3e (scale %.3e)\n", worst_interior, worst_edge, scale);
  EXPECT_LT(worst_interior, 1e-10 * scale);
  EXPECT_GT(worst_edge, 1e-3 * scale);  // truncated supports do feel the stress: not vacuous
}

TEST(Kinematics, RigidMotionGivesPureSpinAndNoDensityChange) {
  Block b(0.1, 2);
  const double omega = 0.7, ux = 0.3;
  for (size_t i = 0; i < b.p.size(); ++i) {
    b.p.vx[i] = ux - omega * b.p.y[i];
    b.p.vy[i] = omega * b.p.x[i];
  }
  sph::CellList cells(-0.1, 1.4, -0.1, 1.4, 2 * b.h);
  cells.sort(b.p);
  sph::CubicSpline k(b.h);
  sph::compute_kinematics(b.p, cells, k, params(b.h, b.dx));
  // Rigid motion: the SPH strain rate is not exactly zero on a jittered set, but the
  // symmetric part of L and the density rate are both linear in omega: check they vanish for
  // pure translation and that the antisymmetric part carries the spin in the interior.
  double worst_sym = 0;
  for (size_t i = 0; i < b.p.size(); ++i) {
    if (b.p.x[i] < 0.2 || b.p.x[i] > 1.0 || b.p.y[i] < 0.2 || b.p.y[i] > 1.0) continue;
    const double spin = 0.5 * (b.p.lyx[i] - b.p.lxy[i]);
    EXPECT_NEAR(spin, omega, 0.1 * omega);
    worst_sym = std::max(worst_sym, std::abs(0.5 * (b.p.lxy[i] + b.p.lyx[i])));
  }
  EXPECT_LT(worst_sym, 0.1 * omega);
  for (size_t i = 0; i < b.p.size(); ++i) {
    b.p.vx[i] = ux;
    b.p.vy[i] = -0.2;
  }
  sph::compute_kinematics(b.p, cells, k, params(b.h, b.dx));
  for (size_t i = 0; i < b.p.size(); ++i) {
    EXPECT_EQ(b.p.drho[i], 0.0);
    EXPECT_EQ(b.p.lxx[i], 0.0);
  }
}

// Cundall's local damping, by hand: under a uniform stress the interior pair sums vanish and a
// uniform velocity field gives no viscosity, so the unbalanced force per unit mass is gravity,
// f = (0, -g). The damping takes alpha |f| sign(v) per component:
//   moving down (v_y < 0, with f):   a_y = -g - alpha g (-1) = -(1 - alpha) g
//   moving up   (v_y > 0, against f): a_y = -(1 + alpha) g
//   at rest     (v_y = 0):            a_y = -g
// and a_x stays at the (zero) pair sum whatever v_x.
TEST(Momentum, LocalDampingTakesAlphaOfTheUnbalancedForceAgainstTheMotion) {
  const double g = 9.81, alpha = 0.8;
  for (const double vy : {-1.0, 1.0, 0.0}) {
    Block b(0.0, 1);
    for (size_t i = 0; i < b.p.size(); ++i) {
      b.p.sxx[i] = -2e4;
      b.p.syy[i] = -5e4;
      b.p.sxy[i] = 1e4;
      b.p.vx[i] = 0.5;
      b.p.vy[i] = vy;
    }
    sph::CellList cells(-0.1, 1.4, -0.1, 1.4, 2 * b.h);
    cells.sort(b.p);
    sph::WendlandC2 k(b.h);
    sph::StressOverRho2 A;
    A.compute(b.p, 0.0);
    sph::InteractionParams prm = params(b.h, b.dx);
    prm.gy = -g;
    prm.local_damping = alpha;
    sph::compute_acceleration(b.p, cells, k, prm, A);
    const double expected = vy < 0.0 ? -(1.0 - alpha) * g : vy > 0.0 ? -(1.0 + alpha) * g : -g;
    const double lo = 2 * b.h, hi = b.n * b.dx - 2 * b.h;
    double worst = 0.0, worst_x = 0.0;
    size_t interior = 0;
    for (size_t i = 0; i < b.p.size(); ++i) {
      if (!(b.p.x[i] > lo && b.p.x[i] < hi && b.p.y[i] > lo && b.p.y[i] < hi)) continue;
      ++interior;
      worst = std::max(worst, std::abs(b.p.ay[i] - expected));
      worst_x = std::max(worst_x, std::abs(b.p.ax[i]));
    }
    std::printf("v_y = %+.0f: a_y = %.6f expected (%zu interior particles), worst error %.2e, |a_x| <= %.2e\n",
                vy, expected, interior, worst, worst_x);
    ASSERT_GT(interior, 0u);
    EXPECT_LT(worst, 1e-6 * g);
    EXPECT_LT(worst_x, 1e-6 * g);
  }
}

namespace {

// One real particle at height y above a floor of three dummy layers (outward normal -y), at
// rest density, stress-free, with velocity (vx, vy) and plastic state `state`; only the wall's
// dashpot acts (the pairs' own viscosity off). Returns its acceleration.
std::pair<double, double> dashpot_acceleration(double y, double vx, double vy, uint8_t state) {
  const double dx = 0.04, h = 1.2 * dx, rho = 1850.0, m = rho * dx * dx;
  sph::Particles p;
  const size_t i = p.add(sph::Kind::real, 0.0, y, m, rho);
  p.vx[i] = vx;
  p.vy[i] = vy;
  p.state[i] = state;
  for (int k = -6; k <= 6; ++k)
    for (int l = 0; l < 3; ++l) {
      const size_t d = p.add(sph::Kind::dummy, k * dx, -(l + 0.5) * dx, m, rho);
      p.nx[d] = 0.0;
      p.ny[d] = -1.0;
    }
  sph::CellList cells(-0.5, 0.5, -0.5, 0.5, 2 * h);
  cells.sort(p);
  sph::CubicSpline kernel(h);
  sph::InteractionParams prm = params(h, dx);
  prm.alpha = 0.0;
  prm.beta = 0.0;
  prm.alpha_wall = 1.0;
  sph::StressOverRho2 A;
  A.compute(p, 0.0);
  sph::compute_acceleration(p, cells, kernel, prm, A);
  for (size_t j = 0; j < p.size(); ++j)
    if (p.kind[j] == sph::Kind::real) return {p.ax[j], p.ay[j]};
  return {NAN, NAN};
}

}  // namespace

// The wall's dashpot acts on the wall-normal velocity alone, along the normal: a particle
// sliding along the wall feels nothing of it (the flow's basal friction is the material's), one
// moving into or away from it is pushed back or held, and a yielding particle is left to its
// plastic flow.
TEST(Momentum, WallDashpotActsOnTheNormalVelocityOnly) {
  const double y = 0.02;  // dx / 2: the first lattice row
  const auto [sx, sy] = dashpot_acceleration(y, 1.0, 0.0, 0);
  std::printf("sliding at 1 m/s: a = (%.3e, %.3e)\n", sx, sy);
  EXPECT_EQ(sx, 0.0);
  EXPECT_EQ(sy, 0.0);
  const auto [ix, iy] = dashpot_acceleration(y, 0.0, -0.01, 0);
  const auto [ox, oy] = dashpot_acceleration(y, 0.0, 0.01, 0);
  std::printf("into the wall at 0.01 m/s: a = (%.3e, %.3e); away from it: (%.3e, %.3e)\n", ix, iy, ox, oy);
  EXPECT_GT(iy, 0.0);
  EXPECT_LT(oy, 0.0);
  EXPECT_NEAR(iy, -oy, 1e-12 * iy);  // linear in the normal velocity
  EXPECT_LT(std::abs(ix), 1e-12 * iy);  // along the normal (symmetric floor)
  // Sliding and sinking together: the normal part only, the same as sinking alone.
  const auto [cx, cy] = dashpot_acceleration(y, 1.0, -0.01, 0);
  EXPECT_NEAR(cy, iy, 1e-12 * iy);
  EXPECT_LT(std::abs(cx), 1e-12 * iy);
  const auto [px, py] = dashpot_acceleration(y, 0.0, -0.01, 1);
  EXPECT_EQ(px, 0.0);
  EXPECT_EQ(py, 0.0);
}
