// Linear elasticity at one material point: moduli and the Jaumann stress update.
//
// Owns the point-level elastic law used by the SPH stress update (and callable from tests):
//   d sigma / dt = C : eps_dot + W sigma - sigma W            (Jaumann rate, tension positive)
//   eps_dot = (L + L^T) / 2,  W = (L - L^T) / 2,  L_ab = d v_a / d x_b
// Plane strain: eps_zz = 0, sigma_zz evolves with lambda tr(eps_dot).
// Plane stress: sigma_zz = 0, C is the plane-stress stiffness E / (1 - nu^2) [[1, nu], [nu, 1]].
#pragma once

#include "scene.h"

namespace sph {

// Cauchy stress of one particle, Pa, tension positive. zz is the out-of-plane normal stress.
struct Stress {
  double xx = 0.0, yy = 0.0, xy = 0.0, zz = 0.0;
};

// Velocity gradient L_ab = d v_a / d x_b, 1/s.
struct VelocityGradient {
  double xx = 0.0, xy = 0.0, yx = 0.0, yy = 0.0;
};

struct ElasticModuli {
  double E = 0.0, nu = 0.0;
  double G = 0.0;       // shear modulus
  double K = 0.0;       // bulk modulus
  double lambda = 0.0;  // Lame's first parameter
  slope::PlaneMode plane = slope::PlaneMode::strain;

  static ElasticModuli from(double E, double nu, slope::PlaneMode plane);
  // P-wave modulus governing the wave speed: lambda + 2G (strain), E / (1 - nu^2) (stress).
  double p_wave_modulus() const;
};

// sigma + dt * (C : eps_dot + W sigma - sigma W): the elastic trial stress of one step.
inline Stress jaumann_elastic_update(const Stress& s, const VelocityGradient& L, double dt,
                                     const ElasticModuli& m) {
  const double exx = L.xx, eyy = L.yy, exy = 0.5 * (L.xy + L.yx);
  const double w = 0.5 * (L.xy - L.yx);  // W_xy
  // Rotation terms (W sigma - sigma W).
  const double rxx = 2.0 * w * s.xy;
  const double ryy = -2.0 * w * s.xy;
  const double rxy = w * (s.yy - s.xx);
  Stress out;
  if (m.plane == slope::PlaneMode::strain) {
    const double tr = exx + eyy;
    out.xx = s.xx + dt * (m.lambda * tr + 2.0 * m.G * exx + rxx);
    out.yy = s.yy + dt * (m.lambda * tr + 2.0 * m.G * eyy + ryy);
    out.zz = s.zz + dt * (m.lambda * tr);
  } else {
    const double c = m.E / (1.0 - m.nu * m.nu);
    out.xx = s.xx + dt * (c * (exx + m.nu * eyy) + rxx);
    out.yy = s.yy + dt * (c * (eyy + m.nu * exx) + ryy);
    out.zz = 0.0;
  }
  out.xy = s.xy + dt * (2.0 * m.G * exy + rxy);
  return out;
}

}  // namespace sph
