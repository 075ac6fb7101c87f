#include "strength.h"

#include <cmath>

namespace slope {

DruckerPragerConstants drucker_prager_constants(const Material& m, double srf) {
  const double deg = M_PI / 180.0;
  DruckerPragerConstants k;
  k.cohesion = m.cohesion / srf;
  k.friction_angle = std::atan(std::tan(m.friction_angle * deg) / srf);
  k.dilatancy_angle = std::atan(std::tan(m.dilatancy_angle * deg) / srf);
  const double tphi = std::tan(k.friction_angle);
  const double tpsi = std::tan(k.dilatancy_angle);
  switch (m.fit) {
    case MohrCoulombFit::eq14: {
      const double d = std::sqrt(9.0 + 12.0 * tphi * tphi);
      k.alpha_phi = tphi / d;
      k.k_c = 3.0 * k.cohesion / d;
      k.alpha_psi = tpsi / std::sqrt(9.0 + 12.0 * tpsi * tpsi);
      break;
    }
    case MohrCoulombFit::plane_strain_psi0:
      k.alpha_phi = std::sin(k.friction_angle) / 3.0;
      k.k_c = k.cohesion * std::cos(k.friction_angle);
      k.alpha_psi = 0.0;
      break;
  }
  return k;
}

}  // namespace slope
