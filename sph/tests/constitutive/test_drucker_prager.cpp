// Unit tests of the Drucker-Prager return mapping (sph/src/constitutive/drucker_prager.h, docs/drucker_prager.md).
//
// Golden values are computed by hand in the comments. Reference material unless a test says
// otherwise:
//   alpha_phi = 0.2, k_c = 1e5 Pa, alpha_psi = 0.1 (non-associated),
//   E = 25 MPa, nu = 0.25: G = E / (2 (1 + nu)) = 1e7 Pa, K = E / (3 (1 - 2 nu)) = 5e7/3 Pa,
//   9 K = 1.5e8, 3 K = 5e7;  G + 9 K alpha_phi alpha_psi = 1e7 + 1.5e8 * 0.02 = 1.3e7 Pa.
//   apex: I1 = k_c / alpha_phi = 5e5 Pa (p = 5e5/3).
// Tolerances: hand values are exact fractions; the code evaluates them with a few roundings on
// numbers of size <= 2e6 Pa, so 1e-12 relative (a few thousand ulps) is generous yet fails on
// any wrong term. The surface tolerance is the brief's 1e-9 of k_c + |alpha_phi I1| + sqrt(J2).
#include "drucker_prager.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using sph::DruckerPrager;
using sph::PlasticState;
using sph::Stress;

constexpr double kPi = 3.14159265358979323846;

slope::DruckerPragerConstants constants(double alpha_phi, double k_c, double alpha_psi) {
  slope::DruckerPragerConstants k;
  k.alpha_phi = alpha_phi;
  k.k_c = k_c;
  k.alpha_psi = alpha_psi;
  return k;
}

sph::ElasticModuli moduli(slope::PlaneMode plane = slope::PlaneMode::strain) {
  return sph::ElasticModuli::from(25e6, 0.25, plane);  // G = 1e7, K = 5e7/3
}

Stress stress(double xx, double yy, double xy, double zz) {
  Stress s;
  s.xx = xx;
  s.yy = yy;
  s.xy = xy;
  s.zz = zz;
  return s;
}

// Surface tolerance of the brief: 1e-9 relative to k_c + |alpha_phi I1| + sqrt(J2).
double surface_tolerance(const DruckerPrager& dp, const Stress& s) {
  return 1e-9 * (dp.k_c() + std::abs(dp.alpha_phi() * sph::first_invariant(s)) +
                 std::sqrt(sph::second_deviatoric_invariant(s)));
}

// In-plane rotation about z by theta: sigma' = R sigma R^T, R = [[c, -s], [s, c]].
Stress rotate(const Stress& a, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return stress(c * c * a.xx - 2.0 * c * s * a.xy + s * s * a.yy,
                s * s * a.xx + 2.0 * c * s * a.xy + c * c * a.yy,
                c * s * (a.xx - a.yy) + (c * c - s * s) * a.xy, a.zz);
}

double magnitude(const Stress& a) {
  return std::abs(a.xx) + std::abs(a.yy) + std::abs(a.zz) + std::abs(a.xy);
}

void expect_stress_near(const Stress& got, const Stress& want, double tol) {
  EXPECT_NEAR(got.xx, want.xx, tol);
  EXPECT_NEAR(got.yy, want.yy, tol);
  EXPECT_NEAR(got.xy, want.xy, tol);
  EXPECT_NEAR(got.zz, want.zz, tol);
}

// ---------------------------------------------------------------------------------------------
// Invariants and yield function.

TEST(DruckerPragerInvariants, HandValues) {
  // A = (xx, yy, xy, zz) = (-100, -200, 50, -150) kPa.
  //   I1 = -450e3. p = -150e3, s = (50e3, -50e3, xy 50e3, zz 0):
  //   J2 = 1/2 (50e3^2 + 50e3^2 + 0) + 50e3^2 = 2.5e9 + 2.5e9 = 5e9.
  //   f = sqrt(5e9) + 0.2 (-450e3) - 1e5 = 70710.678118654752 - 190000 = -119289.32188134525.
  const Stress a = stress(-100e3, -200e3, 50e3, -150e3);
  EXPECT_DOUBLE_EQ(sph::first_invariant(a), -450e3);
  EXPECT_NEAR(sph::second_deviatoric_invariant(a), 5e9, 5e9 * 1e-14);
  EXPECT_NEAR(sph::yield_function(a, 0.2, 1e5), -119289.32188134525, 1e-8);
  // g = sqrt(J2) + alpha_psi I1 = 70710.678118654752 - 45000.
  EXPECT_NEAR(sph::plastic_potential(a, 0.1), 25710.678118654752, 1e-8);

  // Uniaxial tension xx = 300e3: I1 = 300e3, s = (200e3, -100e3, -100e3),
  //   J2 = 1/2 (4e10 + 1e10 + 1e10) = 3e10, sqrt = 173205.08075688772;
  //   f = 173205.08075688772 + 60e3 - 1e5 = 133205.08075688772.
  const Stress u = stress(300e3, 0.0, 0.0, 0.0);
  EXPECT_NEAR(sph::second_deviatoric_invariant(u), 3e10, 3e10 * 1e-14);
  EXPECT_NEAR(sph::yield_function(u, 0.2, 1e5), 133205.08075688772, 1e-8);

  // Pure shear xy = tau (the shear counted twice in s:s): J2 = tau^2.
  const Stress t = stress(0.0, 0.0, 300e3, 0.0);
  EXPECT_NEAR(sph::second_deviatoric_invariant(t), 9e10, 9e10 * 1e-14);
  EXPECT_NEAR(sph::yield_function(t, 0.2, 1e5), 2e5, 1e-9);

  // Hydrostatic: J2 = 0 exactly.
  EXPECT_EQ(sph::second_deviatoric_invariant(stress(-7e5, -7e5, 0.0, -7e5)), 0.0);
}

