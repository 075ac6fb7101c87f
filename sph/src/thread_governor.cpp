#include "thread_governor.h"

#include <omp.h>

#include <cstdlib>
#include <cstring>

namespace sph {

ThreadGovernor::ThreadGovernor() {
  const char* env = std::getenv("SLOPE_ADAPTIVE_THREADS");
  adaptive_ = !(env && std::strcmp(env, "0") == 0);
}

int ThreadGovernor::begin_step() {
  const int full = omp_get_max_threads();
  if (!adaptive_ || full <= 1) return team_ = full;
  if (phase_ < kTrial) return team_ = 1;
  if (phase_ < 2 * kTrial) return team_ = full;
  return team_ = chosen_ > 0 ? chosen_ : full;
}

void ThreadGovernor::end_step(double seconds) {
  if (!adaptive_ || omp_get_max_threads() <= 1) return;
  if (phase_ < kTrial) {
    t_one_ = phase_ == 0 ? seconds : t_one_ + seconds;
  } else if (phase_ < 2 * kTrial) {
    t_full_ = phase_ == kTrial ? seconds : t_full_ + seconds;
    if (phase_ == 2 * kTrial - 1) chosen_ = t_one_ < t_full_ ? 1 : team_;
  }
  if (++phase_ == kPeriod) phase_ = 0;
}

}  // namespace sph
