// Code verification by manufactured fields: the discrete velocity-gradient / density-rate pass
// and the stress term of the momentum pass (sph/src/operators/interactions.h), applied to
// linear and quadratic fields with known derivatives, at three spacings, on the particles of
// the middle quarter of a unit block (dx = 1/20, 1/40, 1/80; every particle there and every
// neighbour of it has a full support).
//
// What the theory says, and what is asserted:
// - Velocity gradient with the Bonet-Lok correction: sum_j V_j (x_j - x_i) (x) C_i grad W_ij = I
//   by construction, so a linear field gives L exactly (to round-off) on any particle set; a
//   quadratic one leaves the second-moment term sum_j V_j (r (x) r) C_i grad W_ij / 2 : Hess,
//   O(jitter h) on a jittered set (order 1) and zero by symmetry on the lattice, where
//   quadratic fields are exact too and cubic ones converge at order 2.
//   Without the correction even a linear field has an O(1) error on a jittered set (the
//   moment matrix is not I), which does not fall with dx (order 0).
// - Momentum (stress term, Bonet-Lok form (sigma_i/rho_i^2) C_i + (sigma_j/rho_j^2) C_j): where
//   C is the same for all particles of a support (interior of the regular lattice) linear and
//   quadratic stress fields give div sigma / rho exactly and a cubic one converges at order 2;
//   without the correction the lattice's 0.92 % moment deficit remains at every dx. On a
//   jittered set the conservative form keeps a zeroth-order term sigma_i sum_j V_j (C_i + C_j)
//   grad W_ij, O(|sigma| jitter / h), which grows as dx falls; it is printed, not asserted.
// Jitter: +- 10 % of dx in each direction, uniform, from std::mt19937 with a fixed seed.
#include "cell_list.h"
#include "interactions.h"
#include "kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

namespace {

constexpr double kRho = 1850.0;
constexpr double kJitter = 0.1;
constexpr unsigned kSeed = 20240611;
const int kSpacings[3] = {20, 40, 80};  // particles per side of the unit block

struct Grad {
  double xx, xy, yx, yy;  // d f_a / d x_b
};
struct Field {
  std::function<void(double, double, double&, double&)> value;  // (x, y) -> (f_x, f_y)
  std::function<Grad(double, double)> gradient;
};

struct Block {
  sph::Particles p;
  double dx, h;
  sph::CellList cells;
  Block(int n, double jitter)
      : dx(1.0 / n), h(1.2 / n), cells(-0.1, 1.1, -0.1, 1.1, 1.2 / n, 2) {
    std::mt19937 rng(kSeed);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        p.add(sph::Kind::real, (i + 0.5 + u(rng)) * dx, (j + 0.5 + u(rng)) * dx, kRho * dx * dx, kRho);
    cells.sort(p);
  }
  bool measured(size_t i) const {
    return p.x[i] > 0.25 && p.x[i] < 0.75 && p.y[i] > 0.25 && p.y[i] < 0.75;
  }
  sph::InteractionParams params(bool corrected) const {
    sph::InteractionParams prm;
    prm.h = h;
    prm.dx = dx;
    prm.kernel_correction = corrected;
    return prm;
  }
};

// Linear: v = v0 + G x.
const Grad kG{0.3, -0.7, 1.1, 0.2};
Field linear_velocity() {
  return {[](double x, double y, double& fx, double& fy) {
            fx = 0.5 + kG.xx * x + kG.xy * y;
            fy = -0.2 + kG.yx * x + kG.yy * y;
          },
          [](double, double) { return kG; }};
}
// Quadratic: v = (x^2 - x y + 0.3 y^2, 0.2 x^2 + 0.8 x y - 0.4 y^2).
Field quadratic_velocity() {
  return {[](double x, double y, double& fx, double& fy) {
            fx = x * x - x * y + 0.3 * y * y;
            fy = 0.2 * x * x + 0.8 * x * y - 0.4 * y * y;
          },
          [](double x, double y) {
            return Grad{2 * x - y, -x + 0.6 * y, 0.4 * x + 0.8 * y, 0.8 * x - 0.8 * y};
          }};
}

// Cubic: v = (x^3 - x y^2, x^2 y + 0.5 y^3).
Field cubic_velocity() {
  return {[](double x, double y, double& fx, double& fy) {
            fx = x * x * x - x * y * y;
            fy = x * x * y + 0.5 * y * y * y;
          },
          [](double x, double y) {
            return Grad{3 * x * x - y * y, -2 * x * y, 2 * x * y, x * x + 1.5 * y * y};
          }};
}

struct Errors {
  double max_rel = 0.0;   // max over the measured particles of |error| / RMS |exact|
  double rms_rel = 0.0;   // RMS error / RMS exact
};

// L (and d rho/dt = -rho tr L for the uniform density) of a velocity field.
Errors velocity_gradient_errors(int n, double jitter, bool corrected, const Field& f) {
  Block b(n, jitter);
  sph::Particles& p = b.p;
  for (size_t i = 0; i < p.size(); ++i) f.value(p.x[i], p.y[i], p.vx[i], p.vy[i]);
  sph::CubicSpline k(b.h);
  sph::compute_kinematics(p, b.cells, k, b.params(corrected));
  double num = 0, den = 0, worst = 0;
  size_t count = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (!b.measured(i)) continue;
    const Grad g = f.gradient(p.x[i], p.y[i]);
    const double exx = p.lxx[i] - g.xx, exy = p.lxy[i] - g.xy, eyx = p.lyx[i] - g.yx,
                 eyy = p.lyy[i] - g.yy;
    // density rate, scaled to a velocity gradient: d rho/dt / rho + div v
    const double ed = p.drho[i] / kRho + (g.xx + g.yy);
    const double e2 = exx * exx + exy * exy + eyx * eyx + eyy * eyy + ed * ed;
    num += e2;
    den += g.xx * g.xx + g.xy * g.xy + g.yx * g.yx + g.yy * g.yy;
    worst = std::max(worst, e2);
    ++count;
  }
  const double rms_exact = std::sqrt(den / count);
  return {std::sqrt(worst) / rms_exact, std::sqrt(num / count) / rms_exact};
}

