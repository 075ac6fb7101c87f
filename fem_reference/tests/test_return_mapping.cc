// Single-Gauss-point checks of the Drucker-Prager update of the FEM reference (constitutive.h)
// against values computed by hand (GoogleTest; every measured figure is printed with its
// expected value and tolerance).
//
// Material: E = 1e5 Pa, nu = 0.3 -> K = 83333.33 Pa, G = 38461.54 Pa; alpha_phi = 0.1,
// k_c = 10 Pa; alpha_psi = 0 (psi = 0) and 0.05.
// Trial stress (xx, yy, zz, xy) = (-100, -50, -30, 20): I1 = -180, s = (-40, 10, 30; 20),
// J2 = (1600 + 100 + 900)/2 + 20^2 = 1700, f = sqrt(1700) - 18 - 10 = 13.231056.
// alpha_psi = 0:    d_lambda = f / G = 3.4400746e-4, sqrt(J2) -> 28, I1 stays -180,
//                   sigma = (-87.163990, -53.209002, -39.627007; 13.581995).
// alpha_psi = 0.05: d_lambda = f / (G + 9 K 0.1 0.05) = 3.1344644e-4, sqrt(J2) -> 29.175424,
//                   I1 -> -191.754241, sigma = (-92.222399, -56.842001, -42.689841; 14.152159).
// Apex: trial (50, 40, 30; 0): I1 = 120 > k_c/alpha_phi = 100 -> sigma = 33.333333 (1, 1, 1; 0).
#include "constitutive.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace slope::fem;

namespace {

// EXPECT_NEAR that also prints the figure.
void expect_near(const char* what, double measured, double expected, double tol) {
  const double err = std::abs(measured - expected);
  std::printf("%-48s measured %+.9e expected %+.9e |err| %.2e tol %.1e\n", what, measured, expected, err, tol);
  EXPECT_NEAR(measured, expected, tol) << what;
}

const char* name(ReturnType t) {
  switch (t) {
    case ReturnType::elastic: return "elastic";
    case ReturnType::smooth_cone: return "smooth_cone";
    case ReturnType::apex: return "apex";
  }
  return "?";
}

void expect_type(const char* what, ReturnType measured, ReturnType expected) {
  std::printf("%-48s measured %s expected %s\n", what, name(measured), name(expected));
  EXPECT_EQ(measured, expected) << what;
}

Mandel stress(double xx, double yy, double zz, double xy) { return {xx, yy, zz, sqrt2 * xy}; }

const Elasticity el = Elasticity::from_young_poisson(1e5, 0.3);
const Mandel zero{};
const Mandel trial = stress(-100, -50, -30, 20);
const DruckerPrager dp0{0.1, 10.0, 0.0};   // psi = 0
const DruckerPrager dp1{0.1, 10.0, 0.05};  // non-associated, dilatant

}  // namespace

TEST(FemReturnMapping, ElasticConstants) {
  expect_near("bulk modulus K", el.bulk, 1e5 / 1.2, 1e-9);
  expect_near("shear modulus G", el.shear, 1e5 / 2.6, 1e-9);
}

TEST(FemReturnMapping, TrialInvariants) {
  expect_near("I1 of trial", trace(trial), -180.0, 1e-12);
  expect_near("J2 of trial", j2(trial), 1700.0, 1e-10);
  expect_near("f of trial", yield_function(dp0, trial), std::sqrt(1700.0) - 28.0, 1e-12);
}

// Smooth-cone return, psi = 0 (trial stress as sigma_n with zero strain increment).
TEST(FemReturnMapping, SmoothConeReturnPsiZero) {
  const ConstitutiveResult r = update_stress(el, dp0, true, trial, zero);
  expect_type("psi=0: return type", r.type, ReturnType::smooth_cone);
  expect_near("psi=0: d_lambda", r.delta_lambda, 3.440074626605918e-4, 1e-15);
  expect_near("psi=0: sigma_xx", r.stress[0], -87.16399000406929, 1e-9);
  expect_near("psi=0: sigma_yy", r.stress[1], -53.20900249898268, 1e-9);
  expect_near("psi=0: sigma_zz", r.stress[2], -39.62700749694803, 1e-9);
  expect_near("psi=0: sigma_xy", r.stress[3] / sqrt2, 13.581995002034645, 1e-9);
  expect_near("psi=0: I1 unchanged", trace(r.stress), -180.0, 1e-9);
  expect_near("psi=0: |f| / k_c on the surface", std::abs(yield_function(dp0, r.stress)) / dp0.k_c, 0.0, 1e-9);
}

