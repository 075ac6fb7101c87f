// The team size of a solver's steps, chosen from their measured wall time, so that a run on
// several threads is never slower than on one: with another process busy on one of the cores
// the threads wait for each other at the end of every loop, and a small scene gains less from
// a second thread than a barrier costs.
//
// Owns the rule: every kPeriod steps, kTrial steps run on one thread and kTrial on the full
// team (omp_get_max_threads()); the following steps run on whichever took less wall time per
// step. The results do not depend on the team size (parallel.h), so the choice changes the
// speed only. SLOPE_ADAPTIVE_THREADS=0 in the environment switches the rule off (always the
// full team), for measurements.
#pragma once

namespace sph {

class ThreadGovernor {
public:
  static constexpr long kPeriod = 200;
  static constexpr long kTrial = 3;

  ThreadGovernor();
  // The team size of the next step (call set_team_size with it).
  int begin_step();
  // The wall time the step took.
  void end_step(double seconds);
  bool adaptive() const { return adaptive_; }
  int chosen() const { return chosen_; }

private:
  bool adaptive_ = true;
  long phase_ = 0;      // step within the period
  int team_ = 1;        // team of the step in progress
  int chosen_ = 0;      // 0: the full team
  double t_one_ = 0.0, t_full_ = 0.0;
};

}  // namespace sph