// ---------------------------------------------------------------------------------------------
// Return mapping, hand values.

TEST(DruckerPragerReturn, InsideIsUnchanged) {
  const DruckerPrager dp(constants(0.2, 1e5, 0.1), moduli());
  const Stress a = stress(-100e3, -200e3, 50e3, -150e3);  // f = -119289 Pa (above)
  const auto r = dp.update(a);
  EXPECT_EQ(r.state, PlasticState::elastic);
  EXPECT_FALSE(sph::is_plastic(r.state));
  EXPECT_EQ(r.stress.xx, a.xx);
  EXPECT_EQ(r.stress.yy, a.yy);
  EXPECT_EQ(r.stress.xy, a.xy);
  EXPECT_EQ(r.stress.zz, a.zz);
  EXPECT_EQ(r.dlambda, 0.0);
  EXPECT_EQ(r.d_eq_plastic_strain, 0.0);
}

TEST(DruckerPragerReturn, BeyondConePureShearNonAssociated) {
  // B = (p, p, tau, p), p = -150e3, tau = 300e3: I1 = -450e3, sqrt(J2) = 300e3,
  //   f = 300e3 - 90e3 - 1e5 = 110e3,  dlambda = 110e3 / 1.3e7 = 11/1300.
  //   G dlambda = 1.1e6/13,  sqrt(J2) -> 300e3 - 1.1e6/13 = 2.8e6/13 = 215384.615...
  //   3 K alpha_psi dlambda = 5e6 * 11/1300 = 5.5e5/13 (each normal), p -> -150e3 - 5.5e5/13
  //     = -2.5e6/13 = -192307.69..., I1 -> -7.5e6/13.
  //   check: f = 2.8e6/13 + 0.2 (-7.5e6/13) - 1.3e6/13 = (2.8 - 1.5 - 1.3) e6/13 = 0.
  //   d_eq = dlambda / sqrt(3).
  // With alpha_phi instead of alpha_psi in the volumetric term p would be -150e3 - 1.1e6/13.
  const DruckerPrager dp(constants(0.2, 1e5, 0.1), moduli());
  const auto r = dp.update(stress(-150e3, -150e3, 300e3, -150e3));
  EXPECT_EQ(r.state, PlasticState::shear);
  EXPECT_TRUE(sph::is_plastic(r.state));
  EXPECT_NEAR(r.dlambda, 11.0 / 1300.0, 1e-15);
  const double tol = 1e-12 * 1e6;
  expect_stress_near(r.stress, stress(-2.5e6 / 13, -2.5e6 / 13, 2.8e6 / 13, -2.5e6 / 13), tol);
  EXPECT_NEAR(r.d_eq_plastic_strain, 11.0 / 1300.0 / std::sqrt(3.0), 1e-15);
  EXPECT_LE(std::abs(dp.yield(r.stress)), surface_tolerance(dp, r.stress));
}

TEST(DruckerPragerReturn, BeyondConeDiagonalDeviator) {
  // C = B rotated by -45 degrees: (150e3, -450e3, 0, -150e3). p = -150e3, s = (3e5, -3e5, 0, 0),
  //   sqrt(J2) = 3e5, same f = 110e3 and dlambda = 11/1300.
  //   s scale beta = 1 - (1.1e6/13)/3e5 = 1 - 11/39 = 28/39, s_xx -> 3e5 * 28/39 = 8.4e6/39;
  //   p -> -2.5e6/13 = -7.5e6/39.
  //   xx = (-7.5 + 8.4)e6/39 = 0.9e6/39, yy = (-7.5 - 8.4)e6/39 = -15.9e6/39, zz = -7.5e6/39.
  const DruckerPrager dp(constants(0.2, 1e5, 0.1), moduli());
  const auto r = dp.update(stress(150e3, -450e3, 0.0, -150e3));
  EXPECT_EQ(r.state, PlasticState::shear);
  EXPECT_NEAR(r.dlambda, 11.0 / 1300.0, 1e-15);
  expect_stress_near(r.stress, stress(0.9e6 / 39, -15.9e6 / 39, 0.0, -7.5e6 / 39), 1e-6);
}

