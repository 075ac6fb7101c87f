// Constitutive update of the FEM reference at one Gauss point: linear elasticity and
// perfectly plastic, non-associated Drucker-Prager with a return mapping and its consistent
// tangent.
//
// This header owns the point-wise material law of fem_reference/ and nothing else. It is pure
// (no deal.II, no global state), so that tests can call it on hand-computed cases.
//
// Notation. Tension is positive. Stresses and strains are 3D symmetric tensors of which, in
// plane problems, only the xx, yy, zz and xy components are non-zero. They are stored in Mandel
// notation
//     m = (t_xx, t_yy, t_zz, sqrt(2) t_xy),
// in which the double contraction of two tensors is the dot product of their Mandel vectors
// and a fourth-order tensor with minor symmetries is a 4x4 matrix acting by matrix-vector
// product. The strain uses tensor (not engineering) shear: eps_xy = (du/dy + dv/dx) / 2.
//
// Yield function and plastic potential (scene/strength.h gives the constants):
//     f(sigma) = sqrt(J2) + alpha_phi I1 - k_c,      g(sigma) = sqrt(J2) + alpha_psi I1,
// I1 = tr sigma, J2 = s:s / 2, s = sigma - I1/3 1.
#pragma once

#include <array>
#include <cmath>

namespace slope::fem {

using Mandel = std::array<double, 4>;
using MandelMatrix = std::array<std::array<double, 4>, 4>;

inline constexpr double sqrt2 = 1.41421356237309504880;

// Elastic constants: bulk modulus K and shear modulus G from E and nu.
struct Elasticity {
  double bulk = 0.0;
  double shear = 0.0;
  bool plane_stress = false;  // sigma_zz = 0 (elastic only); plane strain otherwise

