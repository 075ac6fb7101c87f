// Code verification of the whole elastic SPH step (neighbours, kinematics, Jaumann update,
// walls, momentum, integration) by manufactured solutions (docs/verification.md, section
// Manufactured body force).
//
// A smooth static displacement u(X) of a block of side L = H = 1 m, elastic, plane strain,
// small strain (|grad u| <= 2e-5, so geometric terms are 1e-5 of the stress), gives the exact
// stress and the body force that holds it:
//   sigma = lambda tr(eps) I + 2 G eps,   eps = (grad u + grad u^T) / 2,
//   b = -div sigma / rho,  (div sigma)_x = (lambda + 2G) u_x,xx + G u_x,yy + (lambda + G) u_y,xy
//                          (div sigma)_y = (lambda + 2G) u_y,yy + G u_y,xx + (lambda + G) u_x,xy.
// The solver starts unstressed at rest, carries b(X) (SphSolver::set_body_force), and is
// driven to its static state with mass-proportional damping at the geostatic stage's critical
// value for 30 P-wave transits H / c_p (the errors change by less than 0.5 % of themselves
// between 30 and 40 transits). The SPH stress of the real particles is compared with sigma at
// their reference positions: relative L2 error (xx, yy and twice xy) over the middle quarter
// (L/4 < x < 3L/4, H/4 < y < 3H/4; at dx = H/10 every particle there has a full support and no
// wall within it) and over all real particles; dx = H/10, H/20, H/40; observed order
// p = log(e1 / e2) / log 2.
//
// Problems (k = pi / L, l = pi / H, s = y / H, U = 5e-6 m):
//  - roller box, four free-slip walls:  u_x = U sin(kx) cos(ly),  u_y = U cos(kx) sin(ly).
//    u_n = 0 and sigma_nt = 0 on every wall; the ghosts' mirror images are the field's own
//    extension (u_n and sigma_nt odd, the rest even), so a particle away from the corners sees
//    the exact field on a full support: the interior checks the scheme, the corners (no
//    diagonal images) the ghosts.
//  - fixed-base block, free-slip sides, free top:
//      u_x = -U k H s (1 - s) sin(kx),  u_y = U s (2 - s) cos(kx);
//    u = 0 on the base, u_x = sigma_xy = 0 on the sides, sigma = 0 on the top (all of eps
//    vanishes at s = 1), and sigma != 0 on the base (sigma_yy = 2 (lambda + 2G) U cos(kx) / H,
//    sigma_xy = -G U k sin(kx)): the dummy stress interpolation with its weight term is used.
#include "elasticity.h"
#include "geostatic_stage.h"
#include "scene.h"
#include "sph_solver.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <functional>

