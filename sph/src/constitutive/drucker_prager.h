// Drucker-Prager elastic-plastic stress update at one material point (paper eqs. 12-15,
// return mapping after Bui et al. 2008). Equations and derivation: docs/drucker_prager.md.
//
// Tension positive. Invariants of the 3D stress {xx, yy, zz, xy} (xz = yz = 0):
//   I1 = xx + yy + zz,  p = I1 / 3,  s = sigma - p delta,
//   J2 = 1/2 s:s = 1/2 (s_xx^2 + s_yy^2 + s_zz^2) + s_xy^2     (s_xy counted twice in s:s)
//   yield function     f = sqrt(J2) + alpha_phi I1 - k_c       (eq. 13)
//   plastic potential  g = sqrt(J2) + alpha_psi I1             (eq. 15 corrected:
//                                                  docs/sph_method.md, section Errata)
// The constants come from slope::drucker_prager_constants (fit and strength reduction there).
//
// update(trial) takes the elastic trial stress of the step (jaumann_elastic_update) and returns
//   elastic:  f(trial) <= 0, the trial stress unchanged (bit for bit);
//   shear:    the plastic corrector sigma = trial - dlambda (G s/sqrt(J2) + 3 K alpha_psi delta),
//             dlambda = f(trial) / (G + 9 K alpha_phi alpha_psi), lands on the cone;
//   tension:  the corrected stress lies beyond the apex (k_c - alpha_phi I1 < 0): the
//             hydrostatic part is shifted to the apex I1 = k_c / alpha_phi and the deviator
//             scaled back to the surface, which at the apex is s = 0.
// Equivalent plastic strain increment (deviatoric): d_eps_eq = sqrt(2/3 de_p:de_p) with
// de_p = dev(trial - sigma) / (2G) the deviatoric plastic strain of the step; = dlambda/sqrt(3)
// on the shear branch. The tension shift is hydrostatic and adds nothing to it.
// Opening strain: on the tension branch, the volumetric strain the shift to the apex removes,
//   d_eps_open = (p_c - p_apex) / K >= 0,   p_c = p_tr - 3 K alpha_psi dlambda,
// the mean stress after the shear corrector (its dilatancy 3 alpha_psi dlambda is the
// material's own) less the apex's. It is the part of the step's dilation that the material
// cannot carry: the opening of voids between particles, a crack, not a change of the
// material's density (the solver gives it back to the density: docs/sph_method.md, Density
// of a separating material). 0 on the other branches.
//
// Plane stress (moduli.plane == stress): the same 3D return, then sigma_zz = 0. This is an
// approximation (the returned in-plane stress is not the exact plane-stress return, and f of the
// final stress with zz = 0 is not exactly zero); plane strain is exact.
//
// Hot path: update() is allocation- and exception-free; the elastic test is inline, the plastic
// corrector is out of line.
#pragma once

#include <cmath>
#include <cstdint>

#include "elasticity.h"
#include "strength.h"

namespace sph {

enum class PlasticState : std::uint8_t { elastic = 0, shear = 1, tension = 2 };

// What the plastic factor of eqs. (16)-(17) reads: a particle is plastic in this step when its
// return mapping was not elastic (f_Plastic = 0 for a pair of two plastic particles).
inline bool is_plastic(PlasticState s) { return s != PlasticState::elastic; }

struct DruckerPragerResult {
  Stress stress;                     // returned stress, Pa
  double dlambda = 0.0;              // plastic multiplier of the corrector (0 if elastic), -
  double d_eq_plastic_strain = 0.0;  // equivalent (deviatoric) plastic strain increment, -
  double d_opening_strain = 0.0;     // volumetric strain taken up by opening (tension branch), -
  PlasticState state = PlasticState::elastic;
};

// I1 = xx + yy + zz.
inline double first_invariant(const Stress& s) { return s.xx + s.yy + s.zz; }

// J2 = 1/2 s:s = 1/6 [(xx-yy)^2 + (yy-zz)^2 + (zz-xx)^2] + xy^2 (no mean subtraction needed).
inline double second_deviatoric_invariant(const Stress& s) {
  const double a = s.xx - s.yy, b = s.yy - s.zz, c = s.zz - s.xx;
  return (a * a + b * b + c * c) / 6.0 + s.xy * s.xy;
}

// f = sqrt(J2) + alpha_phi I1 - k_c (eq. 13).
inline double yield_function(const Stress& s, double alpha_phi, double k_c) {
  return std::sqrt(second_deviatoric_invariant(s)) + alpha_phi * first_invariant(s) - k_c;
}

// g = sqrt(J2) + alpha_psi I1 (eq. 15 without the garbled constant; a constant does not change
// the flow direction dg/dsigma = s / (2 sqrt(J2)) + alpha_psi delta).
inline double plastic_potential(const Stress& s, double alpha_psi) {
  return std::sqrt(second_deviatoric_invariant(s)) + alpha_psi * first_invariant(s);
}

class DruckerPrager {
public:
  // Requires G > 0, K > 0, alpha_phi >= 0, alpha_psi >= 0, k_c >= 0; throws
  // std::invalid_argument otherwise (construction only, never in update()).
  DruckerPrager(const slope::DruckerPragerConstants& constants, const ElasticModuli& moduli);

  double alpha_phi() const { return alpha_phi_; }
  double k_c() const { return k_c_; }
  slope::PlaneMode plane() const { return plane_; }

  double yield(const Stress& s) const { return yield_function(s, alpha_phi_, k_c_); }
  double potential(const Stress& s) const { return plastic_potential(s, alpha_psi_); }

  // Return mapping of an elastic trial stress.
  DruckerPragerResult update(const Stress& trial) const {
    const double f = yield(trial);
    if (!(f > 0.0)) {  // elastic (also f = 0 exactly: on the surface, no flow)
      DruckerPragerResult r;
      r.stress = trial;
      return r;
    }
    return plastic_return(trial, f);
  }

private:
  DruckerPragerResult plastic_return(const Stress& trial, double f_trial) const;

  double alpha_phi_, k_c_, alpha_psi_;
  double G_, K_;
  double inv_denominator_;  // 1 / (G + 9 K alpha_phi alpha_psi)
  slope::PlaneMode plane_;
};

}  // namespace sph
