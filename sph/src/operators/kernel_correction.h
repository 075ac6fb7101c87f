// Kernel-gradient correction of Bonet & Lok (1999) / Randles & Libersky (1996), in 2D.
//
// Owns the rule that turns the moment matrix of a particle into its correction matrix C:
//   M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij,      (M_ab = sum_j V_j (x_j - x_i)_a dW/dx_b)
//   C_i = M_i^-T,                       corrected gradient  grad~_i W_ij = C_i grad_i W_ij,
// so that sum_j V_j (f_j - f_i) (x) grad~_i W_ij is the exact gradient of every linear field f
// (sum_j V_j (x_j - x_i) (x) grad~_i W_ij = M C^T = I). A full support gives M close to I
// (0.9908 I for the cubic spline on the lattice at h = 1.2 dx); a truncated one (free surface,
// crack face, corner, a fragment) a smaller and eventually singular M.
//
// Regularisation: with lambda the smaller eigenvalue of the symmetric part (M + M^T)/2,
//   C = w M^-T + (1 - w) I,   w = clamp((lambda - lambda_lo) / (lambda_hi - lambda_lo), 0, 1),
// lambda_lo = 0.25, lambda_hi = 0.45 (fractions of the full-support value 1). lambda > 0 makes
// M invertible (x . M x > 0 for x != 0), and M^-1 is only evaluated where w > 0. On the
// lattice a particle in the row next to a free surface has lambda = 0.495 (full correction),
// the corner particle of a square block lambda = 0.29 (w = 0.2), a particle with a third of a
// support or less lambda < 0.25 (no correction); the blend is continuous in the positions.
#pragma once

#include <algorithm>
#include <cmath>

namespace sph {

constexpr double kCorrectionLambdaLo = 0.25;
constexpr double kCorrectionLambdaHi = 0.45;

struct Matrix2 {
  double xx = 1.0, xy = 0.0, yx = 0.0, yy = 1.0;
};

// Smaller eigenvalue of the symmetric part of m.
inline double min_symmetric_eigenvalue(const Matrix2& m) {
  const double c = 0.5 * (m.xx + m.yy), d = 0.5 * (m.xx - m.yy), s = 0.5 * (m.xy + m.yx);
  return c - std::sqrt(d * d + s * s);
}

// Blend weight w of the regularisation rule above (1: full correction, 0: identity).
inline double correction_weight(const Matrix2& m) {
  const double lambda = min_symmetric_eigenvalue(m);
  return std::clamp((lambda - kCorrectionLambdaLo) / (kCorrectionLambdaHi - kCorrectionLambdaLo),
                    0.0, 1.0);
}

// The regularised correction matrix C of a moment matrix m.
inline Matrix2 correction_matrix(const Matrix2& m) {
  const double w = correction_weight(m);
  if (w <= 0.0) return Matrix2{};
  const double inv_det = 1.0 / (m.xx * m.yy - m.xy * m.yx);
  // M^-T = [[m_yy, -m_yx], [-m_xy, m_xx]] / det.
  const double v = 1.0 - w;
  return Matrix2{v + w * m.yy * inv_det, -w * m.yx * inv_det, -w * m.xy * inv_det,
                 v + w * m.xx * inv_det};
}

}  // namespace sph