TEST(DruckerPragerReturn, BeyondConeDilatancyZero) {
  // alpha_psi = 0: dlambda = f / G = 110e3 / 1e7 = 0.011; tau -> 300e3 - 1e7 * 0.011 = 190e3;
  // normals unchanged (no volumetric plastic strain). f = 190e3 - 90e3 - 1e5 = 0.
  const DruckerPrager dp(constants(0.2, 1e5, 0.0), moduli());
  const auto r = dp.update(stress(-150e3, -150e3, 300e3, -150e3));
  EXPECT_EQ(r.state, PlasticState::shear);
  EXPECT_NEAR(r.dlambda, 0.011, 1e-15);
  expect_stress_near(r.stress, stress(-150e3, -150e3, 190e3, -150e3), 1e-6);
  EXPECT_NEAR(r.d_eq_plastic_strain, 0.011 / std::sqrt(3.0), 1e-15);
  EXPECT_EQ(r.d_opening_strain, 0.0);  // the shear branch opens nothing
}

TEST(DruckerPragerReturn, BeyondApexGoesToApex) {
  // D = (6e5, 6e5, 1e4, 6e5): I1 = 1.8e6, sqrt(J2) = 1e4, f = 1e4 + 3.6e5 - 1e5 = 2.7e5,
  //   dlambda = 2.7e5 / 1.3e7 = 27/1300; G dlambda = 207692 > 1e4 (the deviator would flip),
  //   corrected I1 = 1.8e6 - 1.5e7 * 27/1300 = 1.488e6 > k_c/alpha_phi = 5e5: tension.
  //   Shift I1 to 5e5, deviator scaled by (k_c - alpha_phi I1)/sqrt(J2) = 0: the apex,
  //   sigma = (5e5/3) delta, xy = 0.
  //   d_eq = sqrt(J2_tr) / (sqrt(3) G) = 1e4 / (sqrt(3) 1e7) = 1e-3 / sqrt(3).
  const DruckerPrager dp(constants(0.2, 1e5, 0.1), moduli());
  const auto r = dp.update(stress(6e5, 6e5, 1e4, 6e5));
  EXPECT_EQ(r.state, PlasticState::tension);
  EXPECT_TRUE(sph::is_plastic(r.state));
  expect_stress_near(r.stress, stress(5e5 / 3, 5e5 / 3, 0.0, 5e5 / 3), 1e-9);
  EXPECT_NEAR(r.dlambda, 27.0 / 1300.0, 1e-15);
  EXPECT_NEAR(r.d_eq_plastic_strain, 1e-3 / std::sqrt(3.0), 1e-15);
  EXPECT_LE(std::abs(dp.yield(r.stress)), surface_tolerance(dp, r.stress));
  // Opening strain (p_c - p_apex) / K, K = 1.5e8 / 9 (9 K alpha_psi = 1.5e7 above):
  //   p_c = I1_c / 3, I1_c = 1.8e6 - 1.5e7 * 27/1300, p_apex = 5e5 / 3:
  //   (I1_c - 5e5) / 3 * 9 / 1.5e8 = (1.3e6 - 1.5e7 * 27/1300) * 2e-8 = 0.0197692...
  EXPECT_NEAR(r.d_opening_strain, (1.3e6 - 1.5e7 * 27.0 / 1300.0) * 2e-8, 1e-15);

  // Pure hydrostatic tension (J2 = 0): I1 = 9e5, f = 0.2 * 9e5 - 1e5 = 8e4 > 0; apex again, no
  // plastic shear strain (the deviator was already zero).
  const auto h = dp.update(stress(3e5, 3e5, 0.0, 3e5));
  EXPECT_EQ(h.state, PlasticState::tension);
  expect_stress_near(h.stress, stress(5e5 / 3, 5e5 / 3, 0.0, 5e5 / 3), 1e-9);
  EXPECT_EQ(h.d_eq_plastic_strain, 0.0);
  // p_c = 3e5 - 3 K alpha_psi dlambda = 3e5 - 5e6 * 8e4 / 1.3e7 = 3e5 - 4e5 / 13;
  // opening (p_c - 5e5 / 3) * 9 / 1.5e8 = (3.9e6 - 4e5 - 2.1666...e6) / 13 * 6e-8.
  EXPECT_NEAR(h.d_opening_strain, (3e5 - 4e5 / 13.0 - 5e5 / 3.0) * 9.0 / 1.5e8, 1e-15);
  EXPECT_GT(h.d_opening_strain, 0.0);
}

TEST(DruckerPragerReturn, TensileTrialWhoseCorrectionLandsOnTheCone) {
  // The apex test is made on the corrected stress. E = (2e5, 2e5, 1e6, 2e5): I1 = 6e5 is beyond
  // the apex (5e5), but f = 1e6 + 1.2e5 - 1e5 = 1.02e6, dlambda = 1.02e6 / 1.3e7 = 102/1300,
  //   G dlambda = 1.02e7/13 < 1e6 (no flip), I1 -> 6e5 - 1.5e7 * 102/1300 = -7.5e6/13 (p =
  //   -2.5e6/13), tau -> 1e6 - 1.02e7/13 = 2.8e6/13: on the cone, state shear. E lies on the
  //   same flow line as B (trial - sigma parallel to G s/sqrt(J2) + 3 K alpha_psi delta) and
  //   returns to the same point.
  const DruckerPrager dp(constants(0.2, 1e5, 0.1), moduli());
  const auto r = dp.update(stress(2e5, 2e5, 1e6, 2e5));
  EXPECT_EQ(r.state, PlasticState::shear);
  EXPECT_NEAR(r.dlambda, 102.0 / 1300.0, 1e-15);
  expect_stress_near(r.stress, stress(-2.5e6 / 13, -2.5e6 / 13, 2.8e6 / 13, -2.5e6 / 13), 1e-6);
}