namespace {

constexpr double kH = 1.0, kL = 1.0;                    // block height and width, m
constexpr double kRho = 1850.0, kE = 50e6, kNu = 0.3;   // the paper's Table 1 elastic constants
constexpr double kU = 5e-6;                             // displacement amplitude, m
constexpr double kK = M_PI / kL, kl = M_PI / kH;        // wave numbers, 1/m
constexpr double kTransits = 30.0;                      // static stage length, in H / c_p
const int kSpacings[3] = {10, 20, 40};                  // particles per H

const sph::ElasticModuli kModuli = sph::ElasticModuli::from(kE, kNu, slope::PlaneMode::strain);

// First and second derivatives of u: d = d u_a / d x_b, dd = d^2 u_a / d x_b d x_c.
struct Derivatives {
  double xx, xy, yx, yy;                     // u_x,x  u_x,y  u_y,x  u_y,y
  double x_xx, x_yy, x_xy, y_xx, y_yy, y_xy;  // u_x,xx ... u_y,xy
};

// Roller box: u_x = U sin(kx) cos(ly), u_y = U cos(kx) sin(ly).
Derivatives roller_box_field(double x, double y) {
  const double Sx = std::sin(kK * x), Cx = std::cos(kK * x), Sy = std::sin(kl * y), Cy = std::cos(kl * y);
  return {kU * kK * Cx * Cy,       -kU * kl * Sx * Sy,       -kU * kK * Sx * Sy,
          kU * kl * Cx * Cy,       -kU * kK * kK * Sx * Cy,  -kU * kl * kl * Sx * Cy,
          -kU * kK * kl * Cx * Sy, -kU * kK * kK * Cx * Sy,  -kU * kl * kl * Cx * Sy,
          -kU * kK * kl * Sx * Cy};
}

// Fixed-base block: u_x = -U k H s (1 - s) sin(kx), u_y = U s (2 - s) cos(kx), s = y / H.
Derivatives fixed_base_field(double x, double y) {
  const double s = y / kH, S = std::sin(kK * x), C = std::cos(kK * x);
  return {-kU * kK * kK * kH * s * (1 - s) * C,
          -kU * kK * (1 - 2 * s) * S,
          -kU * kK * s * (2 - s) * S,
          kU * (2 - 2 * s) / kH * C,
          kU * kK * kK * kK * kH * s * (1 - s) * S,
          2 * kU * kK / kH * S,
          -kU * kK * kK * (1 - 2 * s) * C,
          -kU * kK * kK * s * (2 - s) * C,
          -2 * kU / (kH * kH) * C,
          -kU * kK * (2 - 2 * s) / kH * S};
}

using Field = Derivatives (*)(double, double);

// sigma = lambda tr(eps) I + 2 G eps, sigma_zz = lambda tr(eps) (plane strain).
sph::Stress exact_stress(const Derivatives& d) {
  const double tr = d.xx + d.yy, lambda = kModuli.lambda, G = kModuli.G;
  return {lambda * tr + 2 * G * d.xx, lambda * tr + 2 * G * d.yy, G * (d.xy + d.yx), lambda * tr};
}

// b = -div sigma / rho (Navier's form, header comment).
slope::Vec2 body_force(const Derivatives& d) {
  const double lambda = kModuli.lambda, G = kModuli.G, M = lambda + 2 * G;
  const double div_x = M * d.x_xx + G * d.x_yy + (lambda + G) * d.y_xy;
  const double div_y = M * d.y_yy + G * d.y_xx + (lambda + G) * d.x_xy;
  return {-div_x / kRho, -div_y / kRho};
}

// The block [0, L] x [0, H]; walls run counter-clockwise along the polygon (material on
// their left), as the scene reader orients them.
slope::Scene block_scene(bool roller_box, int n, slope::KernelCorrection correction) {
  const slope::WallType base = roller_box ? slope::WallType::free_slip : slope::WallType::fixed;
  slope::Scene s;
  s.name = roller_box ? "manufactured_roller_box" : "manufactured_fixed_base";
  s.polygon = {{0.0, 0.0}, {kL, 0.0}, {kL, kH}, {0.0, kH}};
  s.walls = {{"base", base, {0.0, 0.0}, {kL, 0.0}},
             {"right", slope::WallType::free_slip, {kL, 0.0}, {kL, kH}},
             {"left", slope::WallType::free_slip, {0.0, kH}, {0.0, 0.0}}};
  if (roller_box) s.walls.push_back({"top", slope::WallType::free_slip, {kL, kH}, {0.0, kH}});
  s.gravity = {0.0, 0.0};
  s.plane = slope::PlaneMode::strain;
  s.material.model = slope::MaterialModel::elastic;
  s.material.density = kRho;
  s.material.youngs_modulus = kE;
  s.material.poisson_ratio = kNu;
  s.sph.dx = kH / n;
  s.sph.kernel_correction = correction;
  s.feature_point = {0.5 * kL, kH};
  return s;
}

struct Errors {
  double interior = 0.0, all = 0.0;  // relative L2 errors of the stress
};

// Relative L2 error of (sigma_xx, sigma_yy, sigma_xy) against the exact stress at the
// reference positions, the shear counted twice (the tensor's Frobenius norm).
Errors stress_errors(const sph::Particles& p, Field field) {
  double num_in = 0, den_in = 0, num = 0, den = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != sph::Kind::real) continue;
    const sph::Stress e = exact_stress(field(p.x0[i], p.y0[i]));
    const double dxx = p.sxx[i] - e.xx, dyy = p.syy[i] - e.yy, dxy = p.sxy[i] - e.xy;
    const double err2 = dxx * dxx + dyy * dyy + 2 * dxy * dxy;
    const double ref2 = e.xx * e.xx + e.yy * e.yy + 2 * e.xy * e.xy;
    num += err2;
    den += ref2;
    if (p.x0[i] > 0.25 * kL && p.x0[i] < 0.75 * kL && p.y0[i] > 0.25 * kH && p.y0[i] < 0.75 * kH) {
      num_in += err2;
      den_in += ref2;
    }
  }
  return {std::sqrt(num_in / den_in), std::sqrt(num / den)};
}

