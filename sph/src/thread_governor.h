// The team size of a solver's steps, chosen from their measured wall time, so that a run on
// several threads is never slower than on one: with another process busy on one of the cores
// the threads wait for each other at the end of every loop, and a small scene gains less from
// a second thread than a barrier costs.
//
// Owns the rule. It keeps a moving average of the wall time per step on one thread and on the
// full team (omp_get_max_threads()), t_avg <- t (first sample), then (t_avg + t) / 2, and
// prefers the full team only when its average is below kMargin times one thread's:
//  - the first 2 kProbe steps measure both (one thread first);
//  - the first step after a change of team is not measured: it pays for moving the particle
//    data between the cores' caches (and, the first time, for starting the threads), which
//    biased every probe towards the team that ran before it;
//  - after that every step runs on the team with the smaller average, except kProbe steps
//    after every `period` steps, which run on the other team to keep its average fresh. The
//    period starts at kPeriod and doubles, up to kMaxPeriod, each time a probe confirms the
//    choice, and falls back to kPeriod when a probe overturns it: a probe of the wrong team
//    can cost many steps' time (a team whose threads spin at barriers while another process
//    holds a core), so a settled choice is probed rarely (3 / 800 of the steps).
// The results do not depend on the team size (parallel.h), so the choice changes the speed
// only. SLOPE_ADAPTIVE_THREADS=0 in the environment switches the rule off (always the full
// team), for measurements.
#pragma once

namespace sph {

class ThreadGovernor {
public:
  static constexpr long kPeriod = 50;
  static constexpr long kMaxPeriod = 800;
  static constexpr long kProbe = 3;  // steps per probe, the first of them not measured
  static constexpr double kMargin = 0.85;

  ThreadGovernor();
  // The team size of the next step (call set_team_size with it).
  int begin_step();
  // The wall time the step took.
  void end_step(double seconds);
  bool adaptive() const { return adaptive_; }
  // The team the governor prefers now (1 or the full team; 0 before it has measured both).
  int preferred() const;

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
  double avg_one_ = -1.0, avg_full_ = -1.0;  // s per step; < 0: not measured
};

}  // namespace sph