// Stress fields: sigma = (sxx, syy, sxy)(x, y), with div sigma.
struct StressField {
  std::function<void(double, double, double&, double&, double&)> value;
  std::function<void(double, double, double&, double&)> divergence;
};
StressField linear_stress() {
  // sigma = s0 + linear, Pa
  return {[](double x, double y, double& sxx, double& syy, double& sxy) {
            sxx = -2e4 + 3e4 * x - 1e4 * y;
            syy = -5e4 + 0.5e4 * x + 4e4 * y;
            sxy = 1e4 - 2e4 * x + 1.5e4 * y;
          },
          [](double, double, double& dx, double& dy) {
            dx = 3e4 + 1.5e4;  // d sxx/dx + d sxy/dy
            dy = -2e4 + 4e4;   // d sxy/dx + d syy/dy
          }};
}
StressField quadratic_stress() {
  return {[](double x, double y, double& sxx, double& syy, double& sxy) {
            sxx = -2e4 + 3e4 * x * x - 1e4 * x * y;
            syy = -5e4 + 2e4 * y * y + 1e4 * x * x;
            sxy = 1e4 * x * y - 0.5e4 * y * y;
          },
          [](double x, double y, double& dx, double& dy) {
            dx = 6e4 * x - 1e4 * y + 1e4 * x - 1e4 * y;
            dy = 1e4 * y + 4e4 * y;
          }};
}

StressField cubic_stress() {
  return {[](double x, double y, double& sxx, double& syy, double& sxy) {
            sxx = -2e4 + 1e4 * x * x * x;
            syy = -5e4 + 2e4 * x * y * y;
            sxy = 1e4 - 1e4 * x * x * y;
          },
          [](double x, double y, double& dx, double& dy) {
            dx = 3e4 * x * x - 1e4 * x * x;
            dy = -2e4 * x * y + 4e4 * x * y;
          }};
}

// a = sum_j m_j [...] grad W (stress term only: no gravity, viscosity or artificial stress)
// against div sigma / rho.
Errors momentum_errors(int n, double jitter, bool corrected, const StressField& f) {
  Block b(n, jitter);
  sph::Particles& p = b.p;
  for (size_t i = 0; i < p.size(); ++i) f.value(p.x[i], p.y[i], p.sxx[i], p.syy[i], p.sxy[i]);
  sph::CubicSpline k(b.h);
  const sph::InteractionParams prm = b.params(corrected);
  sph::compute_kinematics(p, b.cells, k, prm);  // sets C
  sph::StressOverRho2 A;
  A.compute(p, 0.0, prm.kernel_correction);
  sph::compute_acceleration(p, b.cells, k, prm, A);
  double num = 0, den = 0, worst = 0;
  size_t count = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (!b.measured(i)) continue;
    double dx, dy;
    f.divergence(p.x[i], p.y[i], dx, dy);
    const double ex = p.ax[i] - dx / kRho, ey = p.ay[i] - dy / kRho;
    num += ex * ex + ey * ey;
    den += (dx * dx + dy * dy) / (kRho * kRho);
    worst = std::max(worst, ex * ex + ey * ey);
    ++count;
  }
  const double rms_exact = std::sqrt(den / count);
  return {std::sqrt(worst) / rms_exact, std::sqrt(num / count) / rms_exact};
}