TEST(DruckerPragerReturn, Cohesionless) {
  // k_c = 0, alpha_phi = 0.2, alpha_psi = 0: the apex is the origin.
  const DruckerPrager dp(constants(0.2, 0.0, 0.0), moduli());
  // Any tension goes to zero stress: (1e5, 1e5, 0, 1e5), f = 0.2 * 3e5 = 6e4 > 0.
  const auto t = dp.update(stress(1e5, 1e5, 0.0, 1e5));
  EXPECT_EQ(t.state, PlasticState::tension);
  expect_stress_near(t.stress, stress(0.0, 0.0, 0.0, 0.0), 1e-12);
  // Confined shear B: f = 300e3 - 90e3 = 210e3, dlambda = 0.021, tau -> 90e3, normals stay.
  const auto s = dp.update(stress(-150e3, -150e3, 300e3, -150e3));
  EXPECT_EQ(s.state, PlasticState::shear);
  EXPECT_NEAR(s.dlambda, 0.021, 1e-15);
  expect_stress_near(s.stress, stress(-150e3, -150e3, 90e3, -150e3), 1e-6);
  // On the surface exactly (tau = 90e3): f = 0, no flow.
  const Stress on = stress(-150e3, -150e3, 90e3, -150e3);
  EXPECT_EQ(dp.update(on).state, PlasticState::elastic);
}

TEST(DruckerPragerReturn, FrictionlessVonMises) {
  // alpha_phi = 0 (phi = 0): no apex, no division by alpha_phi, I1 does not matter.
  // (1e9, 1e9, 3e5, 1e9): f = 3e5 - 1e5 = 2e5; dlambda = 2e5 / G = 0.02; tau -> 1e5.
  const DruckerPrager vm(constants(0.0, 1e5, 0.0), moduli());
  const auto r = vm.update(stress(1e9, 1e9, 3e5, 1e9));
  EXPECT_EQ(r.state, PlasticState::shear);
  EXPECT_NEAR(r.dlambda, 0.02, 1e-15);
  expect_stress_near(r.stress, stress(1e9, 1e9, 1e5, 1e9), 1e-6);
  // alpha_psi = 0.1 with alpha_phi = 0: denominator G, dlambda = 0.02 still, normals drop by
  // 3 K alpha_psi dlambda = 5e6 * 0.02 = 1e5.
  const DruckerPrager vmd(constants(0.0, 1e5, 0.1), moduli());
  const auto d = vmd.update(stress(-2e5, -2e5, 3e5, -2e5));
  EXPECT_NEAR(d.dlambda, 0.02, 1e-15);
  expect_stress_near(d.stress, stress(-3e5, -3e5, 1e5, -3e5), 1e-6);
}

TEST(DruckerPragerReturn, PlaneStressSetsZzToZero) {
  // Plane stress trial (0, 0, 3e5, 0): I1 = 0, f = 3e5 - 1e5 = 2e5, dlambda = 2e5/1.3e7 = 2/130.
  //   3D return: p -> -5e6 * 2/130 = -1e6/13, tau -> 3e5 - 1e7 * 2/130 = 1.9e6/13; then zz = 0.
  const DruckerPrager ps(constants(0.2, 1e5, 0.1), moduli(slope::PlaneMode::stress));
  const auto r = ps.update(stress(0.0, 0.0, 3e5, 0.0));
  EXPECT_EQ(r.state, PlasticState::shear);
  EXPECT_NEAR(r.dlambda, 2.0 / 130.0, 1e-15);
  expect_stress_near(r.stress, stress(-1e6 / 13, -1e6 / 13, 1.9e6 / 13, 0.0), 1e-6);
  EXPECT_EQ(r.stress.zz, 0.0);

  // The in-plane components are those of the plane-strain (3D) return of the same trial.
  const DruckerPrager pe(constants(0.2, 1e5, 0.1), moduli(slope::PlaneMode::strain));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1e6, 5e5);
  for (int i = 0; i < 1000; ++i) {
    const Stress t = stress(u(rng), u(rng), u(rng), 0.0);
    const auto a = ps.update(t), b = pe.update(t);
    EXPECT_EQ(a.state, b.state);
    EXPECT_EQ(a.stress.xx, b.stress.xx);
    EXPECT_EQ(a.stress.yy, b.stress.yy);
    EXPECT_EQ(a.stress.xy, b.stress.xy);
    EXPECT_EQ(a.stress.zz, 0.0);
  }
}

// ---------------------------------------------------------------------------------------------
// Properties over random trials.

