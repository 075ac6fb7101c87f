// Progress lines of long runs: step, simulated time, dt, max velocity and ETA.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace sph {

class Progress {
public:
  Progress(std::string stage, double t_begin, double t_end, bool quiet, int every_steps)
      : stage_(std::move(stage)), t0_(t_begin), t1_(t_end), quiet_(quiet), every_(every_steps),
        start_(std::chrono::steady_clock::now()), last_(start_) {}

  void update(long step, double t, double dt, double vmax) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    const bool due = every_ > 0 ? step % every_ == 0
                                : std::chrono::duration<double>(now - last_).count() >= 2.0;
    if (!due) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double done = (t - t0_) / std::max(1e-30, t1_ - t0_);
    const double eta = done > 0 ? elapsed * (1.0 - done) / done : 0.0;
    std::printf("[%s] step %8ld  t = %8.4f s  dt = %.3e s  vmax = %.3e m/s  %5.1f%%  ETA %.0f s\n",
                stage_.c_str(), step, t, dt, vmax, 100.0 * done, eta);
    std::fflush(stdout);
  }

private:
  std::string stage_;
  double t0_, t1_;
  bool quiet_;
  int every_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace sph
