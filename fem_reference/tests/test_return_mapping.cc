// Single-Gauss-point checks of the Drucker-Prager update of the FEM reference (constitutive.h)
// against values computed by hand.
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

#include <cmath>
#include <cstdio>

using namespace slope::fem;

namespace {

int failures = 0;

void check(const char* what, double measured, double expected, double tol) {
  const double err = std::abs(measured - expected);
  const bool ok = err <= tol;
  std::printf("%-48s measured %+.9e expected %+.9e |err| %.2e tol %.1e %s\n", what, measured, expected, err,
              tol, ok ? "ok" : "FAIL");
  if (!ok) ++failures;
}

Mandel stress(double xx, double yy, double zz, double xy) { return {xx, yy, zz, sqrt2 * xy}; }

}  // namespace

int main() {
  const Elasticity el = Elasticity::from_young_poisson(1e5, 0.3);
  const Mandel zero{};
  check("bulk modulus K", el.bulk, 1e5 / 1.2, 1e-9);
  check("shear modulus G", el.shear, 1e5 / 2.6, 1e-9);

  const Mandel trial = stress(-100, -50, -30, 20);
  check("I1 of trial", trace(trial), -180.0, 1e-12);
  check("J2 of trial", j2(trial), 1700.0, 1e-10);
  const DruckerPrager dp0{0.1, 10.0, 0.0};
  check("f of trial", yield_function(dp0, trial), std::sqrt(1700.0) - 28.0, 1e-12);

  // Smooth-cone return, psi = 0 (trial stress as sigma_n with zero strain increment).
  {
    const ConstitutiveResult r = update_stress(el, dp0, true, trial, zero);
    check("psi=0: return type smooth cone (1)", r.type == ReturnType::smooth_cone, 1.0, 0.0);
    check("psi=0: d_lambda", r.delta_lambda, 3.440074626605918e-4, 1e-15);
    check("psi=0: sigma_xx", r.stress[0], -87.16399000406929, 1e-9);
    check("psi=0: sigma_yy", r.stress[1], -53.20900249898268, 1e-9);
    check("psi=0: sigma_zz", r.stress[2], -39.62700749694803, 1e-9);
    check("psi=0: sigma_xy", r.stress[3] / sqrt2, 13.581995002034645, 1e-9);
    check("psi=0: I1 unchanged", trace(r.stress), -180.0, 1e-9);
    check("psi=0: |f| / k_c on the surface", std::abs(yield_function(dp0, r.stress)) / dp0.k_c, 0.0, 1e-9);
  }
  // Smooth-cone return, alpha_psi = 0.05 (non-associated, dilatant).
  const DruckerPrager dp1{0.1, 10.0, 0.05};
  {
    const ConstitutiveResult r = update_stress(el, dp1, true, trial, zero);
    check("psi>0: d_lambda", r.delta_lambda, 3.1344643522605175e-4, 1e-15);
    check("psi>0: sqrt(J2)", std::sqrt(j2(r.stress)), 29.175424132097696, 1e-9);
    check("psi>0: I1", trace(r.stress), -191.75424132097694, 1e-9);
    check("psi>0: sigma_xx", r.stress[0], -92.22239935063935, 1e-9);
    check("psi>0: sigma_xy", r.stress[3] / sqrt2, 14.152159455156854, 1e-9);
    check("psi>0: |f| / k_c on the surface", std::abs(yield_function(dp1, r.stress)) / dp1.k_c, 0.0, 1e-9);
  }
  // Apex return.
  {
    const ConstitutiveResult r = update_stress(el, dp0, true, stress(50, 40, 30, 0), zero);
    check("apex: return type apex (1)", r.type == ReturnType::apex, 1.0, 0.0);
    for (int i = 0; i < 3; ++i) check("apex: normal stress = k_c/(3 alpha_phi)", r.stress[i], 100.0 / 3.0, 1e-12);
    check("apex: shear", r.stress[3], 0.0, 1e-12);
    check("apex: f = 0 at the apex", yield_function(dp0, r.stress), 0.0, 1e-12);
  }
  // Elastic point: trial inside the cone is returned unchanged with the elastic tangent.
  {
    const Mandel s = stress(-100, -80, -70, 5);
    const ConstitutiveResult r = update_stress(el, dp0, true, s, zero);
    check("elastic: return type elastic (1)", r.type == ReturnType::elastic, 1.0, 0.0);
    check("elastic: sigma_xx unchanged", r.stress[0], -100.0, 0.0);
    check("elastic: D_xxxx = K + 4G/3", r.tangent[0][0], el.bulk + 4.0 * el.shear / 3.0, 1e-9);
  }
  // Strain-driven step from zero: plane-strain uniaxial compression eps_yy = -1e-3 is elastic
  // for a strong material and gives sigma_xx = sigma_zz = nu/(1-nu) sigma_yy.
  {
    const ConstitutiveResult r = update_stress(el, DruckerPrager{0.1, 1e6, 0.0}, true, zero, {0, -1e-3, 0, 0});
    check("K0 = sigma_xx / sigma_yy = nu/(1-nu)", r.stress[0] / r.stress[1], 0.3 / 0.7, 1e-14);
    check("sigma_zz = sigma_xx (plane strain)", r.stress[2], r.stress[0], 1e-12);
  }
  // Consistent tangent against central differences of the update, for a plastic step.
  for (const DruckerPrager& dp : {dp0, dp1}) {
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
    check(dp.alpha_psi > 0 ? "tangent vs finite differences (psi>0), rel" : "tangent vs finite differences (psi=0), rel",
          worst / scale, 0.0, 1e-6);
    check("  that step is plastic (1)", r.type == ReturnType::smooth_cone, 1.0, 0.0);
  }
  // Plane stress elasticity: uniaxial eps_xx with eps_yy = -nu eps_xx gives sigma_yy = 0.
  {
    const Elasticity ps = Elasticity::from_young_poisson(1e5, 0.3, true);
    const ConstitutiveResult r = update_stress(ps, dp0, false, zero, {1e-3, -0.3e-3, 0, 0});
    check("plane stress: sigma_xx = E eps_xx", r.stress[0], 100.0, 1e-9);
    check("plane stress: sigma_yy = 0", r.stress[1], 0.0, 1e-9);
    check("plane stress: sigma_zz = 0", r.stress[2], 0.0, 0.0);
  }
  std::printf("%s: %d failure(s)\n", failures ? "FAILED" : "PASSED", failures);
  return failures ? 1 : 0;
}
