// The thread governor's rule (sph/src/parallel/thread_governor.h) on synthetic step times: a model
// machine whose step takes t1 on one thread and t2 on the full team, and whose first step
// after a change of team costs more: `to_full` times on changing to the full team (a sleeping
// worker woken, its half of the particle data brought into its core's caches), `to_one` times
// on changing back. The governor sees only those times, through end_step.
#include "thread_governor.h"

#include <gtest/gtest.h>

#include <omp.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include <unistd.h>

namespace {

sph::MachineLoad idle_machine() { return {1, 2}; }    // this thread alone on 2 CPUs
sph::MachineLoad busy_machine() { return {2, 2}; }    // another process on the other CPU
// This thread and this process's OpenMP worker, still spinning after a 2-thread region.
sph::MachineLoad own_worker_spinning() { return {2, 2, 2}; }

struct Model {
  double t1, t2, to_full, to_one;
  long spike_every = 0;  // every spike_every-th step takes spike times as long (0: none)
  double spike = 1.0;
  sph::MachineLoad (*load)() = idle_machine;
};

// Runs `steps` steps; returns the fraction of them run on the full team after the first 200.
double full_team_share(const Model& m, long steps, long* looks = nullptr) {
  sph::ThreadGovernor g;
  g.set_load_source(m.load);
  int last = 0;
  long full = 0, counted = 0;
  for (long s = 0; s < steps; ++s) {
    const int team = g.begin_step();
    double t = team == 1 ? m.t1 : m.t2;
    if (team != last && last != 0) t *= team == 1 ? m.to_one : m.to_full;
    if (m.spike_every > 0 && s % m.spike_every == m.spike_every - 1) t *= m.spike;
    last = team;
    g.end_step(t);
    if (s >= 200) {
      ++counted;
      full += team > 1;
    }
  }
  if (looks) *looks = g.load_looks();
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

// A step now and then held up by the operating system (3 times as long, whichever team runs
// it; seen on the three-crack slope) must not send the run to one thread: the rule takes the
// median of a team's last steps. With the average (t_avg + t) / 2 used before, one such step
// on 2 threads 1.7 times faster (3 x 0.59 = 1.76 t1, average 1.18 t1) chose one thread until
// the next probe, up to 800 steps later: 0.70 of the steps on 2 threads here (measured).
TEST_F(ThreadGovernorTest, SingleSlowStepsDoNotChangeTheTeam) {
  Model m{1.0e-3, 1.0e-3 / 1.7, 1.0, 1.0};
  m.spike_every = 997;
  m.spike = 3.0;
  const double share = full_team_share(m, 6000);
  std::printf("t2 = t1 / 1.7, every 997th step 3x: %.3f of the steps on 2 threads\n", share);
  EXPECT_GT(share, 0.99);
}

// Another process busy on the other CPU: the full team is never tried (before, every probe
// ran it: 3 steps in 50 to 800), and the load is looked at once per kPeriod steps.
TEST_F(ThreadGovernorTest, FullTeamIsNotTriedWhileTheMachineIsBusy) {
  Model m{1.0e-3, 10.0e-3, 3.0, 3.0};
  m.load = busy_machine;
  long looks = 0;
  const double share = full_team_share(m, 5000, &looks);
  std::printf("busy machine: %.4f of the steps on 2 threads, %ld looks at the load\n", share, looks);
  EXPECT_EQ(share, 0.0);
  EXPECT_LE(looks, 5000 / sph::ThreadGovernor::kPeriod + 1);
  // The same machine idle measures both teams and keeps the faster (one thread here).
  m.load = idle_machine;
  EXPECT_LT(full_team_share(m, 5000), 0.01);
}

// Reading the real machine's load gives a count that includes the caller, on as many CPUs as
// the system has online.
TEST_F(ThreadGovernorTest, MachineLoadCountsTheCaller) {
  if (std::FILE* f = std::fopen("/proc/stat", "r")) std::fclose(f);
  else GTEST_SKIP() << "no /proc/stat";
  const sph::MachineLoad load = sph::read_machine_load();
  std::printf("runnable %d on %d CPUs\n", load.runnable, load.cpus);
  EXPECT_GE(load.runnable, 1);
  EXPECT_EQ(load.cpus, static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)));
}

