// Test support: particle sets and states drawn at random with a fixed seed — a jittered block
// for the operator tests, a random dynamic state (velocity, stress, plastic strain, flags) for
// tests that check a field is carried over exactly (ghost mirroring, output) — and the pass
// parameters of the operator tests on them.
#pragma once

#include "interactions.h"
#include "particles.h"

#include <cmath>
#include <cstdint>
#include <random>

namespace sph::testing {

// A square block of n x n real particles of rock (1850 kg/m^3) at spacing dx, cell centres
// jittered by +- jitter dx in each direction.
inline Particles jittered_block(int n, double dx, double jitter, unsigned seed) {
  Particles p;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      p.add(Kind::real, (i + 0.5) * dx + u(rng) * dx, (j + 0.5) * dx + u(rng) * dx, 1850.0 * dx * dx, 1850.0);
  return p;
}

// Velocity in [-1, 1] m/s, stresses in [-1e4, 1e4] Pa, eps_p in [0, eps_scale], state i % 3,
// cracked i % 2.
template <typename Engine>
void randomise_state(Particles& p, size_t i, Engine& rng, double eps_scale = 1.0) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  p.vx[i] = u(rng);
  p.vy[i] = u(rng);
  p.sxx[i] = 1e4 * u(rng);
  p.syy[i] = 1e4 * u(rng);
  p.sxy[i] = 1e4 * u(rng);
  p.szz[i] = 1e4 * u(rng);
  p.eps_p[i] = std::abs(u(rng)) * eps_scale;
  p.state[i] = static_cast<uint8_t>(i % 3);
  p.cracked[i] = static_cast<uint8_t>(i % 2);
}

// The pair sums' parameters with the plastic factor on and nothing else (no viscosity, no
// artificial stress, no gravity, no correction): each test switches on what it checks.
inline InteractionParams plastic_factor_params(double h, double dx, double sound_speed) {
  InteractionParams prm;
  prm.h = h;
  prm.dx = dx;
  prm.sound_speed = sound_speed;
  prm.plastic_factor = true;
  return prm;
}

}  // namespace sph::testing
