// Cell-linked list: after sorting, the candidates within the support are exactly the
// brute-force neighbours, on random sets and on a solver's particles with walls and ghosts.
#include "cell_list.h"
#include "scene.h"
#include "sph_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace {

void expect_cell_list_equals_brute_force(sph::Particles& p, sph::CellList& cells, double radius) {
  cells.sort(p);
  std::vector<std::vector<uint32_t>> from_cells(p.size());
  for (size_t i = 0; i < p.size(); ++i)
    cells.for_each_candidate(p.x[i], p.y[i], [&](uint32_t j) {
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
      if (j != i && dx * dx + dy * dy < radius * radius) from_cells[i].push_back(j);
    });
  const auto brute = sph::brute_force_neighbours(p, radius);
  size_t pairs = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    std::vector<uint32_t> a = from_cells[i], b = brute[i];
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    ASSERT_EQ(a, b) << "particle " << i;
    pairs += a.size();
  }
  EXPECT_GT(pairs, p.size());  // the test is not vacuous
}

}  // namespace

TEST(CellList, EqualsBruteForceOnRandomSets) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 5; ++trial) {
    const double side = 1.0 + 0.25 * trial;
    std::uniform_real_distribution<double> u(0.0, side);
    sph::Particles p;
    for (int i = 0; i < 800; ++i) p.add(sph::Kind::real, u(rng), u(rng), 1.0, 1.0);
    const double radius = 0.1;
    sph::CellList cells(-0.01, side + 0.01, -0.01, side + 0.01, radius);
    expect_cell_list_equals_brute_force(p, cells, radius);
  }
}

TEST(CellList, SortReordersEveryFieldConsistently) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  sph::Particles p;
  for (int i = 0; i < 500; ++i) {
    const size_t k = p.add(sph::Kind::real, u(rng), u(rng), 1.0, 1.0);
    p.sxx[k] = 10.0 * p.x[k] + p.y[k];  // a field that must travel with its particle
  }
  sph::CellList cells(0.0, 1.0, 0.0, 1.0, 0.1);
  cells.sort(p);
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_DOUBLE_EQ(p.sxx[i], 10.0 * p.x0[i] + p.y0[i]);
    if (i > 0) {
      EXPECT_LE(cells.cell_y(p.y[i - 1]) * cells.nx() + cells.cell_x(p.x[i - 1]),
                cells.cell_y(p.y[i]) * cells.nx() + cells.cell_x(p.x[i]));
    }
  }
  EXPECT_THROW(
      {
        p.x[0] = 5.0;
        cells.sort(p);
      },
      sph::ParticleEscaped);
}

TEST(CellList, EqualsBruteForceWithDummiesAndGhosts) {
  slope::Scene scene = slope::read_scene(std::string(SLOPE_SCENES) + "/gravity_column.toml",
                                         {"sph.dx = 0.1"});
  sph::SphSolver solver(scene);
  solver.setup();
  EXPECT_GT(solver.dummy_count(), 0u);
  EXPECT_GT(solver.ghost_count(), 0u);
  sph::Particles p = solver.particles();
  const double support = 2.0 * solver.smoothing_length();
  sph::CellList cells(-1.0, 5.0, -1.0, 3.5, support);
  // Jitter the real particles so that the lattice's ties do not hide errors.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sph::Kind::real) {
      p.x[i] += u(rng);
      p.y[i] += u(rng);
    }
  expect_cell_list_equals_brute_force(p, cells, support);
}
