// Drucker-Prager strength constants derived from a scene's material, with strength reduction.
//
// This module owns the Mohr-Coulomb to Drucker-Prager fit, so that the SPH solver and the FEM
// reference use the same constants for the same scene:
//   f = sqrt(J2) + alpha_phi I1 - k_c,   g = sqrt(J2) + alpha_psi I1   (tension positive)
// Fits (docs/drucker_prager.md, section Mohr-Coulomb to Drucker-Prager fits):
//   eq14 (paper):        alpha_phi = tan(phi) / sqrt(9 + 12 tan^2 phi),
//                        k_c       = 3 c     / sqrt(9 + 12 tan^2 phi),
//                        alpha_psi = tan(psi) / sqrt(9 + 12 tan^2 psi)
//   plane_strain_psi0:   alpha_phi = sin(phi) / 3,  k_c = c cos(phi),  alpha_psi = 0
// Strength reduction by a factor SRF: c -> c / SRF, tan(phi) -> tan(phi) / SRF and
// tan(psi) -> tan(psi) / SRF, applied before the fit.
#pragma once

#include "scene.h"

namespace slope {

struct DruckerPragerConstants {
  double alpha_phi = 0.0;  // friction coefficient of the yield function, -
  double k_c = 0.0;        // cohesion term of the yield function, Pa
  double alpha_psi = 0.0;  // dilatancy coefficient of the plastic potential, -
  double cohesion = 0.0;        // reduced c, Pa
  double friction_angle = 0.0;  // reduced phi, radians
  double dilatancy_angle = 0.0; // reduced psi, radians
};

DruckerPragerConstants drucker_prager_constants(const Material& m, double srf = 1.0);

}  // namespace slope
