#include "elasticity.h"

namespace sph {

ElasticModuli ElasticModuli::from(double E, double nu, slope::PlaneMode plane) {
  ElasticModuli m;
  m.E = E;
  m.nu = nu;
  m.G = E / (2.0 * (1.0 + nu));
  m.K = E / (3.0 * (1.0 - 2.0 * nu));
  m.lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  m.plane = plane;
  return m;
}

double ElasticModuli::p_wave_modulus() const {
  return plane == slope::PlaneMode::strain ? lambda + 2.0 * G : E / (1.0 - nu * nu);
}

}  // namespace sph