struct Study {
  Errors e[3];
  double order_interior[2], order_all[2];
  double seconds = 0.0;
};

// Solves the problem at the three spacings and prints every figure.
Study study(bool roller_box, Field field, slope::KernelCorrection correction) {
  Study st;
  const double start = omp_get_wtime();
  for (int k = 0; k < 3; ++k) {
    const double t0 = omp_get_wtime();
    sph::SphSolver solver(block_scene(roller_box, kSpacings[k], correction));
    solver.setup();
    solver.set_body_force([field](double x, double y) { return body_force(field(x, y)); });
    const double until = kTransits * kH / solver.sound_speed();
    double vmax = 0.0;
    sph::run_stage(solver, {"static", until, solver.critical_damping(), 1.0}, true,
                   [&vmax](const sph::StepDiagnostics& d) { vmax = d.vmax; });
    st.e[k] = stress_errors(solver.particles(), field);
    std::printf("%-11s %-9s dx = H/%-2d %5zu real, %5ld steps: rel. L2 interior %.4e, all %.4e, "
                "final v_max %.1e m/s, %.2f s\n",
                roller_box ? "roller box" : "fixed base", slope::to_string(correction), kSpacings[k],
                solver.real_count(), solver.steps(), st.e[k].interior, st.e[k].all, vmax,
                omp_get_wtime() - t0);
  }
  for (int k = 0; k < 2; ++k) {
    const double r = std::log(double(kSpacings[k + 1]) / kSpacings[k]);
    st.order_interior[k] = std::log(st.e[k].interior / st.e[k + 1].interior) / r;
    st.order_all[k] = std::log(st.e[k].all / st.e[k + 1].all) / r;
  }
  st.seconds = omp_get_wtime() - start;
  std::printf("%-11s %-9s observed order interior %.2f %.2f, all %.2f %.2f (%.1f s)\n",
              roller_box ? "roller box" : "fixed base", slope::to_string(correction),
              st.order_interior[0], st.order_interior[1], st.order_all[0], st.order_all[1],
              st.seconds);
  return st;
}

}  // namespace

// The manufactured load is consistent with the manufactured stress: b = -div sigma / rho with
// div sigma by central differences of exact_stress (step 1e-4 m: truncation error
// (k^2 step^2 / 6) ~ 2e-8 relative, round-off ~ 1e-16 |sigma| / step ~ 1e-12 relative, so 1e-6
// leaves both far below and still catches any wrong term, which is O(1)).
TEST(ManufacturedBodyForce, BodyForceIsMinusTheDivergenceOfTheExactStress) {
  const double step = 1e-4;
  for (const Field field : {roller_box_field, fixed_base_field}) {
    double worst = 0.0, scale = 0.0;
    for (double x = 0.05; x < kL; x += 0.1) {
      for (double y = 0.05; y < kH; y += 0.1) {
        const sph::Stress xp = exact_stress(field(x + step, y)), xm = exact_stress(field(x - step, y));
        const sph::Stress yp = exact_stress(field(x, y + step)), ym = exact_stress(field(x, y - step));
        const double div_x = (xp.xx - xm.xx + yp.xy - ym.xy) / (2 * step);
        const double div_y = (xp.xy - xm.xy + yp.yy - ym.yy) / (2 * step);
        const slope::Vec2 b = body_force(field(x, y));
        worst = std::max(worst, std::hypot(b[0] + div_x / kRho, b[1] + div_y / kRho));
        scale = std::max(scale, std::hypot(b[0], b[1]));
      }
    }
    EXPECT_LT(worst, 1e-6 * scale);
  }
}

