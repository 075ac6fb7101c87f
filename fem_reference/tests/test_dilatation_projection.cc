// The cell-wise projection of the dilatation of the B-bar elements (dilatation_projection.h)
// on hand-made cells (GoogleTest; every figure printed with its expected value and tolerance).
//
// Cell: the 3x3 Gauss points of the rectangle [0, 2] x [0, 1] (the points of [-1, 1]^2 at
// 0, +-sqrt(3/5) with weights 8/9, 5/9, mapped with Jacobian 1 x 1/2, so sum w = 2 = area).
// - constant space: P theta = the weighted mean of theta at every point. For
//   theta = x + 3 y the mean is 1 + 3/2 = 2.5; for theta = x^2 it is (1/2) int_0^2 x^2 = 4/3
//   (3x3 Gauss is exact for that quadratic).
// - linear space: linear fields are returned unchanged (theta = 1 - 2 x + 5 y to round-off);
//   theta = x^2 goes to its L2 projection onto 1, x, y on the rectangle, which is
//   2 x - 2/3 (the best line for x^2 on [0, 2]: the x^2 - 2x + 2/3 left over is orthogonal to
//   1 and x; y does not enter).
// - both: P P = P (a projection) and P reproduces constants.
// - a cell squashed to a line (all points with the same y) makes the linear space degenerate:
//   an error, not a silent inverse of a singular matrix.
#include "dilatation_projection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <vector>

using namespace slope::fem;

namespace {

struct Cell {
  std::vector<std::array<double, 2>> points;
  std::vector<double> weights;
};

Cell gauss_rectangle(double width, double height) {
  const double g[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, w[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  Cell c;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      c.points.push_back({(1 + g[i]) * width / 2, (1 + g[j]) * height / 2});
      c.weights.push_back(w[i] * w[j] * width * height / 4);
    }
  return c;
}

std::vector<double> project(const std::vector<double>& P, const std::vector<double>& v) {
  const size_t n = v.size();
  std::vector<double> out(n, 0.0);
  for (size_t q = 0; q < n; ++q)
    for (size_t r = 0; r < n; ++r) out[q] += P[q * n + r] * v[r];
  return out;
}

std::vector<double> sample(const Cell& c, const std::function<double(double, double)>& f) {
  std::vector<double> v;
  for (const auto& x : c.points) v.push_back(f(x[0], x[1]));
  return v;
}

// Largest |measured - expected| over the points, printed.
void expect_field(const char* what, const std::vector<double>& measured, const std::vector<double>& expected,
                  double tol) {
  double err = 0.0;
  for (size_t q = 0; q < measured.size(); ++q) err = std::max(err, std::abs(measured[q] - expected[q]));
  std::printf("%-52s max |err| %.2e tol %.1e\n", what, err, tol);
  EXPECT_LE(err, tol) << what;
}

const Cell cell = gauss_rectangle(2.0, 1.0);

}  // namespace

TEST(DilatationProjection, ConstantSpaceGivesTheCellMean) {
  const std::vector<double> P = dilatation_projection(cell.points, cell.weights, DilatationSpace::constant);
  expect_field("constant: x + 3y -> 2.5", project(P, sample(cell, [](double x, double y) { return x + 3 * y; })),
               std::vector<double>(9, 2.5), 1e-13);
  expect_field("constant: x^2 -> 4/3", project(P, sample(cell, [](double x, double) { return x * x; })),
               std::vector<double>(9, 4.0 / 3.0), 1e-13);
}

TEST(DilatationProjection, LinearSpaceKeepsLinearFieldsAndProjectsQuadratics) {
  const std::vector<double> P = dilatation_projection(cell.points, cell.weights, DilatationSpace::linear);
  const auto linear = sample(cell, [](double x, double y) { return 1 - 2 * x + 5 * y; });
  expect_field("linear: 1 - 2x + 5y unchanged", project(P, linear), linear, 1e-12);
  expect_field("linear: x^2 -> 2x - 2/3", project(P, sample(cell, [](double x, double) { return x * x; })),
               sample(cell, [](double x, double) { return 2 * x - 2.0 / 3.0; }), 1e-12);
}

TEST(DilatationProjection, IsAProjection) {
  for (DilatationSpace space : {DilatationSpace::constant, DilatationSpace::linear}) {
    const std::vector<double> P = dilatation_projection(cell.points, cell.weights, space);
    const auto f = sample(cell, [](double x, double y) { return std::sin(3 * x) + x * y * y; });
    const auto Pf = project(P, f);
    expect_field(space == DilatationSpace::constant ? "constant: P P f = P f" : "linear: P P f = P f", project(P, Pf),
                 Pf, 1e-12);
    expect_field(space == DilatationSpace::constant ? "constant: P 1 = 1" : "linear: P 1 = 1",
                 project(P, std::vector<double>(9, 1.0)), std::vector<double>(9, 1.0), 1e-13);
  }
}

TEST(DilatationProjection, DegenerateCellIsAnError) {
  Cell line = cell;
  for (auto& x : line.points) x[1] = 0.5;
  EXPECT_THROW(dilatation_projection(line.points, line.weights, DilatationSpace::linear), std::invalid_argument);
  EXPECT_NO_THROW(dilatation_projection(line.points, line.weights, DilatationSpace::constant));
  EXPECT_THROW(dilatation_projection({}, {}, DilatationSpace::constant), std::invalid_argument);
}
