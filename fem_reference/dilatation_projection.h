// The cell-wise L2 projection of the dilatation theta = tr eps used by the B-bar elements of the
// FEM reference (fem.volumetric_strain = "cell_mean" or "cell_linear", docs/fem_reference.md).
//
// This header owns that projection and nothing else. It is pure (no deal.II), so that tests can
// call it on a hand-made cell.
//
// Given the Gauss points x_q of one cell and their weights w_q (JxW), and a polynomial space
// Pi on the cell (constants, n = 1, or linear functions 1, x, y, n = 3), the projection of a
// field sampled at the Gauss points is
//     theta_bar(x_q) = sum_a sum_b p_a(x_q) (M^-1)_ab sum_q' p_b(x_q') w_q' theta(x_q'),
//     M_ab = sum_q p_a(x_q) p_b(x_q) w_q,
// i.e. theta_bar = P theta with the nq x nq matrix P returned here (row q: point q). Constants
// are reproduced by both spaces and linear fields by the linear one; P P = P. The linear basis
// is centred and scaled on the cell (p = 1, (x - x_c) / s, (y - y_c) / s) so that M stays well
// conditioned on any element size.
#pragma once

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace slope::fem {

enum class DilatationSpace { constant = 1, linear = 3 };

// Row-major nq x nq matrix.
inline std::vector<double> dilatation_projection(const std::vector<std::array<double, 2>>& points,
                                                 const std::vector<double>& weights, DilatationSpace space) {
  const size_t nq = points.size();
  if (weights.size() != nq || nq == 0) throw std::invalid_argument("dilatation_projection: needs one weight per point and at least one point");
  const int n = static_cast<int>(space);
  double volume = 0.0, xc = 0.0, yc = 0.0;
  for (size_t q = 0; q < nq; ++q) {
    volume += weights[q];
    xc += weights[q] * points[q][0];
    yc += weights[q] * points[q][1];
  }
  xc /= volume;
  yc /= volume;
  const double scale = std::sqrt(volume);
  auto basis = [&](size_t q, int a) {
    return a == 0 ? 1.0 : (points[q][a - 1] - (a == 1 ? xc : yc)) / scale;
  };
  // M and its inverse (n = 1 or 3; the 3x3 inverse by cofactors).
  double M[3][3] = {};
  for (size_t q = 0; q < nq; ++q)
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) M[a][b] += basis(q, a) * basis(q, b) * weights[q];
  double Minv[3][3] = {};
  if (n == 1) {
    Minv[0][0] = 1.0 / M[0][0];
  } else {
    const double det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                       M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                       M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
    if (!(std::abs(det) > 1e-12 * std::abs(M[0][0] * M[1][1] * M[2][2])))
      throw std::invalid_argument("dilatation_projection: the linear space is degenerate on this cell");
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const int a1 = (b + 1) % 3, a2 = (b + 2) % 3, b1 = (a + 1) % 3, b2 = (a + 2) % 3;
        Minv[a][b] = (M[a1][b1] * M[a2][b2] - M[a1][b2] * M[a2][b1]) / det;
      }
  }
  std::vector<double> P(nq * nq, 0.0);
  for (size_t q = 0; q < nq; ++q)
    for (size_t r = 0; r < nq; ++r) {
      double s = 0.0;
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) s += basis(q, a) * Minv[a][b] * basis(r, b);
      P[q * nq + r] = s * weights[r];
    }
  return P;
}

}  // namespace slope::fem