// Roller box. Theory: on the lattice interior the corrected passes are exact for quadratic
// fields (test_manufactured_solutions.cpp), so the static error there is O(dx^2); without the
// correction the kernel's gradient moment 0.9908 (docs/sph_method.md) makes L and div sigma
// 0.92 % short, and equilibrium then carries sigma / 0.9908: a floor of 0.93 % that refinement
// cannot remove. The corners miss the diagonal mirror images (ghosts of ghosts are not made):
// an O(1) error on O(dx^2) of the area, O(dx) in L2 over all particles.
TEST(ManufacturedBodyForce, RollerBoxInteriorIsSecondOrderWithTheCorrection) {
  const Study c = study(true, roller_box_field, slope::KernelCorrection::bonet_lok);
  const Study u = study(true, roller_box_field, slope::KernelCorrection::none);
  // Order 2 in theory, measured 1.96 and 1.86 (the finest pair already feels the corners'
  // O(dx) error through the solution's global coupling); 1.5 leaves that margin and is above
  // every order the uncorrected scheme gives (1.69, 1.17: falling towards 0 at its floor).
  for (const double p : c.order_interior) EXPECT_GE(p, 1.5);
  // The floor of 0.93 %, less a quarter for any part of the O(dx^2) error of opposite sign
  // (measured 11.8 %, 3.6 %, 1.6 %: the two add).
  for (const Errors& e : u.e) EXPECT_GT(e.interior, 0.007);
  // O(dx) over all particles (measured 0.92, 0.94 corrected, 0.91, 0.92 uncorrected); 0.7
  // allows for the interior's faster fall mixing into the sum.
  for (const Study* s : {&c, &u})
    for (const double p : s->order_all) EXPECT_GE(p, 0.7);
}

// Fixed base. Theory: the dummy stress is a Shepard average of the real neighbours plus the
// weight term rho_f (g + b_f) . (x_f - x_d) n n (boundary.h), which extrapolates sigma_nn to the
// wall to O(dx) only where the tangential derivatives are small, and extrapolates the shear
// sigma_nt with no correction at all: an O(dx) error of the wall traction, which equilibrium
// carries into the interior; the dummies' zero velocity fixes u on their rows, dx/2 to 5 dx/2
// behind the wall line, another O(dx). Expected: order 1 with or without the correction.
TEST(ManufacturedBodyForce, FixedBaseBlockIsFirstOrder) {
  for (const auto correction : {slope::KernelCorrection::bonet_lok, slope::KernelCorrection::none}) {
    const Study s = study(false, fixed_base_field, correction);
    // Measured 1.17, 0.83 (bonet_lok) and 1.26, 0.93 (none) in the interior; 0.6 is the
    // theory's 1 less the spread of the measured pairs about it (0.17 below, 0.26 above).
    for (const double p : s.order_interior) EXPECT_GE(p, 0.6);
    // Over all particles the base and top rows carry a row-to-row oscillation whose relative
    // size falls slower (measured 0.76, 0.69 and 0.83, 0.67); asserted: it falls at all, at an
    // order of at least 0.4 (an O(1) error on the rows within 2h of a wall would give 0.5).
    for (const double p : s.order_all) EXPECT_GE(p, 0.4);
    // The weight term must use the local load g + b: with the scene's gravity alone (here 0)
    // the coarsest error was 0.33 (bonet_lok) and 0.365 (none) in the interior; with it 0.084
    // and 0.097. 0.15 lies between with a margin of half the measured value each way.
    EXPECT_LT(s.e[0].interior, 0.15);
  }
}