// A few slow steps in a row on the full team (the other core taken away for a moment: on this
// machine a 6-step repetition of the elastic column at 1e5 took 1.5 times its usual time) send
// the run to one thread, rightly while they last; afterwards the full team must be measured
// again soon, not a whole kPeriod later. Two threads 2x faster; steps 500-505 on the full team
// 3x their time; counted: the steps on one thread from step 506 to 600.
TEST_F(ThreadGovernorTest, ShortSlowSpellIsRecheckedSoon) {
  sph::ThreadGovernor g;
  g.set_load_source(idle_machine);
  long on_one_after = 0;
  int last = 0;
  for (long s = 0; s < 600; ++s) {
    const int team = g.begin_step();
    double t = team == 1 ? 2.0e-3 : 1.0e-3;
    if (team != last && last != 0) t *= 1.5;
    if (team > 1 && s >= 500 && s < 506) t *= 3.0;
    last = team;
    g.end_step(t);
    if (s >= 506) on_one_after += team == 1;
  }
  std::printf("steps on one thread in the 94 after a 6-step slow spell: %ld\n", on_one_after);
  // 9 measured; with kPeriod (50) as the recheck period, 46.
  EXPECT_LE(on_one_after, 20);
}

// A runnable task that is a thread of this process (an OpenMP worker spinning after the last
// 2-thread region) is not another process: the machine counts as idle, and the faster full
// team is chosen, as on the idle machine.
TEST_F(ThreadGovernorTest, OwnSpinningWorkerIsNotALoad) {
  Model m{2.0e-3, 1.1e-3, 2.0, 2.0};
  m.load = own_worker_spinning;
  const double share = full_team_share(m, 5000);
  std::printf("own worker spinning: %.4f of the steps on 2 threads\n", share);
  EXPECT_GT(share, 0.99);
}

// A task that appears at one read of a look and is gone at the next (a kernel thread, a shell)
// is not a load: the look reads again and finds the other CPU idle.
int g_reads = 0;
sph::MachineLoad passing_task() {  // there at the first read, gone at the next two
  return ++g_reads % 3 == 1 ? sph::MachineLoad{2, 2} : sph::MachineLoad{1, 2};
}
// (With one read per look, the first look, at the first probe, found no room, and the full team
// was first tried kPeriod steps later: first_full 53.)
TEST_F(ThreadGovernorTest, PassingTaskIsNotALoad) {
  g_reads = 0;
  sph::ThreadGovernor g;
  g.set_load_source(passing_task);
  long first_full = -1;
  for (long s = 0; s < 200 && first_full < 0; ++s) {
    const int team = g.begin_step();
    if (team > 1) first_full = s;
    g.end_step(team > 1 ? 1.1e-3 : 2.0e-3);
  }
  std::printf("a task at the first read of the first look: first step on 2 threads %ld\n", first_full);
  // The look at the first probe step (kProbe) finds the task, its second read, a step later,
  // finds room.
  EXPECT_EQ(first_full, sph::ThreadGovernor::kProbe + 1);
}

// The real machine: a second thread of this process, spinning, is counted as this process's.
TEST_F(ThreadGovernorTest, MachineLoadCountsThisProcessThreads) {
  if (access("/proc/self/task", R_OK) != 0) GTEST_SKIP() << "no /proc/self/task";
  std::atomic<bool> stop{false};
  std::thread spinner([&] {
    while (!stop.load(std::memory_order_relaxed)) {
    }
  });
  int own = 0;
  for (int k = 0; k < 200 && own < 2; ++k) {
    own = sph::read_machine_load().own;
    if (own < 2) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  stop = true;
  spinner.join();
  std::printf("threads of this process running: %d\n", own);
  EXPECT_GE(own, 2);
}

// SLOPE_ADAPTIVE_THREADS=0: always the full team.
TEST_F(ThreadGovernorTest, SwitchedOffAlwaysRunsTheFullTeam) {
  setenv("SLOPE_ADAPTIVE_THREADS", "0", 1);
  const double share = full_team_share({1.0e-3, 2.0e-3, 3.0, 3.0}, 1000);
  unsetenv("SLOPE_ADAPTIVE_THREADS");
  EXPECT_EQ(share, 1.0);
}

}  // namespace
