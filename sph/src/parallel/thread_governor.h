// The team size of a solver's steps, chosen from their measured wall time, so that a run on
// several threads is never slower than on one: with another process busy on one of the cores
// the threads wait for each other at the end of every loop, and a small scene gains less from
// a second thread than a barrier costs.
//
// Owns the rule. It keeps the wall times of the last kSamples measured steps on one thread and
// on the full team (omp_get_max_threads()), takes each team's median (the mean while it has
// two), and prefers the full team only when its median is below kMargin times one thread's. A
// median, because a single step held up by the operating system (3 times the usual time, seen
// on the three-crack slope) moved the average t_avg <- (t_avg + t) / 2 used before past the
// margin and kept the run on one thread until the next probe, hundreds of steps later:
//  - the first 2 kProbe steps measure both (one thread first);
//  - the first step after a change of team is not measured: it pays for moving the particle
//    data between the cores' caches (and, the first time, for starting the threads), which
//    biased every probe towards the team that ran before it;
//  - nor is a step that the caller marks as not comparable (the solver: a step that rebuilt
//    the neighbour list, which sorts every field on one thread and costs several ordinary
//    steps; taken into one team's average it made that team look slower, and a collapse,
//    which rebuilds every few steps, ran mostly on the wrong team);
//  - after that every step runs on the team with the smaller median, except kProbe steps
//    after every `period` steps, which run on the other team to keep its average fresh. The
//    period starts at kPeriod and doubles, up to kMaxPeriod, each time a probe confirms the
//    choice, and falls back to kPeriod when a probe overturns it: a probe of the wrong team
//    can cost many steps' time (a team whose threads spin at barriers while another process
//    holds a core), so a settled choice is probed rarely (3 / 800 of the steps). A choice
//    that changes between probes (the measured team became slower) sets the period to
//    kRecheck, so that the other team is measured again soon: most such changes are a few
//    slow steps (on this machine a 2-thread row of the elastic column at 1e5 took 1.5 times
//    its time for one repetition of 6 steps), after which the team left was the faster one
//    again; with kPeriod the run stayed 50 steps on one thread at half the speed.
//  - it goes from one thread to the full team (a probe, or the first measurement) only where
//    the machine has the cores free: the tasks of other processes runnable now (Linux's
//    /proc/stat procs_running less this process's running threads) leave at least the full
//    team's number of its CPUs idle.
//    A look reads the load at up to kLoadReads steps in a row and finds room if one read
//    does (a busy process is there at every read, a passing task is not).
//    Otherwise it stays on one thread and looks again kPeriod steps later. The probes of the
//    full team while a busy loop held a core kept 2-thread runs of the three-crack slope at
//    0.95 of a 1-thread run's speed (benchmarks/thread_contention.sh). Where /proc/stat
//    cannot be read it measures as before.
// The results do not depend on the team size (parallel.h), so the choice changes the speed
// only. SLOPE_ADAPTIVE_THREADS=0 in the environment switches the rule off (always the full
// team), for measurements.
#pragma once

#include <algorithm>

namespace sph {

// Tasks runnable on the machine now, the caller included, and its CPUs; {0, 0}: unknown. `own`:
// how many of the runnable tasks are threads of this process (at least the caller). An idle
// OpenMP worker spins for some tens of microseconds after a parallel region
// (omp_environment.h), and a look taken then must not count it as another process's task.
// (The failed look caught on an idle machine was not this: 3 runnable tasks, 1 of them ours.)
struct MachineLoad {
  int runnable = 0;
  int cpus = 0;
  int own = 1;
  // Runnable tasks of other processes.
  int others() const { return std::max(runnable - std::max(own, 1), 0); }
};
// From Linux's /proc/stat (procs_running and the cpuN lines) and /proc/self/task/*/stat (the
// state of this process's threads); {0, 0} where /proc/stat cannot be read.
MachineLoad read_machine_load();

class ThreadGovernor {
public:
  static constexpr long kPeriod = 50;
  static constexpr long kRecheck = 10;  // steps to the next probe after a change between probes
  static constexpr long kMaxPeriod = 800;
  static constexpr long kProbe = 3;  // steps per probe, the first of them not measured
  static constexpr double kMargin = 0.85;
  static constexpr int kSamples = 3;  // step times kept per team
  static constexpr int kLoadReads = 3;  // reads of the machine's load per look, one per step

  ThreadGovernor();
  // The team size of the next step (call set_team_size with it).
  int begin_step();
  // The wall time the step took; comparable = false leaves it out of the averages (a step
  // with extra work that the next steps do not have).
  void end_step(double seconds, bool comparable = true);
  // Steps run on one thread and on the full team (full team > 1) so far.
  long steps_on_one() const { return steps_on_one_; }
  long steps_on_full() const { return steps_on_full_; }
  bool adaptive() const { return adaptive_; }
  // The team the governor prefers now (1 or the full team; 0 before it has measured both).
  int preferred() const;
  // Where the machine's load is read from (tests give a model machine).
  void set_load_source(MachineLoad (*source)()) { load_source_ = source; }
  // How often the load was read (a probe or first measurement about to start).
  long load_looks() const { return load_looks_; }

private:
  bool adaptive_ = true;
  long steps_ = 0;                // steps measured
  long period_ = kPeriod;         // steps between probes
  long since_probe_ = 0;          // steps since the last probe ended
  long probing_ = 0;              // probe steps left to run
  int before_probe_ = 0;          // the preferred team when the probe began
  int team_ = 1;                  // team of the step in progress
  int last_team_ = 0;             // team of the step before it (0: none yet)
  int full_ = 1;                  // the full team of the step in progress
  // The last kSamples step times of each team (s), a ring.
  struct Samples {
    double t[kSamples] = {};
    int count = 0;  // samples held, at most kSamples
    int next = 0;   // slot of the next sample (the oldest once full)
    void add(double seconds) {
      t[next] = seconds;
      next = (next + 1) % kSamples;
      count = std::min(count + 1, kSamples);
    }
    double typical() const;  // median (mean of two); < 0 when empty
  };
  Samples one_, full_team_;
  int last_preferred_ = 0;
  long steps_on_one_ = 0, steps_on_full_ = 0;
  MachineLoad (*load_source_)() = read_machine_load;
  long next_look_ = 0;   // no look at the load before this step (the last look found no room)
  long load_looks_ = 0;
  int reads_left_ = 0;   // reads left to the look in progress (0: none in progress)
  bool room_for_team();  // whether the full team's other threads find idle CPUs
};

}  // namespace sph
