// Progress lines of long runs: step, simulated time, dt, max velocity and ETA, and an optional
// note of the caller's (an SRF run's displacement).
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

namespace sph {

class Progress {
public:
  // every_steps > 0: a line every so many steps; else one every every_seconds of wall time.
  Progress(std::string stage, double t_begin, double t_end, bool quiet, int every_steps, double every_seconds = 2.0)
      : stage_(std::move(stage)), t0_(t_begin), t1_(t_end), quiet_(quiet), every_(every_steps),
        every_seconds_(every_seconds), start_(std::chrono::steady_clock::now()), last_(start_) {}

  // Whether a line is due at this step (cheap: callers build their note only then).
  bool due(long step) const {
    if (quiet_) return false;
    return every_ > 0 ? step % every_ == 0
                      : std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count() >= every_seconds_;
  }

  void update(long step, double t, double dt, double vmax, const std::string& note = {}) {
    if (due(step)) print(step, t, dt, vmax, note);
  }

  // The line; the ETA assumes the run goes on to t_end at its rate so far.
  void print(long step, double t, double dt, double vmax, const std::string& note = {}) {
    const auto now = std::chrono::steady_clock::now();
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double done = std::clamp((t - t0_) / std::max(1e-30, t1_ - t0_), 0.0, 1.0);
    const double eta = done > 0 ? elapsed * (1.0 - done) / done : 0.0;
    std::printf("[%s] step %8ld  t = %8.4f s  dt = %.3e s  vmax = %.3e m/s  %5.1f%%  ETA %.0f s%s%s\n",
                stage_.c_str(), step, t, dt, vmax, 100.0 * done, eta, note.empty() ? "" : "  ", note.c_str());
    std::fflush(stdout);
  }

private:
  std::string stage_;
  double t0_, t1_;
  bool quiet_;
  int every_;
  double every_seconds_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace sph
