#include "thread_governor.h"

#include <omp.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace sph {

ThreadGovernor::ThreadGovernor() {
  const char* env = std::getenv("SLOPE_ADAPTIVE_THREADS");
  adaptive_ = !(env && std::strcmp(env, "0") == 0);
}

int ThreadGovernor::preferred() const {
  if (avg_one_ < 0.0 || avg_full_ < 0.0) return 0;
  // One thread unless the full team is clearly faster: a wrong full team costs far more
  // (threads waiting at every loop's end) than a wrong single thread (the other core idle).
  return avg_full_ < kMargin * avg_one_ ? full_ : 1;
}

int ThreadGovernor::begin_step() {
  full_ = omp_get_max_threads();
  if (!adaptive_ || full_ <= 1) return team_ = full_;
  if (steps_ < kProbe) return team_ = 1;
  if (steps_ < 2 * kProbe) return team_ = full_;
  const int best = preferred();
  if (probing_ == 0 && since_probe_ >= period_) {
    probing_ = kProbe;
    before_probe_ = best;
  }
  if (probing_ > 0) return team_ = best == 1 ? full_ : 1;
  return team_ = best;
}

void ThreadGovernor::end_step(double seconds) {
  if (!adaptive_ || full_ <= 1) return;
  const bool team_changed = team_ != last_team_;
  last_team_ = team_;
  double& avg = team_ == 1 ? avg_one_ : avg_full_;
  if (!team_changed) avg = avg < 0.0 ? seconds : 0.5 * avg + 0.5 * seconds;
  ++steps_;
  if (probing_ > 0) {
    if (--probing_ == 0) {
      since_probe_ = 0;
      period_ = preferred() == before_probe_ ? std::min(2 * period_, kMaxPeriod) : kPeriod;
    }
  } else {
    ++since_probe_;
  }
}

}  // namespace sph
