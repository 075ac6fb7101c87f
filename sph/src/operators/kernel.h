// SPH smoothing kernels in two dimensions, support radius 2h.
//
// Owns the kernel functions W(r, h) and the gradient factor F(r, h) = (1/r) dW/dr, so that
// grad_i W_ij = F(r_ij) (x_i - x_j). Both are pure and inline: the pair loops are templated on
// the kernel type.
//
// Cubic B-spline (paper eq. 3): W = a_d [2/3 - q^2 + q^3/2] for q < 1, a_d (2 - q)^3 / 6 for
// 1 <= q < 2, with q = r/h. Erratum: with this polynomial the 2D normalisation is
// a_d = 15 / (7 pi h^2); the paper's 10 / (7 pi h^2) belongs to the form 1 - 3/2 q^2 + 3/4 q^3.
// Wendland C2: W = 7 / (4 pi h^2) (1 - q/2)^4 (2q + 1) for q < 2; it does not suffer the
// pairing instability of the cubic spline.
#pragma once

#include <cmath>

namespace sph {

struct CubicSpline {
  double h, inv_h, norm;
  explicit CubicSpline(double h_) : h(h_), inv_h(1.0 / h_), norm(15.0 / (7.0 * M_PI * h_ * h_)) {}
  double support() const { return 2.0 * h; }
  // Both pieces are evaluated and one selected, so that the pair loops vectorise.
  double W(double r) const {
    const double q = r * inv_h;
    const double t = 2.0 - q;
    const double inner = norm * (2.0 / 3.0 - q * q + 0.5 * q * q * q);
    const double outer = norm * t * t * t / 6.0;
    return q < 1.0 ? inner : (q < 2.0 ? outer : 0.0);
  }
  // (1/r) dW/dr
  double F(double r) const {
    const double q = r * inv_h;
    const double c = norm * inv_h * inv_h;
    const double t = 2.0 - q;
    const double inner = c * (-2.0 + 1.5 * q);
    const double outer = -0.5 * c * t * t / q;
    return q < 1.0 ? inner : (q < 2.0 ? outer : 0.0);
  }
};

struct WendlandC2 {
  double h, inv_h, norm;
  explicit WendlandC2(double h_) : h(h_), inv_h(1.0 / h_), norm(7.0 / (4.0 * M_PI * h_ * h_)) {}
  double support() const { return 2.0 * h; }
  double W(double r) const {
    const double q = r * inv_h;
    const double t = 1.0 - 0.5 * q;
    const double t2 = t * t;
    const double w = norm * t2 * t2 * (2.0 * q + 1.0);
    return q >= 2.0 ? 0.0 : w;
  }
  // (1/r) dW/dr = -5 norm / h^2 (1 - q/2)^3
  double F(double r) const {
    const double q = r * inv_h;
    const double t = 1.0 - 0.5 * q;
    const double f = -5.0 * norm * inv_h * inv_h * t * t * t;
    return q >= 2.0 ? 0.0 : f;
  }
};

}  // namespace sph