// Errors at the three spacings and the observed orders between them.
struct Study {
  Errors e[3];
  double order[2];
};
template <typename F>
Study study(const char* what, F&& errors_at) {
  Study s;
  for (int k = 0; k < 3; ++k) s.e[k] = errors_at(kSpacings[k]);
  for (int k = 0; k < 2; ++k)
    s.order[k] = std::log(s.e[k].rms_rel / s.e[k + 1].rms_rel) /
                 std::log(double(kSpacings[k + 1]) / kSpacings[k]);
  std::printf("%-44s rms rel error %.3e %.3e %.3e (max %.3e %.3e %.3e), order %.2f %.2f\n", what,
              s.e[0].rms_rel, s.e[1].rms_rel, s.e[2].rms_rel, s.e[0].max_rel, s.e[1].max_rel,
              s.e[2].max_rel, s.order[0], s.order[1]);
  return s;
}

}  // namespace

TEST(Manufactured, CorrectedVelocityGradientIsExactForLinearFields) {
  const Study c = study("L, linear v, jittered, bonet_lok", [](int n) {
    return velocity_gradient_errors(n, kJitter, true, linear_velocity());
  });
  for (const Errors& e : c.e) EXPECT_LT(e.max_rel, 1e-10);
  // Not vacuous: uncorrected, the same field has an O(1) error that does not fall with dx.
  const Study u = study("L, linear v, jittered, none", [](int n) {
    return velocity_gradient_errors(n, kJitter, false, linear_velocity());
  });
  for (const Errors& e : u.e) EXPECT_GT(e.max_rel, 1e-3);
}

TEST(Manufactured, CorrectedVelocityGradientConvergesForQuadraticFields) {
  const Study j = study("L, quadratic v, jittered, bonet_lok", [](int n) {
    return velocity_gradient_errors(n, kJitter, true, quadratic_velocity());
  });
  for (const double p : j.order) EXPECT_GE(p, 0.9);
  EXPECT_LT(j.e[2].rms_rel, j.e[0].rms_rel);
  study("L, quadratic v, jittered, none", [](int n) {
    return velocity_gradient_errors(n, kJitter, false, quadratic_velocity());
  });
}

TEST(Manufactured, CorrectedVelocityGradientOnTheLatticeIsSecondOrder) {
  // Lattice: the odd moments of the support vanish by symmetry, so quadratic fields are exact
  // too and cubic fields converge at order 2.
  const Study q = study("L, quadratic v, lattice, bonet_lok", [](int n) {
    return velocity_gradient_errors(n, 0.0, true, quadratic_velocity());
  });
  for (const Errors& e : q.e) EXPECT_LT(e.max_rel, 1e-10);
  const Study c = study("L, cubic v, lattice, bonet_lok", [](int n) {
    return velocity_gradient_errors(n, 0.0, true, cubic_velocity());
  });
  for (const double p : c.order) EXPECT_GE(p, 1.8);
  study("L, cubic v, lattice, none", [](int n) {
    return velocity_gradient_errors(n, 0.0, false, cubic_velocity());
  });
}

TEST(Manufactured, CorrectedMomentumIsExactForLinearStressOnTheLattice) {
  const Study c = study("div sigma, linear, lattice, bonet_lok", [](int n) {
    return momentum_errors(n, 0.0, true, linear_stress());
  });
  for (const Errors& e : c.e) EXPECT_LT(e.max_rel, 1e-10);
  const Study u = study("div sigma, linear, lattice, none", [](int n) {
    return momentum_errors(n, 0.0, false, linear_stress());
  });
  for (const Errors& e : u.e) EXPECT_NEAR(e.rms_rel, 1.0 - 0.9908, 2e-4);  // the moment deficit
}

TEST(Manufactured, CorrectedMomentumOnTheLatticeIsSecondOrder) {
  // As for L: quadratic stress exact by symmetry, cubic stress at order 2.
  const Study q = study("div sigma, quadratic, lattice, bonet_lok", [](int n) {
    return momentum_errors(n, 0.0, true, quadratic_stress());
  });
  for (const Errors& e : q.e) EXPECT_LT(e.max_rel, 1e-10);
  const Study c = study("div sigma, cubic, lattice, bonet_lok", [](int n) {
    return momentum_errors(n, 0.0, true, cubic_stress());
  });
  for (const double p : c.order) EXPECT_GE(p, 1.8);
  study("div sigma, quadratic, lattice, none", [](int n) {
    return momentum_errors(n, 0.0, false, quadratic_stress());
  });
  study("div sigma, cubic, lattice, none", [](int n) {
    return momentum_errors(n, 0.0, false, cubic_stress());
  });
}

TEST(Manufactured, MomentumOnAJitteredSetIsReportedNotAsserted) {
  // The conservative (pairwise antisymmetric) form is not linear-exact on a disordered set,
  // corrected or not (header comment); print the figures.
  study("div sigma, linear, jittered, bonet_lok",
        [](int n) { return momentum_errors(n, kJitter, true, linear_stress()); });
  study("div sigma, linear, jittered, none",
        [](int n) { return momentum_errors(n, kJitter, false, linear_stress()); });
  study("div sigma, quadratic, jittered, bonet_lok",
        [](int n) { return momentum_errors(n, kJitter, true, quadratic_stress()); });
  SUCCEED();
}
