#include "drucker_prager.h"

#include <algorithm>
#include <stdexcept>

namespace sph {

DruckerPrager::DruckerPrager(const slope::DruckerPragerConstants& c, const ElasticModuli& m)
    : alpha_phi_(c.alpha_phi), k_c_(c.k_c), alpha_psi_(c.alpha_psi), G_(m.G), K_(m.K),
      inv_denominator_(0.0), plane_(m.plane) {
  if (!(G_ > 0.0) || !(K_ > 0.0))
    throw std::invalid_argument("DruckerPrager: shear and bulk moduli must be positive");
  if (!(alpha_phi_ >= 0.0) || !(alpha_psi_ >= 0.0) || !(k_c_ >= 0.0))
    throw std::invalid_argument("DruckerPrager: alpha_phi, alpha_psi and k_c must be >= 0");
  inv_denominator_ = 1.0 / (G_ + 9.0 * K_ * alpha_phi_ * alpha_psi_);
}

// Plastic corrector (trial stress with f_trial > 0).
//
// Derivation of the multiplier for the sqrt(J2) form. The strain increment of the step is held
// fixed; the plastic part follows the flow rule (eq. 12)
//   d eps_p = dlambda dg/dsigma,   dg/dsigma = s / (2 sqrt(J2)) + alpha_psi delta
// (d sqrt(J2)/d sigma = (1 / (2 sqrt(J2))) dJ2/dsigma = s / (2 sqrt(J2)); dI1/dsigma = delta).
// The stress loses the elastic response to it, C : d eps_p with C = 2G I_dev + K delta x delta:
//   C : s = 2G s (s is deviatoric),  C : delta = 3K delta, hence
//   sigma = sigma_tr - dlambda (G s_tr / sqrt(J2_tr) + 3 K alpha_psi delta).
// The deviator is scaled radially, s = (1 - G dlambda / sqrt(J2_tr)) s_tr, so
//   sqrt(J2) = sqrt(J2_tr) - G dlambda,   I1 = I1_tr - 9 K alpha_psi dlambda.
// Consistency f(sigma) = 0:
//   sqrt(J2_tr) - G dlambda + alpha_phi (I1_tr - 9 K alpha_psi dlambda) - k_c = 0
//   => dlambda = f_tr / (G + 9 K alpha_phi alpha_psi).
// This is exact (f is linear in dlambda along the path) as long as G dlambda <= sqrt(J2_tr);
// when it is not, the deviator would flip sign, which happens exactly when the corrected stress
// is beyond the apex (sqrt(J2) = k_c - alpha_phi I1 < 0): the tension branch takes over.
//
// Implementation in terms of p = I1/3, the trial deviator s_tr and a scale beta:
//   sigma = p delta + beta s_tr.
DruckerPragerResult DruckerPrager::plastic_return(const Stress& t, double f_trial) const {
  const double p_tr = (t.xx + t.yy + t.zz) / 3.0;
  const double sxx = t.xx - p_tr, syy = t.yy - p_tr, szz = t.zz - p_tr, sxy = t.xy;
  const double q_tr = std::sqrt(second_deviatoric_invariant(t));  // sqrt(J2_tr)

  DruckerPragerResult r;
  r.state = PlasticState::shear;
  const double dl = f_trial * inv_denominator_;
  r.dlambda = dl;

  // (2) plastic corrector. q_tr = 0 with f > 0 means alpha_phi I1 > k_c: beyond the apex.
  double beta = q_tr > 0.0 ? 1.0 - G_ * dl / q_tr : 0.0;
  // exact_cone: the corrector's dlambda is the multiplier of the final stress (no flip, no apex).
  bool exact_cone = beta >= 0.0 && q_tr > 0.0;
  if (beta < 0.0) beta = 0.0;
  double p = p_tr - 3.0 * K_ * alpha_psi_ * dl;  // I1 - 9 K alpha_psi dlambda, divided by 3

  // (3) tension crack: -alpha_phi I1 + k_c < 0, shift I1 to the apex k_c / alpha_phi (each
  // normal component minus (I1 - k_c/alpha_phi)/3). alpha_phi = 0 has no apex (k_c >= 0).
  if (alpha_phi_ > 0.0 && k_c_ - 3.0 * alpha_phi_ * p < 0.0) {
    const double p_apex = k_c_ / (3.0 * alpha_phi_);
    r.d_opening_strain = (p - p_apex) / K_;  // > 0: p is beyond the apex
    p = p_apex;
    r.state = PlasticState::tension;
    exact_cone = false;
  }

  // (4) if still f > 0, scale the deviator back: s *= (k_c - alpha_phi I1) / sqrt(J2).
  // At the apex k_c - alpha_phi I1 = 0, so s = 0. On the shear branch this only removes
  // rounding (or the clamped flip above).
  const double q = beta * q_tr;
  const double target = std::max(0.0, k_c_ - 3.0 * alpha_phi_ * p);  // sqrt(J2) on the surface
  if (r.state == PlasticState::tension) {
    beta = 0.0;
  } else if (q + 3.0 * alpha_phi_ * p - k_c_ > 0.0 && q > 0.0) {
    beta = target / q_tr;  // a rounding-level change on an exact cone return
  }

  r.stress.xx = p + beta * sxx;
  r.stress.yy = p + beta * syy;
  r.stress.zz = p + beta * szz;
  r.stress.xy = beta * sxy;
  if (plane_ == slope::PlaneMode::stress) r.stress.zz = 0.0;  // approximation, see header

  // Equivalent plastic strain increment sqrt(2/3 de_p:de_p), de_p = dev(trial - sigma) / (2G)
  // = (1 - beta) s_tr / (2G): sqrt(2/3 (1-beta)^2 2 J2_tr / (4 G^2)) = (1-beta) q_tr/(sqrt(3) G).
  // On the exact cone return (1 - beta) q_tr = G dlambda: dlambda / sqrt(3), used there as it has
  // no cancellation for small steps (beta close to 1).
  constexpr double inv_sqrt3 = 0.57735026918962576451;
  r.d_eq_plastic_strain = exact_cone ? dl * inv_sqrt3 : (1.0 - beta) * q_tr * inv_sqrt3 / G_;
  return r;
}

}  // namespace sph
