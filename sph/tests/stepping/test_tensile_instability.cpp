// The tensile instability of SPH (Swegle, Hicks & Attaway 1995) and the artificial viscosity
// the strength-reduction runs damp it with (FosOptions::viscosity_alpha; docs/fos.md, The
// tensile instability of the rest state).
//
// An elastic block in a roller box (four free-slip walls: the ghosts make every particle's
// support a full lattice) carries a uniform stress sigma_xx = T, an exact discrete equilibrium.
// A sawtooth of wavelength 2 dx in v_x along x, v_x = A (-1)^i, is a zero-energy mode of the
// lattice: its velocity gradient sum_j V_j (v_j - v_i) dW/dx cancels pair by pair, so no
// elastic stress resists it. What acts on it is the stress term on the displaced positions,
//   delta a_i = (4 m T / rho^2) u_i sum_{odd j} d^2W/dx^2 (r_ij),
// which with the cubic spline at h = 1.2 dx (first neighbours at q = 0.83, beyond the
// inflection at q = 2/3, where W'' > 0) drives the mode in tension (T > 0) and restores it in
// compression. The runs below are those of a strength-reduction run (Cundall's local damping
// 0.8, no viscous damping) at the stress measured behind the crest of the one-crack slope at
// SRF 3.37 (sigma_xx about 8 kPa in the top rows, docs/fos.md): over 4 periods the sawtooth
// grows 312-fold with the scene's artificial viscosity 0.1 and 10-fold with the SRF runs' 1.0.
#include "scene.h"
#include "sph_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

constexpr double kSide = 0.5, kDx = 0.0125;  // block of 40 x 40 particles, the finest lattice
constexpr double kA = 1e-6;                  // initial sawtooth amplitude, m/s

slope::Scene roller_box() {
  slope::Scene s;
  s.name = "tensile_instability_box";
  s.polygon = {{0.0, 0.0}, {kSide, 0.0}, {kSide, kSide}, {0.0, kSide}};
  s.walls = {{"base", slope::WallType::free_slip, {0.0, 0.0}, {kSide, 0.0}},
             {"right", slope::WallType::free_slip, {kSide, 0.0}, {kSide, kSide}},
             {"top", slope::WallType::free_slip, {kSide, kSide}, {0.0, kSide}},
             {"left", slope::WallType::free_slip, {0.0, kSide}, {0.0, 0.0}}};
  s.gravity = {0.0, 0.0};
  s.plane = slope::PlaneMode::strain;
  s.material.model = slope::MaterialModel::elastic;
  s.material.density = 1850.0;
  s.material.youngs_modulus = 50e6;
  s.material.poisson_ratio = 0.3;
  s.sph.dx = kDx;
  s.feature_point = {0.5 * kSide, kSide};
  return s;
}

// The sawtooth's amplitude: the projection of v_x on (-1)^i over the real particles.
double sawtooth(const sph::Particles& p) {
  double sum = 0.0;
  size_t n = 0;
  for (size_t k = 0; k < p.size(); ++k) {
    if (p.kind[k] != sph::Kind::real) continue;
    const long i = std::lround(p.x0[k] / kDx - 0.5);
    sum += (i % 2 == 0 ? 1.0 : -1.0) * p.vx[k];
    ++n;
  }
  return sum / double(n);
}

