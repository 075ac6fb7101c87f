// Jaumann elastic update: exact uniaxial response and objectivity under rigid rotation.
#include "elasticity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

TEST(Jaumann, UniaxialStrainRateGivesLameStresses) {
  const sph::ElasticModuli m = sph::ElasticModuli::from(50e6, 0.3, slope::PlaneMode::strain);
  sph::VelocityGradient L;
  L.yy = -1e-3;  // 1/s
  const sph::Stress s = sph::jaumann_elastic_update({}, L, 0.01, m);
  // lambda = E nu / ((1+nu)(1-2nu)) = 28.846 MPa, G = 19.231 MPa
  EXPECT_NEAR(s.yy, -(28.846153846e6 + 2 * 19.230769231e6) * 1e-5, 1e-3);
  EXPECT_NEAR(s.xx, -28.846153846e6 * 1e-5, 1e-3);
  EXPECT_NEAR(s.zz, -28.846153846e6 * 1e-5, 1e-3);
  EXPECT_EQ(s.xy, 0.0);
  const sph::ElasticModuli ms = sph::ElasticModuli::from(50e6, 0.3, slope::PlaneMode::stress);
  const sph::Stress t = sph::jaumann_elastic_update({}, L, 0.01, ms);
  EXPECT_NEAR(t.yy, -50e6 / 0.91 * 1e-5, 1e-3);
  EXPECT_NEAR(t.xx, -0.3 * 50e6 / 0.91 * 1e-5, 1e-3);
  EXPECT_EQ(t.zz, 0.0);
}

TEST(Jaumann, StressRotatesWithTheBodyUnderRigidRotation) {
  const sph::ElasticModuli m = sph::ElasticModuli::from(50e6, 0.3, slope::PlaneMode::strain);
  // Rigid rotation v = omega x r: L = [[0, -omega], [omega, 0]], no strain rate.
  const double omega = 2.0, T = 0.5;
  sph::VelocityGradient L;
  L.xy = -omega;
  L.yx = omega;
  const sph::Stress s0{-3e4, -1e4, 5e3, -2e4};
  double previous = 0.0;
  for (int n : {1000, 2000, 4000}) {
    sph::Stress s = s0;
    const double dt = T / n;
    // Midpoint (RK2) integration of the rate isolates the rotation term's accuracy.
    for (int k = 0; k < n; ++k) {
      const sph::Stress half = sph::jaumann_elastic_update(s, L, 0.5 * dt, m);
      const sph::Stress rate = sph::jaumann_elastic_update(half, L, 1.0, m);
      s = {s.xx + dt * (rate.xx - half.xx), s.yy + dt * (rate.yy - half.yy),
           s.xy + dt * (rate.xy - half.xy), s.zz + dt * (rate.zz - half.zz)};
    }
    const double a = omega * T, c = std::cos(a), sn = std::sin(a);
    // R sigma R^T with R the rotation by a.
    const double xx = c * c * s0.xx - 2 * c * sn * s0.xy + sn * sn * s0.yy;
    const double yy = sn * sn * s0.xx + 2 * c * sn * s0.xy + c * c * s0.yy;
    const double xy = c * sn * (s0.xx - s0.yy) + (c * c - sn * sn) * s0.xy;
    const double err = std::max({std::abs(s.xx - xx), std::abs(s.yy - yy), std::abs(s.xy - xy)});
    // Midpoint rule: global error ~ |sigma| (omega dt)^2 omega T; converging at second order
    // to R sigma R^T is what objectivity of the Jaumann rate means for the discrete update.
    const double bound = 3e4 * std::pow(omega * dt, 2) * omega * T;
    std::printf("n = %d: max error %.3e Pa (bound %.3e)\n", n, err, bound);
    EXPECT_LT(err, bound);
    if (previous > 0) {
      EXPECT_NEAR(std::log2(previous / err), 2.0, 0.1);
    }
    previous = err;
    EXPECT_DOUBLE_EQ(s.zz, s0.zz);
    // Invariants are kept by the rotation.
    EXPECT_NEAR(s.xx + s.yy, s0.xx + s0.yy, 1e-6);
  }
}