// Smooth-cone return, alpha_psi = 0.05 (non-associated, dilatant).
TEST(FemReturnMapping, SmoothConeReturnDilatant) {
  const ConstitutiveResult r = update_stress(el, dp1, true, trial, zero);
  expect_near("psi>0: d_lambda", r.delta_lambda, 3.1344643522605175e-4, 1e-15);
  expect_near("psi>0: sqrt(J2)", std::sqrt(j2(r.stress)), 29.175424132097696, 1e-9);
  expect_near("psi>0: I1", trace(r.stress), -191.75424132097694, 1e-9);
  expect_near("psi>0: sigma_xx", r.stress[0], -92.22239935063935, 1e-9);
  expect_near("psi>0: sigma_xy", r.stress[3] / sqrt2, 14.152159455156854, 1e-9);
  expect_near("psi>0: |f| / k_c on the surface", std::abs(yield_function(dp1, r.stress)) / dp1.k_c, 0.0, 1e-9);
}

TEST(FemReturnMapping, ApexReturn) {
  const ConstitutiveResult r = update_stress(el, dp0, true, stress(50, 40, 30, 0), zero);
  expect_type("apex: return type", r.type, ReturnType::apex);
  for (int i = 0; i < 3; ++i) expect_near("apex: normal stress = k_c/(3 alpha_phi)", r.stress[i], 100.0 / 3.0, 1e-12);
  expect_near("apex: shear", r.stress[3], 0.0, 1e-12);
  expect_near("apex: f = 0 at the apex", yield_function(dp0, r.stress), 0.0, 1e-12);
}

// A trial stress inside the cone is returned unchanged with the elastic tangent.
TEST(FemReturnMapping, ElasticPoint) {
  const Mandel s = stress(-100, -80, -70, 5);
  const ConstitutiveResult r = update_stress(el, dp0, true, s, zero);
  expect_type("elastic: return type", r.type, ReturnType::elastic);
  expect_near("elastic: sigma_xx unchanged", r.stress[0], -100.0, 0.0);
  expect_near("elastic: D_xxxx = K + 4G/3", r.tangent[0][0], el.bulk + 4.0 * el.shear / 3.0, 1e-9);
}

// Strain-driven step from zero: plane-strain uniaxial compression eps_yy = -1e-3 is elastic for a
// strong material and gives sigma_xx = sigma_zz = nu/(1-nu) sigma_yy.
TEST(FemReturnMapping, UniaxialStrainK0) {
  const ConstitutiveResult r = update_stress(el, DruckerPrager{0.1, 1e6, 0.0}, true, zero, {0, -1e-3, 0, 0});
  expect_near("K0 = sigma_xx / sigma_yy = nu/(1-nu)", r.stress[0] / r.stress[1], 0.3 / 0.7, 1e-14);
  expect_near("sigma_zz = sigma_xx (plane strain)", r.stress[2], r.stress[0], 1e-12);
}

namespace {

// Consistent tangent against central differences of the update, for a plastic step.
void check_tangent_by_finite_differences(const DruckerPrager& dp, const char* what) {
  const Mandel sn = stress(-60, -40, -45, 5);
  const Mandel de{1e-4, -3e-4, 0.0, sqrt2 * 4e-4};
  const ConstitutiveResult r = update_stress(el, dp, true, sn, de);
  double worst = 0.0, scale = 0.0;
  for (int j = 0; j < 4; ++j) {
    Mandel dp_ = de, dm = de;
    const double hstep = 1e-8;
    dp_[j] += hstep;
    dm[j] -= hstep;
    const Mandel sp = update_stress(el, dp, true, sn, dp_).stress;
    const Mandel sm = update_stress(el, dp, true, sn, dm).stress;
    for (int i = 0; i < 4; ++i) {
      worst = std::max(worst, std::abs((sp[i] - sm[i]) / (2 * hstep) - r.tangent[i][j]));
      scale = std::max(scale, std::abs(r.tangent[i][j]));
    }
  }
  expect_near(what, worst / scale, 0.0, 1e-6);
  expect_type("  that step is plastic: return type", r.type, ReturnType::smooth_cone);
}

}  // namespace

TEST(FemReturnMapping, ConsistentTangentPsiZero) {
  check_tangent_by_finite_differences(dp0, "tangent vs finite differences (psi=0), rel");
}

TEST(FemReturnMapping, ConsistentTangentDilatant) {
  check_tangent_by_finite_differences(dp1, "tangent vs finite differences (psi>0), rel");
}

// Plane stress elasticity: uniaxial eps_xx with eps_yy = -nu eps_xx gives sigma_yy = 0.
TEST(FemReturnMapping, PlaneStressElasticity) {
  const Elasticity ps = Elasticity::from_young_poisson(1e5, 0.3, true);
  const ConstitutiveResult r = update_stress(ps, dp0, false, zero, {1e-3, -0.3e-3, 0, 0});
  expect_near("plane stress: sigma_xx = E eps_xx", r.stress[0], 100.0, 1e-9);
  expect_near("plane stress: sigma_yy = 0", r.stress[1], 0.0, 1e-9);
  expect_near("plane stress: sigma_zz = 0", r.stress[2], 0.0, 0.0);
}