// Amplitudes (in units of kA) after 2 and after 4 fundamental periods of the box (4 side / c_p),
// from kA, under sigma_xx = stress, with the given artificial viscosity and the SRF runs' damping.
struct Growth {
  double at2, at4, at16;  // at16: after 16 periods, where asked for (else 0)
};
Growth grown(double stress, double viscosity_alpha, double art_stress = 0.0, bool to_16_periods = false) {
  sph::SphSolver solver(roller_box());
  solver.setup();
  sph::Particles& p = solver.particles();
  for (size_t k = 0; k < p.size(); ++k) {
    if (p.kind[k] != sph::Kind::real) continue;
    p.sxx[k] = stress;
    p.vx[k] = (std::lround(p.x0[k] / kDx - 0.5) % 2 == 0 ? 1.0 : -1.0) * kA;
  }
  solver.set_damping(0.0);
  solver.set_local_damping(0.8);
  solver.set_viscosity_alpha(viscosity_alpha);
  if (art_stress > 0.0) solver.set_artificial_stress(art_stress, true);
  const double period = 4.0 * kSide / solver.sound_speed();
  Growth g{};
  while (solver.time() < 2.0 * period) solver.step();
  g.at2 = std::abs(sawtooth(solver.particles())) / kA;
  while (solver.time() < 4.0 * period) solver.step();
  g.at4 = std::abs(sawtooth(solver.particles())) / kA;
  for (double periods = 8.0; to_16_periods && periods <= 16.0; periods *= 2.0) {
    while (solver.time() < periods * period) solver.step();
    g.at16 = std::abs(sawtooth(solver.particles())) / kA;
    std::printf("  after %2.0f periods: %.3g times the initial\n", periods, g.at16);
  }
  std::printf("sigma_xx %+6.0f Pa, viscosity alpha %.1f, relative artificial stress %.2f: sawtooth %.3g and %.3g "
              "times the initial after 2 and 4 periods (%.1f ms, %ld steps)\n",
              stress, viscosity_alpha, art_stress, g.at2, g.at4, 1e3 * solver.time(), solver.steps());
  return g;
}

}  // namespace

// Unbounded: 312 times the initial after 4 periods and still rising (measured 2026-12-20).
TEST(TensileInstability, SawtoothGrowsInTensionWithTheSceneViscosity) {
  const Growth g = grown(8e3, 0.1);
  EXPECT_GT(g.at4, 100.0);
  EXPECT_GT(g.at4, 2.0 * g.at2);
}

// Slowed, not stopped: about 10 times the initial after 2 and after 4 periods, where 0.1 gives
// 119 and 312; run on, 12, 18 and 47 times after 8, 16 and 32 periods (measured 2026-12-20;
// alpha 2: 5, 5, 5, 6, 9; alpha 4 diverges, as the time step does not count the viscosity,
// hence the bound of slope-sph fos --viscosity). What stops the mode is a restoring term:
// Monaghan's artificial stress (epsilon 0.3 with alpha 0.1: 0.09, 18, 14, 2.6, 0.9) or a
// first neighbour on the kernel's inflection (h/dx 1.5 with alpha 1: 4.2, 3.6, 3.4, 3.4, 3.3).
TEST(TensileInstability, SrfRunViscositySlowsTheSawtoothInTension) {
  const Growth g = grown(8e3, 1.0);
  EXPECT_LT(g.at4, 20.0);
}

// The control: without the stress the viscosity removes the sawtooth (0.0017 of it after 2
// periods), so the stress is what drives it.
TEST(TensileInstability, SawtoothDecaysWithoutStress) {
  const Growth g = grown(0.0, 0.1);
  EXPECT_LT(g.at2, 0.01);
}

// The relative artificial stress (SphSolver::set_artificial_stress(eps, true); interactions.h)
// on the reference lattice: phi^n - phi0^n = 0 for every pair, so one step of the box at rest
// under sigma_xx = 8 kPa gives the accelerations of the run without it, bit for bit.
TEST(TensileInstability, RelativeArtificialStressVanishesOnTheReferenceLattice) {
  auto first_step = [](double eps) {
    sph::SphSolver solver(roller_box());
    solver.setup();
    sph::Particles& p = solver.particles();
    for (size_t k = 0; k < p.size(); ++k)
      if (p.kind[k] == sph::Kind::real) p.sxx[k] = 8e3;
    if (eps > 0.0) solver.set_artificial_stress(eps, true);
    solver.step();
    return std::vector<double>(solver.particles().vx.begin(), solver.particles().vx.end());
  };
  const std::vector<double> off = first_step(0.0), on = first_step(0.3);
  ASSERT_EQ(off.size(), on.size());
  double diff = 0.0;
  for (size_t k = 0; k < off.size(); ++k) diff = std::max(diff, std::abs(on[k] - off[k]));
  std::printf("largest |v_x| difference after one step, relative artificial stress 0.3 against none: %.3g m/s\n", diff);
  EXPECT_EQ(diff, 0.0);
}

// With the SRF runs' damping and viscosity 1.0 the relative artificial stress 0.3 holds the
// sawtooth where the viscosity alone lets it grow tenfold.
TEST(TensileInstability, RelativeArtificialStressStopsTheSawtoothInTension) {
  const Growth g = grown(8e3, 1.0, 0.3, true);
  EXPECT_LT(g.at16, g.at4);
}
