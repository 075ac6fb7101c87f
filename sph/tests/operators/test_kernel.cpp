// Kernels: normalisation (the integral of W over the plane is 1) and the gradient factor
// against central finite differences of W.
#include "kernel.h"

#include <gtest/gtest.h>

namespace {

template <typename K>
double lattice_integral(const K& k, double spacing) {
  // Sum of W over a fine lattice times the cell area: a second-order quadrature of the integral.
  double s = 0.0;
  const int n = static_cast<int>(std::ceil(k.support() / spacing)) + 1;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) s += k.W(std::hypot(i * spacing, j * spacing));
  return s * spacing * spacing;
}

template <typename K>
void check_kernel(const K& k) {
  // Normalisation to 1e-4: the quadrature error at spacing h/50 is far below that.
  EXPECT_NEAR(lattice_integral(k, k.h / 50.0), 1.0, 1e-4);
  // dW/dr by central differences vs r F(r), relative to max |dW/dr| ~ W(0)/h.
  const double scale = k.W(0.0) / k.h;
  for (double q = 0.05; q < 2.0; q += 0.0625) {
    const double r = q * k.h, e = 1e-6 * k.h;
    const double fd = (k.W(r + e) - k.W(r - e)) / (2.0 * e);
    EXPECT_NEAR(r * k.F(r), fd, 1e-6 * scale) << "q = " << q;
  }
  EXPECT_EQ(k.W(2.0 * k.h), 0.0);
  EXPECT_EQ(k.F(2.0 * k.h + 1e-12), 0.0);
  EXPECT_GT(k.W(0.0), k.W(0.5 * k.h));
}

}  // namespace

TEST(Kernel, CubicSplineIsNormalisedAndGradientMatchesFiniteDifferences) {
  check_kernel(sph::CubicSpline(0.048));
  check_kernel(sph::CubicSpline(1.3));
  // Eq. (3) value at q = 0 with the corrected normalisation 15 / (7 pi h^2): W(0) = 10 / (7 pi h^2).
  const double h = 0.5;
  EXPECT_NEAR(sph::CubicSpline(h).W(0.0), 10.0 / (7.0 * M_PI * h * h), 1e-14);
}

TEST(Kernel, WendlandC2IsNormalisedAndGradientMatchesFiniteDifferences) {
  check_kernel(sph::WendlandC2(0.048));
  check_kernel(sph::WendlandC2(1.3));
}
