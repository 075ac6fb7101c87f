// Plastic factor (eqs. 16-17): a pair of plastic particles exchanges no stress, density or
// velocity-gradient terms while a crack is open (tension); pressed together (both in
// compression) the pair keeps all three, so crack faces neither interpenetrate nor slide without
// friction, and the pairs that strain a particle are the pairs its stress acts on.
#include "cell_list.h"
#include "interactions.h"
#include "kernel.h"
#include "random_state.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace {

struct Pair {
  sph::Particles p;
  sph::CellList cells{-1.0, 1.0, -1.0, 1.0, 0.1};
  sph::CubicSpline kernel{0.048};
  sph::InteractionParams prm;
  Pair(double sxx, double syy, double sxy, uint8_t state_a, uint8_t state_b) {
    for (double x : {0.0, 0.04}) {
      const size_t i = p.add(sph::Kind::real, x, 0.0, 1850.0 * 0.04 * 0.04, 1850.0);
      p.sxx[i] = sxx;
      p.syy[i] = syy;
      p.sxy[i] = sxy;
    }
    p.state[0] = p.cracked[0] = state_a != 0;
    p.state[1] = p.cracked[1] = state_b != 0;
    p.vx[0] = 0.1;  // approaching: x_ij . v_ij < 0 for the pair
    p.vx[1] = -0.1;
    prm.h = 0.048;
    prm.dx = 0.04;
    prm.sound_speed = 190.0;
    prm.plastic_factor = true;
    cells.sort(p);
  }
  // Acceleration of the particle on the left (x = 0).
  std::array<double, 2> left_acceleration() {
    sph::StressOverRho2 A;
    A.compute(p, 0.0);
    sph::compute_acceleration(p, cells, kernel, prm, A);
    sph::compute_kinematics(p, cells, kernel, prm);
    const size_t i = p.x[0] < p.x[1] ? 0 : 1;
    return {p.ax[i], p.ay[i]};
  }
  double left_density_rate() {
    sph::compute_kinematics(p, cells, kernel, prm);
    return p.drho[p.x[0] < p.x[1] ? 0 : 1];
  }
  // dv_x/dx of the particle on the left (the pair approaches along x).
  double left_lxx() {
    sph::compute_kinematics(p, cells, kernel, prm);
    return p.lxx[p.x[0] < p.x[1] ? 0 : 1];
  }
};

}  // namespace

TEST(PlasticFactor, ElasticPairExchangesStressAndDensity) {
  Pair pair(-2e4, -5e4, 1e4, 0, 1);  // one elastic particle: f = 1
  const auto a = pair.left_acceleration();
  EXPECT_LT(a[0], 0.0);             // compression pushes the left particle to the left
  EXPECT_NE(a[1], 0.0);             // the shear stress acts too
  EXPECT_GT(pair.left_density_rate(), 0.0);  // approaching: density grows
}

TEST(PlasticFactor, PlasticPairInCompressionKeepsContactOpenCrackCarriesNothing) {
  Pair plastic(-2e4, -5e4, 1e4, 1, 2);
  Pair elastic(-2e4, -5e4, 1e4, 0, 0);
  const auto a = plastic.left_acceleration();
  const auto e = elastic.left_acceleration();
  EXPECT_LT(a[0], 0.0);       // pressed together: the contact pushes them apart
  EXPECT_EQ(a[0], e[0]);      // with the stress of the (yield-limited) particles
  EXPECT_EQ(a[1], e[1]);      // including friction (shear)
  // In contact the pair strains and densifies as an elastic one.
  EXPECT_GT(plastic.left_density_rate(), 0.0);
  EXPECT_EQ(plastic.left_density_rate(), elastic.left_density_rate());
  EXPECT_LT(plastic.left_lxx(), 0.0);
  EXPECT_EQ(plastic.left_lxx(), elastic.left_lxx());
  // The same pair in tension: nothing holds the crack faces together; only the artificial
  // viscosity of the approaching pair acts (switch it off to see the stress part alone).
  Pair tension(3e4, 1e4, 1e4, 1, 1);
  tension.prm.alpha = 0.0;
  const auto t = tension.left_acceleration();
  EXPECT_EQ(t[0], 0.0);
  EXPECT_EQ(t[1], 0.0);
  // Nor does the open crack strain or densify the particles: their relative motion is the
  // crack's opening or closing, not the material's strain (the sums stay work-conjugate).
  EXPECT_EQ(tension.left_density_rate(), 0.0);
  EXPECT_EQ(tension.left_lxx(), 0.0);
  Pair tension_elastic(3e4, 1e4, 1e4, 0, 1);
  EXPECT_LT(tension_elastic.left_lxx(), 0.0);
  // With the factor switched off, the tensile pair does pull together.
  Pair off(3e4, 1e4, 1e4, 1, 1);
  off.prm.alpha = 0.0;
  off.prm.plastic_factor = false;
  EXPECT_GT(off.left_acceleration()[0], 0.0);
}

