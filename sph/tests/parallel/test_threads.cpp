// Thread independence: the SPH step gives the same particles, bit for bit, on 1 and on 2
// OpenMP threads (every pass is a gather that writes only its own particle, and the step's
// reductions are max, which does not depend on the order). Checked on the gravity column,
// elastic and Drucker-Prager (started from the K0 geostatic stress so that particles yield).
// The speed-up on 2 cores is measured by benchmarks/bench_step, not asserted here.
#include "scene.h"
#include "column_verification.h"
#include "sph_solver.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "parallel.h"

namespace {

// dx = 0.025 m: 12800 real particles, above kMinParallelParticles, so two threads do split
// the loops (checked below).
slope::Scene column(bool yielding) {
  std::vector<std::string> ov = {"sph.dx = 0.025"};
  if (yielding) {
    ov.push_back("material.model = \"drucker_prager\"");
    ov.push_back("material.cohesion = 1.0e3");
    ov.push_back("material.friction_angle = 20.0");
  }
  return slope::read_scene(std::string(SLOPE_SCENES) + "/gravity_column.toml", ov);
}

// The exact K0 geostatic stress of the column (reference_solutions.h) on the real particles.
void set_geostatic_stress(sph::SphSolver& s) { sph::set_exact_column_stress(s.particles(), s.scene()); }

sph::Particles run(const slope::Scene& scene, int threads, int steps, bool geostatic) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  sph::SphSolver s(scene);
  s.setup();
  EXPECT_GE(s.particles().size(), sph::kMinParallelParticles);  // the loops do run in parallel
  if (geostatic) set_geostatic_stress(s);
  for (int i = 0; i < steps; ++i) s.step();
  omp_set_num_threads(saved);
  return s.particles();
}

template <typename T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expect_bitwise_equal(sph::Particles& a, sph::Particles& b) {
  ASSERT_EQ(a.size(), b.size());
  std::vector<const std::vector<double>*> fb;
  b.for_each_double_field([&](const char*, std::vector<double>& v) { fb.push_back(&v); });
  size_t k = 0;
  a.for_each_double_field([&](const char* name, std::vector<double>& v) {
    const std::vector<double>& w = *fb[k++];
    if (bitwise_equal(v, w)) return;
    size_t i = 0;
    while (i < v.size() && std::memcmp(&v[i], &w[i], sizeof(double)) == 0) ++i;
    ADD_FAILURE() << "field " << name << " differs first at particle " << i << ": " << v[i]
                  << " (1 thread) vs " << w[i] << " (2 threads)";
  });
  EXPECT_TRUE(bitwise_equal(a.id, b.id));
  EXPECT_TRUE(bitwise_equal(a.kind, b.kind));
  EXPECT_TRUE(bitwise_equal(a.state, b.state));
  EXPECT_TRUE(bitwise_equal(a.source, b.source));
  EXPECT_TRUE(bitwise_equal(a.wall, b.wall));
}

}  // namespace

TEST(Threads, ElasticColumnIsBitwiseEqualOnOneAndTwoThreads) {
  const slope::Scene scene = column(false);
  sph::Particles one = run(scene, 1, 20, false), two = run(scene, 2, 20, false);
  expect_bitwise_equal(one, two);
  double vmax = 0;
  for (size_t i = 0; i < one.size(); ++i) vmax = std::max(vmax, std::abs(one.vy[i]));
  EXPECT_GT(vmax, 0.0);  // the particles have moved: the comparison is not vacuous
}

TEST(Threads, YieldingColumnIsBitwiseEqualOnOneAndTwoThreads) {
  const slope::Scene scene = column(true);
  sph::Particles one = run(scene, 1, 20, true), two = run(scene, 2, 20, true);
  expect_bitwise_equal(one, two);
  size_t plastic = 0;
  for (size_t i = 0; i < one.size(); ++i) plastic += one.kind[i] == sph::Kind::real && one.state[i] != 0;
  EXPECT_GT(plastic, 0u);  // the plastic branches ran
}

