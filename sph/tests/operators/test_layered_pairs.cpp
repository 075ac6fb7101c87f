// The stress term across an interface of two rest densities (interactions.h, "Materials of
// several rest densities"): on a block whose left part is 1000 kg/m^3 and right part
// 2500 kg/m^3, with random velocities and stresses,
//   - the pair terms conserve linear momentum: sum_i m_i a_i = 0 to round-off;
//   - they do the work the stress power accounts for: sum_i m_i v_i . a_i = -sum_i V_i sigma_i : L_i,
//     which the sigma/rho^2 form across the interface does not (printed beside it).
// Without and with the kernel-gradient correction.
#include "cell_list.h"
#include "interactions.h"
#include "kernel.h"
#include "random_state.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace {

struct Sums {
  double momentum_x = 0, momentum_y = 0, momentum_scale = 0, work = 0, power = 0, power_scale = 0;
};

Sums layered_block_sums(bool corrected, bool density_jump_form) {
  const double dx = 0.04, h = 1.2 * dx;
  sph::Particles p = sph::testing::jittered_block(20, dx, 0.2, 17);
  std::mt19937 rng(29);
  for (size_t i = 0; i < p.size(); ++i) {
    sph::testing::randomise_state(p, i, rng);
    const bool right = p.x[i] > 0.4;
    p.material[i] = right ? 1 : 0;
    p.rho[i] = right ? 2500.0 : 1000.0;
    p.mass[i] = p.rho[i] * dx * dx;
    p.cracked[i] = 0;
  }
  sph::CellList cells(-0.1, 0.9, -0.1, 0.9, 2 * h);
  cells.sort(p);
  sph::CubicSpline kernel(h);
  sph::InteractionParams prm = sph::testing::plastic_factor_params(h, dx, 190.0);
  prm.plastic_factor = false;
  prm.kernel_correction = corrected;
  prm.layered = density_jump_form;
  prm.rest_density = {1000.0, 2500.0};
  sph::compute_kinematics(p, cells, kernel, prm);
  sph::StressOverRho2 A;
  A.compute(p, 0.0, corrected);
  sph::compute_acceleration(p, cells, kernel, prm, A);
  Sums s;
  for (size_t i = 0; i < p.size(); ++i) {
    s.momentum_x += p.mass[i] * p.ax[i];
    s.momentum_y += p.mass[i] * p.ay[i];
    s.momentum_scale += p.mass[i] * std::hypot(p.ax[i], p.ay[i]);
    s.work += p.mass[i] * (p.vx[i] * p.ax[i] + p.vy[i] * p.ay[i]);
    const double v = p.mass[i] / p.rho[i];
    const double sl = p.sxx[i] * p.lxx[i] + p.sxy[i] * (p.lxy[i] + p.lyx[i]) + p.syy[i] * p.lyy[i];
    s.power += v * sl;
    s.power_scale += std::abs(v * sl);
  }
  return s;
}

}  // namespace

class LayeredPairs : public ::testing::TestWithParam<bool> {};

TEST_P(LayeredPairs, ConserveMomentumAndDoTheWorkOfTheStressPower) {
  const bool corrected = GetParam();
  const Sums jump = layered_block_sums(corrected, true);
  const Sums plain = layered_block_sums(corrected, false);
  std::printf("%s: density-jump form: sum m a = (%.3e, %.3e), work + power = %.3e of %.3e; "
              "sigma/rho^2 form: work + power = %.3e\n",
              corrected ? "bonet_lok" : "none", jump.momentum_x, jump.momentum_y, jump.work + jump.power,
              jump.power_scale, plain.work + plain.power);
  EXPECT_LT(std::hypot(jump.momentum_x, jump.momentum_y), 1e-10 * jump.momentum_scale);
  EXPECT_LT(std::abs(jump.work + jump.power), 1e-10 * jump.power_scale);
  // The form the jump replaces is not work-conjugate across the interface.
  EXPECT_GT(std::abs(plain.work + plain.power), 1e-3 * plain.power_scale);
}

INSTANTIATE_TEST_SUITE_P(Layered, LayeredPairs, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& i) { return i.param ? "Corrected" : "Uncorrected"; });