// The stress terms of the momentum do the work the stress power accounts for. For equal
// densities the symmetric SPH sums give, pair by pair,
//   sum_i m_i v_i . a_i = - sum_i V_i sigma_i : L_i   (a: the stress terms alone),
// provided the same pairs enter L and the momentum. On a block whose particles are half cracked,
// with stresses of both signs (open cracks and contacts), the two sides agree to round-off; with
// L over every pair (the scheme before 2026-12-24) they differ by 19 % of the power here
// (work 1390 W/m against a stress power of -1713 W/m).
// The same holds with the kernel-gradient correction: the Bonet-Lok momentum
// sum_j m_j f_ij (S_i + S_j) g_ij, S = (sigma / rho^2) C, is conjugate to L_i = sum_j V_j f_ij
// (v_j - v_i) (x) C_i g_ij in the same way.
class StressWork : public ::testing::TestWithParam<bool> {};

TEST_P(StressWork, StressTermsDoTheWorkOfTheStressPower) {
  const bool corrected = GetParam();
  const double dx = 0.04, h = 1.2 * dx;
  sph::Particles p = sph::testing::jittered_block(20, dx, 0.2, 17);
  std::mt19937 rng(23);
  for (size_t i = 0; i < p.size(); ++i) sph::testing::randomise_state(p, i, rng);
  sph::CellList cells(-0.1, 0.9, -0.1, 0.9, 2 * h);
  cells.sort(p);
  sph::CubicSpline kernel(h);
  sph::InteractionParams prm = sph::testing::plastic_factor_params(h, dx, 190.0);  // stress terms only
  prm.kernel_correction = corrected;
  sph::compute_kinematics(p, cells, kernel, prm);
  sph::StressOverRho2 A;
  A.compute(p, 0.0, corrected);
  sph::compute_acceleration(p, cells, kernel, prm, A);
  double work = 0.0, power = 0.0, scale = 0.0;
  size_t open = 0, contact = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    work += p.mass[i] * (p.vx[i] * p.ax[i] + p.vy[i] * p.ay[i]);
    const double v = p.mass[i] / p.rho[i];
    const double sl = p.sxx[i] * p.lxx[i] + p.sxy[i] * (p.lxy[i] + p.lyx[i]) + p.syy[i] * p.lyy[i];
    power += v * sl;
    scale += std::abs(v * sl);
    const bool comp = p.sxx[i] + p.syy[i] < 0.0;
    if (p.cracked[i]) (comp ? contact : open) += 1;
  }
  std::printf("%s: %zu particles (%zu cracked in tension, %zu cracked in compression): work of the stress "
              "terms %.6e W/m, stress power %.6e W/m, sum |V sigma:L| %.3e\n",
              corrected ? "bonet_lok" : "none", p.size(), open, contact, work, power, scale);
  EXPECT_GT(open, 0u);
  EXPECT_GT(contact, 0u);
  EXPECT_LT(std::abs(work + power), 1e-10 * scale);
}

INSTANTIATE_TEST_SUITE_P(PlasticFactor, StressWork, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& i) { return i.param ? "Corrected" : "Uncorrected"; });