  static Elasticity from_young_poisson(double E, double nu, bool plane_stress = false) {
    Elasticity e;
    e.bulk = E / (3.0 * (1.0 - 2.0 * nu));
    e.shear = E / (2.0 * (1.0 + nu));
    e.plane_stress = plane_stress;
    return e;
  }
};

struct DruckerPrager {
  double alpha_phi = 0.0;
  double k_c = 0.0;
  double alpha_psi = 0.0;
};

inline double trace(const Mandel& m) { return m[0] + m[1] + m[2]; }

inline Mandel deviator(const Mandel& m) {
  const double p = trace(m) / 3.0;
  return {m[0] - p, m[1] - p, m[2] - p, m[3]};
}

inline double dot(const Mandel& a, const Mandel& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

// J2 = s:s / 2.
inline double j2(const Mandel& m) {
  const Mandel s = deviator(m);
  return 0.5 * dot(s, s);
}

inline double yield_function(const DruckerPrager& dp, const Mandel& sigma) {
  return std::sqrt(j2(sigma)) + dp.alpha_phi * trace(sigma) - dp.k_c;
}

// Isotropic elasticity tensor D = 3K P_vol + 2G P_dev (plane strain / 3D), or the plane-stress
// reduction (sigma_zz = 0; the zz row and column are zero, eps_zz is not a free variable here).
inline MandelMatrix elastic_tangent(const Elasticity& e) {
  MandelMatrix D{};
  if (e.plane_stress) {
    // E/(1-nu^2) [[1, nu], [nu, 1]], shear 2G in Mandel form.
    const double E = 9.0 * e.bulk * e.shear / (3.0 * e.bulk + e.shear);
    const double nu = (3.0 * e.bulk - 2.0 * e.shear) / (2.0 * (3.0 * e.bulk + e.shear));
    const double c = E / (1.0 - nu * nu);
    D[0][0] = D[1][1] = c;
    D[0][1] = D[1][0] = c * nu;
    D[3][3] = 2.0 * e.shear;
    return D;
  }
  const double lambda = e.bulk - 2.0 * e.shear / 3.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) D[i][j] = lambda + (i == j ? 2.0 * e.shear : 0.0);
  D[3][3] = 2.0 * e.shear;
  return D;
}

inline Mandel mat_vec(const MandelMatrix& A, const Mandel& x) {
  Mandel y{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) y[i] += A[i][j] * x[j];
  return y;
}

enum class ReturnType { elastic, smooth_cone, apex };

struct ConstitutiveResult {
  Mandel stress{};             // updated stress sigma_{n+1}
  MandelMatrix tangent{};      // d sigma_{n+1} / d eps_{n+1} (consistent tangent)
  double delta_lambda = 0.0;   // plastic multiplier increment
  double delta_eps_p = 0.0;    // increment of equivalent plastic strain sqrt(2/3 de_p : de_p)
  ReturnType type = ReturnType::elastic;
};

// Fraction of the elastic tangent used at the apex, where the exact (perfectly plastic) tangent
// is zero. It only affects the convergence rate of Newton's method, not the converged solution,
// and keeps the global matrix regular when many points sit at the apex.
inline constexpr double apex_tangent_fraction = 1e-6;

// Elastic-predictor / plastic-corrector update for a strain increment d_eps from the converged
// stress sigma_n (backward Euler, perfect plasticity):
//   trial:        sigma_tr = sigma_n + D d_eps,  f_tr = f(sigma_tr)
//   f_tr <= 0:    elastic, sigma = sigma_tr, tangent D
//   smooth cone:  d_lambda = f_tr / (G + 9 K alpha_phi alpha_psi),
//                 sigma = sigma_tr - d_lambda (G n + 3 K alpha_psi 1),  n = s_tr / sqrt(J2_tr),
//                 valid while sqrt(J2_tr) - G d_lambda >= 0;
//   apex:         otherwise the trial stress lies beyond the cone apex and the stress returns to
//                 the apex sigma = k_c / (3 alpha_phi) 1 (a tension cut-off at the apex).
// Consistent tangent on the smooth cone (non-symmetric when alpha_phi != alpha_psi):
//   C = D - (G n + 3K alpha_psi 1) (x) (G n + 3K alpha_phi 1) / (G + 9K alpha_phi alpha_psi)
//         - 2 G^2 d_lambda / sqrt(J2_tr) (P_dev - n (x) n / 2).
// `tolerance` is relative to k_c (or to the stress scale when k_c = 0) for the elastic test.
// plastic == false gives pure elasticity (also the only choice in plane stress).
inline ConstitutiveResult update_stress(const Elasticity& e, const DruckerPrager& dp, bool plastic,
                                        const Mandel& sigma_n, const Mandel& d_eps,
                                        double tolerance = 1e-12) {
  ConstitutiveResult r;
  const MandelMatrix D = elastic_tangent(e);
  const Mandel d_sigma = mat_vec(D, d_eps);
  Mandel trial{};
  for (int i = 0; i < 4; ++i) trial[i] = sigma_n[i] + d_sigma[i];
  r.stress = trial;
  r.tangent = D;
  if (!plastic || e.plane_stress) return r;

  const double K = e.bulk, G = e.shear;
  const double f_tr = yield_function(dp, trial);
  const double scale = dp.k_c > 0 ? dp.k_c : std::sqrt(dot(trial, trial)) + 1e-300;
  if (f_tr <= tolerance * scale) return r;

  const Mandel s_tr = deviator(trial);
  const double q_tr = std::sqrt(0.5 * dot(s_tr, s_tr));  // sqrt(J2_tr)
  const double denom = G + 9.0 * K * dp.alpha_phi * dp.alpha_psi;
  const double dl = f_tr / denom;
  const Mandel one{1.0, 1.0, 1.0, 0.0};

  if (q_tr - G * dl >= 0.0 && q_tr > 0.0) {
    // Return to the smooth part of the cone.
    Mandel n{};
    for (int i = 0; i < 4; ++i) n[i] = s_tr[i] / q_tr;  // n : n = 2
    Mandel flow{}, normal{};
    for (int i = 0; i < 4; ++i) {
      flow[i] = G * n[i] + 3.0 * K * dp.alpha_psi * one[i];    // D dg/dsigma
      normal[i] = G * n[i] + 3.0 * K * dp.alpha_phi * one[i];  // D df/dsigma
      r.stress[i] = trial[i] - dl * flow[i];
    }
    const double c2 = 2.0 * G * G * dl / q_tr;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const double pdev = (i == j ? 1.0 : 0.0) - (i < 3 && j < 3 ? 1.0 / 3.0 : 0.0);
        r.tangent[i][j] = D[i][j] - flow[i] * normal[j] / denom - c2 * (pdev - 0.5 * n[i] * n[j]);
      }
    r.delta_lambda = dl;
    r.type = ReturnType::smooth_cone;
  } else {
    // Return to the apex: I1 = k_c / alpha_phi, s = 0.
    const double p_apex = dp.alpha_phi > 0 ? dp.k_c / (3.0 * dp.alpha_phi) : trace(trial) / 3.0;
    r.stress = {p_apex, p_apex, p_apex, 0.0};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) r.tangent[i][j] = apex_tangent_fraction * D[i][j];
    r.delta_lambda = dl;
    r.type = ReturnType::apex;
  }
  // Plastic strain increment from the stress correction: de_p = D^-1 (sigma_tr - sigma).
  // D^-1 = P_vol / (3K) + P_dev / (2G) (plane strain / 3D).
  Mandel corr{};
  for (int i = 0; i < 4; ++i) corr[i] = trial[i] - r.stress[i];
  const double p = trace(corr) / 3.0;
  Mandel dep{};
  for (int i = 0; i < 4; ++i) {
    const double dev = corr[i] - (i < 3 ? p : 0.0);
    dep[i] = dev / (2.0 * G) + (i < 3 ? p / (3.0 * K) : 0.0);
  }
  r.delta_eps_p = std::sqrt(2.0 / 3.0 * dot(dep, dep));
  return r;
}

}  // namespace slope::fem
