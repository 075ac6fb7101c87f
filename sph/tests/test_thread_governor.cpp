// The thread governor's rule (sph/src/thread_governor.h) on synthetic step times: a model
// machine whose step takes t1 on one thread and t2 on the full team, and whose first step
// after a change of team costs more: `to_full` times on changing to the full team (a sleeping
// worker woken, its half of the particle data brought into its core's caches), `to_one` times
// on changing back. The governor sees only those times, through end_step.
#include "thread_governor.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <cstdio>
#include <cstdlib>

namespace {

struct Model {
  double t1, t2, to_full, to_one;
};

// Runs `steps` steps; returns the fraction of them run on the full team after the first 200.
double full_team_share(const Model& m, long steps) {
  sph::ThreadGovernor g;
  int last = 0;
  long full = 0, counted = 0;
  for (long s = 0; s < steps; ++s) {
    const int team = g.begin_step();
    double t = team == 1 ? m.t1 : m.t2;
    if (team != last && last != 0) t *= team == 1 ? m.to_one : m.to_full;
    last = team;
    g.end_step(t);
    if (s >= 200) {
      ++counted;
      full += team > 1;
    }
  }
  return static_cast<double>(full) / static_cast<double>(counted);
}

class ThreadGovernorTest : public ::testing::Test {
protected:
  void SetUp() override {
    saved_ = omp_get_max_threads();
    omp_set_num_threads(2);
    unsetenv("SLOPE_ADAPTIVE_THREADS");
  }
  void TearDown() override { omp_set_num_threads(saved_); }
  int saved_ = 1;
};

// Two threads 1.5 times faster, the first step on them after a change 4 times slower. Before
// that step was left unmeasured, the average of a probe of the full team, a <- (a + t) / 2
// over its steps, settled at a = 4/3 t1 (the fixed point of a <- ((a + 4 t2) / 2 + t2) / 2),
// never below 0.85 t1: the governor stayed on one thread for good (share 0.003 measured).
TEST_F(ThreadGovernorTest, FasterTeamIsChosenDespiteTheCostOfSwitchingToIt) {
  const double share = full_team_share({1.0e-3, 1.0e-3 / 1.5, 4.0, 1.0}, 5000);
  std::printf("t2 = t1 / 1.5, switching to 2 threads 4x: %.3f of the steps on 2 threads\n", share);
  EXPECT_GT(share, 0.99);  // all but the probes of one thread (3 steps in 800 once settled)
}

// The same with the cost on both changes.
TEST_F(ThreadGovernorTest, FasterTeamIsChosenWhenBothChangesCost) {
  const double share = full_team_share({1.0e-3, 1.0e-3 / 1.5, 3.0, 3.0}, 5000);
  std::printf("t2 = t1 / 1.5, both changes 3x: %.3f of the steps on 2 threads\n", share);
  EXPECT_GT(share, 0.99);
}

// Two threads slower (another process holds a core): one thread, but for the probes.
TEST_F(ThreadGovernorTest, SlowerTeamIsAvoided) {
  const double share = full_team_share({1.0e-3, 2.0e-3, 3.0, 3.0}, 5000);
  std::printf("t2 = 2 t1, both changes 3x: %.3f of the steps on 2 threads\n", share);
  EXPECT_LT(share, 0.01);
}

// A team less than 15 % faster is not worth it (the margin): one thread.
TEST_F(ThreadGovernorTest, MarginallyFasterTeamIsNotChosen) {
  const double share = full_team_share({1.0e-3, 0.95e-3, 1.0, 1.0}, 5000);
  std::printf("t2 = 0.95 t1: %.3f of the steps on 2 threads\n", share);
  EXPECT_LT(share, 0.01);
}

// SLOPE_ADAPTIVE_THREADS=0: always the full team.
TEST_F(ThreadGovernorTest, SwitchedOffAlwaysRunsTheFullTeam) {
  setenv("SLOPE_ADAPTIVE_THREADS", "0", 1);
  const double share = full_team_share({1.0e-3, 2.0e-3, 3.0, 3.0}, 1000);
  unsetenv("SLOPE_ADAPTIVE_THREADS");
  EXPECT_EQ(share, 1.0);
}

}  // namespace