struct SweepCase {
  const char* name;
  double alpha_phi, k_c, alpha_psi;
};

TEST(DruckerPragerSweep, ReturnedStressOnSurfaceAndAlongFlowDirection) {
  const SweepCase cases[] = {{"reference", 0.2, 1e5, 0.1},  {"associated", 0.2, 1e5, 0.2},
                             {"psi0", 0.2, 1e5, 0.0},       {"cohesionless", 0.25, 0.0, 0.05},
                             {"von_mises", 0.0, 1e5, 0.0}};
  const auto m = moduli();
  std::mt19937_64 rng(20240611);
  // Trials p delta + q s_hat: p uniform, sqrt(J2) = q log-uniform over 1e3..2e6 Pa, s_hat a
  // random unit deviator, so that every branch (inside, cone, apex) is well sampled.
  std::uniform_real_distribution<double> mean(-1e6, 1e6), logq(3.0, 6.3), d(-1.0, 1.0);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const DruckerPrager dp(constants(c.alpha_phi, c.k_c, c.alpha_psi), m);
    int count[3] = {0, 0, 0};
    for (int i = 0; i < 20000; ++i) {
      Stress dev = stress(d(rng), d(rng), d(rng), 0.0);
      dev.zz = -(dev.xx + dev.yy);
      const double k = std::pow(10.0, logq(rng)) / std::sqrt(sph::second_deviatoric_invariant(dev));
      const double pm = mean(rng);
      const Stress t = stress(pm + k * dev.xx, pm + k * dev.yy, k * dev.xy, pm + k * dev.zz);
      const auto r = dp.update(t);
      ++count[static_cast<int>(r.state)];
      if (r.state == PlasticState::elastic) {
        ASSERT_LE(dp.yield(t), 0.0);
        ASSERT_EQ(r.stress.xx, t.xx);
        ASSERT_EQ(r.stress.yy, t.yy);
        ASSERT_EQ(r.stress.xy, t.xy);
        ASSERT_EQ(r.stress.zz, t.zz);
        continue;
      }
      ASSERT_GT(dp.yield(t), 0.0);
      ASSERT_LE(std::abs(dp.yield(r.stress)), surface_tolerance(dp, r.stress));
      ASSERT_GT(r.dlambda, 0.0);
      ASSERT_GE(r.d_eq_plastic_strain, 0.0);
      const double i1t = sph::first_invariant(t), i1r = sph::first_invariant(r.stress);
      const double qt = std::sqrt(sph::second_deviatoric_invariant(t));
      const double qr = std::sqrt(sph::second_deviatoric_invariant(r.stress));
      const double scale = magnitude(t);
      if (r.state == PlasticState::shear) {
        // trial - sigma = dlambda (G s/sqrt(J2) + 3 K alpha_psi delta):
        //   sqrt(J2) drops by G dlambda, I1 by 9 K alpha_psi dlambda, s keeps its direction.
        ASSERT_NEAR(qt - qr, m.G * r.dlambda, 1e-12 * scale);
        ASSERT_NEAR(i1t - i1r, 9.0 * m.K * c.alpha_psi * r.dlambda, 1e-12 * scale);
        ASSERT_NEAR(r.d_eq_plastic_strain, r.dlambda / std::sqrt(3.0), 1e-12 * r.dlambda);
        const double beta = qt > 0.0 ? qr / qt : 0.0;
        const double pt = i1t / 3.0, pr = i1r / 3.0;
        ASSERT_NEAR(r.stress.xx - pr, beta * (t.xx - pt), 1e-12 * scale);
        ASSERT_NEAR(r.stress.yy - pr, beta * (t.yy - pt), 1e-12 * scale);
        ASSERT_NEAR(r.stress.zz - pr, beta * (t.zz - pt), 1e-12 * scale);
        ASSERT_NEAR(r.stress.xy, beta * t.xy, 1e-12 * scale);
        ASSERT_GE(c.k_c - c.alpha_phi * i1r, -1e-12 * scale);  // not beyond the apex
      } else {
        // Apex: sigma = k_c / (3 alpha_phi) delta; deviatoric plastic strain sqrt(J2_tr)/(sqrt3 G).
        ASSERT_GT(c.alpha_phi, 0.0);
        const double pa = c.k_c / (3.0 * c.alpha_phi);
        ASSERT_NEAR(r.stress.xx, pa, 1e-12 * scale);
        ASSERT_NEAR(r.stress.yy, pa, 1e-12 * scale);
        ASSERT_NEAR(r.stress.zz, pa, 1e-12 * scale);
        ASSERT_EQ(r.stress.xy, 0.0);
        ASSERT_NEAR(r.d_eq_plastic_strain, qt / (std::sqrt(3.0) * m.G), 1e-12 * qt / m.G);
      }
    }
    // The sweep must exercise every branch (von Mises has no apex).
    EXPECT_GT(count[0], 500);
    EXPECT_GT(count[1], 500);
    if (c.alpha_phi > 0.0) {
      EXPECT_GT(count[2], 500);
    } else {
      EXPECT_EQ(count[2], 0);
    }
  }
}