namespace {

// The blocks of a WorkPartition (parallel.h): contiguous, covering [0, n) in order, each of
// about W / T work: a block's work differs from the share W / T by less than the largest
// weight (the cut falls at a particle boundary).
TEST(WorkPartition, BlocksAreContiguousAndOfEqualWork) {
  const size_t n = 1000;
  std::vector<uint64_t> w(n);
  for (size_t i = 0; i < n; ++i) w[i] = (i % 7 == 0) ? 0 : 1 + (i * 37) % 29;  // zeros too
  sph::WorkPartition part;
  part.assign(n, [&](size_t i) { return w[i]; });
  uint64_t total = 0, largest = 0;
  for (uint64_t x : w) {
    total += x;
    largest = std::max(largest, x);
  }
  for (int team : {1, 2, 3, 7}) {
    size_t expect_first = 0;
    for (int t = 0; t < team; ++t) {
      const auto [first, last] = part.block(t, team, n);
      EXPECT_EQ(first, expect_first);
      EXPECT_LE(first, last);
      uint64_t work = 0;
      for (size_t i = first; i < last; ++i) work += w[i];
      const double share = static_cast<double>(total) / team;
      EXPECT_LT(std::abs(static_cast<double>(work) - share), static_cast<double>(largest))
          << "team " << team << " block " << t;
      expect_first = last;
    }
    EXPECT_EQ(expect_first, n);
  }
  // Assigned for another n (or all zero): blocks of equal length.
  EXPECT_EQ(part.block(1, 2, 10), (std::pair<size_t, size_t>{5, 10}));
  sph::WorkPartition zeros;
  zeros.assign(8, [](size_t) { return 0; });
  EXPECT_EQ(zeros.block(0, 2, 8), (std::pair<size_t, size_t>{0, 4}));
}

// rebalance(): a thread that needs twice the time per unit of work gets half the share of the
// other, approached by the gain 1/4 per call (the model machine's times are exact here).
TEST(WorkPartition, SharesFollowTheMeasuredSpeed) {
  const size_t n = 10000;
  sph::WorkPartition part;
  part.assign(n, [](size_t) { return 1; });
  EXPECT_DOUBLE_EQ(part.share(0, 2), 0.5);
  for (int step = 0; step < 40; ++step) {
    part.begin_measurement(2);
    for (int t = 0; t < 2; ++t) {
      const auto [first, last] = part.block(t, 2, n);
      const double cost_per_particle = t == 0 ? 1e-9 : 2e-9;
      part.record(t, cost_per_particle * static_cast<double>(last - first), first, last);
    }
    part.rebalance();
  }
  std::printf("shares after 40 steps: %.4f %.4f\n", part.share(0, 2), part.share(1, 2));
  EXPECT_NEAR(part.share(0, 2), 2.0 / 3.0, 1e-3);
  const auto [first, last] = part.block(0, 2, n);
  EXPECT_EQ(first, 0u);
  EXPECT_NEAR(static_cast<double>(last), 2.0 / 3.0 * n, 2.0);
  // A team of another size is not affected: equal blocks until measured.
  EXPECT_DOUBLE_EQ(part.share(1, 3), 1.0 / 3.0);
  // A step on one thread leaves the shares of two as they were.
  part.begin_measurement(1);
  part.record(0, 1e-3, 0, n);
  part.rebalance();
  EXPECT_NEAR(part.share(0, 2), 2.0 / 3.0, 1e-3);
}

// Shares per loop: two loops whose costs are unequal in opposite ways (thread 0 twice as slow
// per unit of work in loop a, thread 1 in loop b) each get the shares that equalise their own
// times, 1/3 : 2/3 and 2/3 : 1/3, while the shares of all loops together stay at 1/2 (the
// two loops' work and time summed are equal for both threads). With one set of shares for
// both, each loop would keep the threads waiting a third of its time at its end.
TEST(WorkPartition, EachLoopHasItsOwnShares) {
  const size_t n = 9000;
  sph::WorkPartition part;
  part.assign(n, [](size_t) { return 1; });
  const int a = sph::WorkPartition::new_loop(), b = sph::WorkPartition::new_loop();
  ASSERT_NE(a, b);
  for (int step = 0; step < 60; ++step) {
    for (const int loop : {a, b}) {
      part.begin_measurement(2, loop);
      for (int t = 0; t < 2; ++t) {
        const auto [first, last] = part.block(t, 2, n, loop);
        const double slow = (loop == a) == (t == 0) ? 2e-9 : 1e-9;
        part.record(t, slow * static_cast<double>(last - first), first, last, loop);
      }
    }
    part.rebalance();
  }
  std::printf("shares of loop a: %.4f %.4f, of loop b: %.4f %.4f, of all: %.4f %.4f\n",
              part.share(0, 2, a), part.share(1, 2, a), part.share(0, 2, b), part.share(1, 2, b),
              part.share(0, 2), part.share(1, 2));
  EXPECT_NEAR(part.share(0, 2, a), 1.0 / 3.0, 1e-3);
  EXPECT_NEAR(part.share(0, 2, b), 2.0 / 3.0, 1e-3);
  EXPECT_NEAR(part.share(0, 2), 0.5, 1e-3);
  EXPECT_NEAR(static_cast<double>(part.block(0, 2, n, a).second), n / 3.0, 2.0);
  EXPECT_NEAR(static_cast<double>(part.block(0, 2, n, b).second), 2.0 * n / 3.0, 2.0);
  // A loop not yet measured takes the shares of all loops.
  EXPECT_EQ(part.block(0, 2, n, sph::WorkPartition::new_loop()).second, part.block(0, 2, n).second);
}

}  // namespace
