// What a run records of its own numerical health, for summary.json "stability" and the
// stress-test suite (verification/stability):
//  - wall contacts (wall_contact.h): how many particle contacts, on how many steps, and the
//    deepest, in dx: how often the walls' stress alone did not hold a particle;
//  - wall crossings at the end: real particles on the far side of a wall line, along its
//    extent (0 when the contact holds; a particle deeper than the dummy layers is one);
//  - the energy balance of the real particles, sampled every `interval` of simulated time:
//      E = E_kin + E_pot + E_el,   E_kin = sum 1/2 m v^2,   E_pot = sum m (-g . x),
//      E_el = sum V [p^2 / (2 K) + J2 / (2 G)]  (V = m / rho, the elastic strain energy of
//      the stress), per metre of thickness;
//    gravity, the walls and the constitutive law can only dissipate it (plastic flow,
//    viscosity, damping), so the drift max_t (E(t) - E(t0)) must stay at the round-off and
//    integration-error level. It is stated relative to the energy scale
//    E_ref = m_total |g| H + E_kin(t0) (H the scene's height; E_kin(t0) that of a release
//    velocity): a run that creates energy (an instability feeding on the walls, say) shows a
//    positive drift of order one.
//  - rest: the simulated time since which every energy sample has had E_kin < kRestFraction
//    E_ref (negative while the particles move): when a collapse came to rest.
#pragma once

#include "elasticity.h"
#include "particles.h"
#include "scene.h"
#include "wall_contact.h"

#include <nlohmann/json.hpp>

namespace sph {

struct MechanicalEnergy {
  double kinetic = 0.0, potential = 0.0, elastic = 0.0;
  double total() const { return kinetic + potential + elastic; }
};

// The energy of the real particles of p (per metre of thickness); `moduli` by material
// (Particles::material).
MechanicalEnergy mechanical_energy(const Particles& p, const slope::Vec2& gravity,
                                   const std::vector<ElasticModuli>& moduli);

// Real particles of p on the far side of one of the wall lines of `walls` (the solver's
// WallContact), along its extent and deeper than `tolerance` (m).
long wall_crossings(const Particles& p, const WallContact& walls, double tolerance);

// At rest: E_kin below this fraction of E_ref (the stress-test suite's criterion too).
constexpr double kRestFraction = 1e-4;

struct StabilityRecord {
  long contacts = 0;           // particle contacts, all steps
  long contact_steps = 0;      // steps with at least one
  double max_contact_depth = 0.0;  // m
  bool energy_started = false;
  double energy_start = 0.0;   // E(t0), J/m
  double energy_scale = 0.0;   // E_ref, J/m
  double max_energy_drift = 0.0;  // max (E - E(t0)) / E_ref
  double final_energy_drift = 0.0;
  double next_energy_time = 0.0;  // simulated time of the next energy sample, s
  double rest_since = -1.0;       // s; negative: not at rest at the last sample

  void add_step(long step_contacts, double depth) {
    if (step_contacts == 0) return;
    contacts += step_contacts;
    ++contact_steps;
    if (depth > max_contact_depth) max_contact_depth = depth;
  }
  // One energy sample at simulated time `time` (the first one fixes the start and the scale).
  void add_energy(const MechanicalEnergy& e, double scale, double time);
  nlohmann::json report(double dx, long crossings) const;
};

}  // namespace sph