TEST(DruckerPragerSweep, ElasticBelowYieldIsBitExact) {
  // Trials built inside the cone: deviator of size sqrt(J2) < k_c - alpha_phi I1.
  const DruckerPrager dp(constants(0.2, 1e5, 0.1), moduli());
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> p(-1e6, 4e5), d(-1.0, 1.0), frac(0.0, 0.999);
  for (int i = 0; i < 20000; ++i) {
    const double pm = p(rng);
    const double room = 1e5 - 0.2 * 3.0 * pm;  // k_c - alpha_phi I1 > 0 for pm < 5e5/3
    if (room <= 0.0) continue;
    Stress s = stress(d(rng), d(rng), d(rng), 0.0);
    s.zz = -(s.xx + s.yy);  // deviatoric
    const double scale = frac(rng) * room / std::sqrt(sph::second_deviatoric_invariant(s));
    const Stress t = stress(pm + scale * s.xx, pm + scale * s.yy, scale * s.xy, pm + scale * s.zz);
    if (!(dp.yield(t) < 0.0)) continue;
    const auto r = dp.update(t);
    ASSERT_EQ(r.state, PlasticState::elastic);
    ASSERT_EQ(r.stress.xx, t.xx);
    ASSERT_EQ(r.stress.yy, t.yy);
    ASSERT_EQ(r.stress.xy, t.xy);
    ASSERT_EQ(r.stress.zz, t.zz);
    ASSERT_EQ(r.dlambda, 0.0);
    ASSERT_EQ(r.d_eq_plastic_strain, 0.0);
  }
}

TEST(DruckerPragerSweep, Objectivity) {
  // update(R sigma R^T) = R update(sigma) R^T for in-plane rotations R.
  const DruckerPrager dp(constants(0.2, 1e5, 0.1), moduli());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> normal(-2e6, 1e6), shear(-1e6, 1e6), angle(-kPi, kPi);
  int plastic = 0;
  for (int i = 0; i < 5000; ++i) {
    const Stress t = stress(normal(rng), normal(rng), shear(rng), normal(rng));
    if (std::abs(dp.yield(t)) < 1e-6 * magnitude(t)) continue;  // state decided by rounding
    const double th = angle(rng);
    const auto a = dp.update(rotate(t, th));
    const auto b = dp.update(t);
    ASSERT_EQ(a.state, b.state);
    if (b.state != PlasticState::elastic) ++plastic;
    const double tol = 1e-12 * magnitude(t);
    const Stress rb = rotate(b.stress, th);
    ASSERT_NEAR(a.stress.xx, rb.xx, tol);
    ASSERT_NEAR(a.stress.yy, rb.yy, tol);
    ASSERT_NEAR(a.stress.xy, rb.xy, tol);
    ASSERT_NEAR(a.stress.zz, rb.zz, tol);
    ASSERT_NEAR(a.dlambda, b.dlambda, 1e-12 * (b.dlambda + 1e-6));
  }
  EXPECT_GT(plastic, 1000);
  // The 45-degree hand case: B rotated by -45 degrees is C, and so are their returns.
  const Stress c = rotate(stress(-150e3, -150e3, 300e3, -150e3), -kPi / 4);
  expect_stress_near(c, stress(150e3, -450e3, 0.0, -150e3), 1e-9);
  const auto rb = dp.update(stress(-150e3, -150e3, 300e3, -150e3));
  const auto rc = dp.update(c);
  expect_stress_near(rotate(rb.stress, -kPi / 4), rc.stress, 1e-6);
  expect_stress_near(rc.stress, stress(0.9e6 / 39, -15.9e6 / 39, 0.0, -7.5e6 / 39), 1e-6);
}

// ---------------------------------------------------------------------------------------------
// Strain paths: jaumann_elastic_update + update over many small steps.

TEST(DruckerPragerPath, PureShearSaturatesAtSurface) {
  // Plane strain, psi = 0, isotropic confinement p0 = -2e5 (I1 = -6e5). Pure shear
  // L = diag(r, -r): tr eps = 0, no spin, so I1 stays -6e5 and s = (2 G e, -2 G e, 0, 0) with
  // sqrt(J2) = 2 G e until the surface sqrt(J2) = k_c - alpha_phi I1 = 1e5 + 1.2e5 = 2.2e5,
  // reached at e_y = 2.2e5 / 2e7 = 0.011. Past it every strain increment is plastic:
  // dlambda = 2 de, d_eq = sqrt(2/3 (de^2 + de^2)) = 2 de / sqrt(3); accumulated
  // eps_eq = 2 (e_end - e_y) / sqrt(3).
  const auto m = moduli();
  const DruckerPrager dp(constants(0.2, 1e5, 0.0), m);
  sph::VelocityGradient L;
  L.xx = 1.0;
  L.yy = -1.0;
  const double dt = 1e-5;  // strain step de = 1e-5
  const int steps = 3000;  // e_end = 0.03
  Stress s = stress(-2e5, -2e5, 0.0, -2e5);
  double eps_eq = 0.0;
  for (int n = 1; n <= steps; ++n) {
    const auto r = dp.update(sph::jaumann_elastic_update(s, L, dt, m));
    s = r.stress;
    eps_eq += r.d_eq_plastic_strain;
    ASSERT_LE(dp.yield(s), surface_tolerance(dp, s));
    const double e = n * dt;
    if (e < 0.011 - 2e-6) {
      ASSERT_EQ(r.state, PlasticState::elastic) << n;
    } else if (e > 0.011 + 2e-6) {
      ASSERT_EQ(r.state, PlasticState::shear) << n;
    }
  }
  EXPECT_NEAR(sph::first_invariant(s), -6e5, 1e-9 * 6e5);
  EXPECT_NEAR(std::sqrt(sph::second_deviatoric_invariant(s)), 2.2e5, 1e-9 * 2.2e5);
  EXPECT_NEAR(s.xx, -2e5 + 2.2e5, 1e-6);
  EXPECT_NEAR(s.yy, -2e5 - 2.2e5, 1e-6);
  EXPECT_NEAR(eps_eq, 2.0 * (0.03 - 0.011) / std::sqrt(3.0), 1e-9);
}

