#include "stability_record.h"

#include <algorithm>
#include <cmath>

namespace sph {

MechanicalEnergy mechanical_energy(const Particles& p, const slope::Vec2& g, const std::vector<ElasticModuli>& moduli) {
  MechanicalEnergy e;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::real) continue;
    const ElasticModuli& m = moduli[p.material[i]];
    e.kinetic += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
    e.potential -= p.mass[i] * (g[0] * p.x[i] + g[1] * p.y[i]);
    const double pm = (p.sxx[i] + p.syy[i] + p.szz[i]) / 3.0;
    const double a = p.sxx[i] - p.syy[i], b = p.syy[i] - p.szz[i], c = p.szz[i] - p.sxx[i];
    const double j2 = (a * a + b * b + c * c) / 6.0 + p.sxy[i] * p.sxy[i];
    e.elastic += p.mass[i] / p.rho[i] * (pm * pm / (2.0 * m.K) + j2 / (2.0 * m.G));
  }
  return e;
}

long wall_crossings(const Particles& p, const WallContact& walls, double tolerance) {
  long n = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::real) continue;
    for (const ContactLine& l : walls.lines()) {
      const double rx = p.x[i] - l.ax, ry = p.y[i] - l.ay;
      const double s = rx * l.tx + ry * l.ty, d = rx * l.nx + ry * l.ny;  // d: into the material
      if (s >= l.s_min && s <= l.s_max && d < -tolerance) {
        ++n;
        break;
      }
    }
  }
  return n;
}

void StabilityRecord::add_energy(const MechanicalEnergy& e, double scale, double time) {
  const bool first = !energy_started;
  if (first) {
    energy_started = true;
    energy_start = e.total();
    energy_scale = scale;
  }
  if (!(e.kinetic < kRestFraction * energy_scale))
    rest_since = -1.0;
  else if (rest_since < 0.0)
    rest_since = time;
  if (first) return;
  final_energy_drift = (e.total() - energy_start) / energy_scale;
  // A non-finite energy (a diverged state) is the largest drift there is.
  max_energy_drift = std::isfinite(final_energy_drift) ? std::max(max_energy_drift, final_energy_drift)
                                                       : INFINITY;
}

nlohmann::json StabilityRecord::report(double dx, long crossings) const {
  return {{"wall_contacts", contacts},
          {"wall_contact_steps", contact_steps},
          {"max_contact_depth_dx", max_contact_depth / dx},
          {"wall_crossings", crossings},
          {"energy_scale_J_per_m", energy_scale},
          {"max_energy_drift", max_energy_drift},
          {"final_energy_drift", final_energy_drift},
          {"at_rest_since_s", rest_since >= 0.0 ? nlohmann::json(rest_since) : nlohmann::json(nullptr)}};
}

}  // namespace sph