TEST(DruckerPragerPath, SimpleShearWithSpin) {
  // Simple shear L_xy = 1 (v_x = y): strain rate xy 1/2 and spin 1/2, isochoric. Plane strain,
  // confinement p0 = -2e5. The Jaumann terms do not change I1 (r_xx + r_yy = 0).
  //  psi = 0: I1 stays -6e5 and sqrt(J2) saturates at k_c - alpha_phi I1 = 2.2e5.
  //  psi > 0: plastic dilatancy 3 alpha_psi dlambda under an isochoric total strain is an
  //   elastic compression: I1 drops by exactly 9 K alpha_psi dlambda in each plastic step, and
  //   the surface follows (sqrt(J2) = k_c - alpha_phi I1 grows).
  const auto m = moduli();
  sph::VelocityGradient L;
  L.xy = 1.0;
  const double dt = 1e-5;
  for (const double psi : {0.0, 0.1}) {
    SCOPED_TRACE(psi);
    const DruckerPrager dp(constants(0.2, 1e5, psi), m);
    Stress s = stress(-2e5, -2e5, 0.0, -2e5);
    double sum_dlambda = 0.0;
    int plastic = 0;
    for (int n = 1; n <= 5000; ++n) {
      const Stress trial = sph::jaumann_elastic_update(s, L, dt, m);
      const auto r = dp.update(trial);
      s = r.stress;
      ASSERT_LE(dp.yield(s), surface_tolerance(dp, s));
      if (r.state != PlasticState::elastic) {
        ASSERT_EQ(r.state, PlasticState::shear);
        ++plastic;
        sum_dlambda += r.dlambda;
        ASSERT_NEAR(sph::first_invariant(trial) - sph::first_invariant(s),
                    9.0 * m.K * psi * r.dlambda, 1e-9 * 6e5);
      }
    }
    ASSERT_GT(plastic, 1000);
    const double i1 = sph::first_invariant(s);
    EXPECT_NEAR(i1, -6e5 - 9.0 * m.K * psi * sum_dlambda, 1e-9 * std::abs(i1));
    EXPECT_NEAR(std::sqrt(sph::second_deviatoric_invariant(s)), 1e5 - 0.2 * i1,
                1e-9 * (1e5 - 0.2 * i1));
    if (psi == 0.0) EXPECT_NEAR(i1, -6e5, 1e-9 * 6e5);
    else EXPECT_LT(i1, -6e5 - 1e4);  // visibly compressed by dilatancy
  }
}

// ---------------------------------------------------------------------------------------------
// Both Mohr-Coulomb fits, with and without strength reduction, psi = 0 and psi > 0.

TEST(DruckerPragerFits, ConstantsAndReturn) {
  // c = 50 kPa, phi = 30 deg. tan 30 = 1/sqrt3, tan^2 = 1/3.
  //  eq14, SRF 1:   alpha_phi = (1/sqrt3)/sqrt(9 + 4) = 1/sqrt(39), k_c = 1.5e5/sqrt(13).
  //  eq14, SRF sqrt3: tan phi_r = 1/3, 9 + 12/9 = 31/3, alpha_phi = (1/3)/sqrt(31/3) = 1/sqrt(93),
  //                 k_c = 3 (5e4/sqrt3)/sqrt(31/3) = 1.5e5/sqrt(31).
  //  psi0, SRF 1:   alpha_phi = sin30/3 = 1/6, k_c = 5e4 cos30 = 2.5e4 sqrt3, alpha_psi = 0.
  //  psi0, SRF sqrt3: sin phi_r = 1/sqrt10, cos phi_r = 3/sqrt10: alpha_phi = 1/(3 sqrt10),
  //                 k_c = (5e4/sqrt3)(3/sqrt10) = 5e4 sqrt(3/10).
  //  psi = 10 deg, eq14: alpha_psi = t/sqrt(9 + 12 t^2), t = tan(10 deg) / SRF.
  const double s3 = std::sqrt(3.0);
  const double t10 = std::tan(10.0 * kPi / 180.0);
  struct Case {
    slope::MohrCoulombFit fit;
    double srf, psi_deg;
    double alpha_phi, k_c, alpha_psi;  // by hand
  };
  const Case cases[] = {
      {slope::MohrCoulombFit::eq14, 1.0, 0.0, 1 / std::sqrt(39.0), 1.5e5 / std::sqrt(13.0), 0.0},
      {slope::MohrCoulombFit::eq14, s3, 0.0, 1 / std::sqrt(93.0), 1.5e5 / std::sqrt(31.0), 0.0},
      {slope::MohrCoulombFit::eq14, 1.0, 10.0, 1 / std::sqrt(39.0), 1.5e5 / std::sqrt(13.0),
       t10 / std::sqrt(9 + 12 * t10 * t10)},
      {slope::MohrCoulombFit::eq14, s3, 10.0, 1 / std::sqrt(93.0), 1.5e5 / std::sqrt(31.0),
       (t10 / s3) / std::sqrt(9 + 12 * t10 * t10 / 3)},
      {slope::MohrCoulombFit::plane_strain_psi0, 1.0, 0.0, 1.0 / 6.0, 2.5e4 * s3, 0.0},
      {slope::MohrCoulombFit::plane_strain_psi0, s3, 0.0, 1 / (3 * std::sqrt(10.0)),
       5e4 * std::sqrt(0.3), 0.0},
      // The psi0 fit ignores a given dilatancy angle (alpha_psi = 0).
      {slope::MohrCoulombFit::plane_strain_psi0, 1.0, 10.0, 1.0 / 6.0, 2.5e4 * s3, 0.0},
  };
  const auto m = moduli();
  for (const auto& c : cases) {
    SCOPED_TRACE(std::string(slope::to_string(c.fit)) + " srf " + std::to_string(c.srf) +
                 " psi " + std::to_string(c.psi_deg));
    slope::Material mat;
    mat.model = slope::MaterialModel::drucker_prager;
    mat.cohesion = 5e4;
    mat.friction_angle = 30.0;
    mat.dilatancy_angle = c.psi_deg;
    mat.fit = c.fit;
    const auto k = slope::drucker_prager_constants(mat, c.srf);
    EXPECT_NEAR(k.alpha_phi, c.alpha_phi, 1e-14);
    EXPECT_NEAR(k.k_c, c.k_c, 1e-14 * c.k_c);
    EXPECT_NEAR(k.alpha_psi, c.alpha_psi, 1e-14);
    const DruckerPrager dp(k, m);

    // Confined shear trial B = (-1.5e5, -1.5e5, 3e5, -1.5e5): I1 = -4.5e5, sqrt(J2) = 3e5.
    // f = 3e5 - 4.5e5 alpha_phi - k_c > 0 for all cases; dlambda = f / (G + 9 K a_phi a_psi);
    // tau -> 3e5 - G dlambda, p -> -1.5e5 - 3 K alpha_psi dlambda.
    const double f = 3e5 - 4.5e5 * c.alpha_phi - c.k_c;
    ASSERT_GT(f, 0.0);
    const double dl = f / (m.G + 9.0 * m.K * c.alpha_phi * c.alpha_psi);
    const double p = -1.5e5 - 3.0 * m.K * c.alpha_psi * dl;
    const auto r = dp.update(stress(-1.5e5, -1.5e5, 3e5, -1.5e5));
    EXPECT_EQ(r.state, PlasticState::shear);
    EXPECT_NEAR(r.dlambda, dl, 1e-12 * dl);
    expect_stress_near(r.stress, stress(p, p, 3e5 - m.G * dl, p), 1e-6);
    EXPECT_LE(std::abs(dp.yield(r.stress)), surface_tolerance(dp, r.stress));
    if (c.alpha_psi == 0.0) {
      EXPECT_EQ(sph::first_invariant(r.stress), -4.5e5);  // no volumetric plastic strain
    } else {
      // Non-associated: the volumetric correction is 9 K alpha_psi dlambda, not alpha_phi.
      const double i1_assoc = -4.5e5 - 9.0 * m.K * c.alpha_phi * dl;
      EXPECT_GT(std::abs(sph::first_invariant(r.stress) - i1_assoc), 1e3);
    }
    // Strength reduction weakens: the reduced surface admits a smaller sqrt(J2) at I1 = -4.5e5.
    if (c.srf > 1.0) {
      EXPECT_LT(3e5 - m.G * dl, 1e5);
    } else {
      EXPECT_GT(3e5 - m.G * dl, 1e5);
    }
  }
}

TEST(DruckerPragerConstruction, RejectsBadInput) {
  EXPECT_THROW(DruckerPrager(constants(-0.1, 1e5, 0.0), moduli()), std::invalid_argument);
  EXPECT_THROW(DruckerPrager(constants(0.2, -1.0, 0.0), moduli()), std::invalid_argument);
  EXPECT_THROW(DruckerPrager(constants(0.2, 1e5, 0.0), sph::ElasticModuli{}), std::invalid_argument);
}

}  // namespace
