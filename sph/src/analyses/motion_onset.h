// The onset of a sliding mechanism in one strength-reduction run (the `onset` criterion,
// docs/fos.md, section The onset criterion).
//
// Owns the tests on the feature point's displacement history, samples (t, u) with t ascending
// and u the displacement since the run's start (normalised): the value at a time by linear
// interpolation, and whether the slope accelerates. With the mean speed over the last window w
//
//     v1 = (u(t) - u(t - w)) / w
//
// and over the window before it, v0 = (u(t - w) - u(t - 2w)) / w, the slope accelerates at t
// when v1 > v0 (by more than a relative 1e-9, so that equal speeds stay equal under round-off)
// while it moves: v1 > min_speed and v1 >= peak_fraction times the largest one-window mean speed
// of the run so far (its first response). The last condition keeps the residual motion of a
// slope coming to rest out: at dx 0.1 m on the one-crack slope runs far below the FOS
// rise again at 5-8 % of their first response's speed (docs/fos.md). After a strength reduction a slope below its
// limit load is pushed by an unbalanced force that falls as the stresses redistribute, so its
// speed falls after the first response; a mechanism keeps driving the sliding mass, whose speed
// then rises again. With w one fundamental period the oscillation of the fundamental mode
// averages out of v0 and v1 (a displacement a t + b sin(2 pi t / w) gives v0 = v1 = a).
// Pure functions, tested on synthetic histories (sph/tests/analyses/test_motion_onset.cpp).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace sph {

using DisplacementHistory = std::vector<std::array<double, 2>>;  // (t, u), t ascending

// u at time t by linear interpolation; before the first sample its value, after the last the last.
inline double value_at(const DisplacementHistory& h, double t) {
  auto it = std::lower_bound(h.begin(), h.end(), t,
                             [](const std::array<double, 2>& a, double v) { return a[0] < v; });
  if (it == h.begin()) return h.front()[1];
  if (it == h.end()) return h.back()[1];
  const auto& b = *it;
  const auto& a = *(it - 1);
  return b[0] > a[0] ? a[1] + (b[1] - a[1]) * (t - a[0]) / (b[0] - a[0]) : b[1];
}

// The mean speed over the window ending at t: (u(t) - u(t - w)) / w.
inline double mean_speed(const DisplacementHistory& h, double t, double window) {
  return (value_at(h, t) - value_at(h, t - window)) / window;
}

// The largest mean speed over one window ending at a sample time t >= w (0 if none).
inline double peak_mean_speed(const DisplacementHistory& h, double window) {
  double peak = 0.0;
  for (const auto& s : h)
    if (s[0] >= window) peak = std::max(peak, mean_speed(h, s[0], window));
  return peak;
}

// Whether the slope accelerates at the last sample's time t: v1 > v0 (1 + 1e-9), v1 > min_speed
// and v1 >= peak_fraction * peak_mean_speed, with v1, v0 the mean speeds over [t - w, t] and
// [t - 2w, t - w]. False while t - 2w < from (the first response to the strength reduction is
// not judged).
inline bool accelerating(const DisplacementHistory& h, double window, double from, double min_speed,
                         double peak_fraction = 0.0) {
  if (h.empty() || window <= 0.0) return false;
  const double t = h.back()[0];
  if (t - 2.0 * window < from) return false;
  const double v1 = mean_speed(h, t, window), v0 = mean_speed(h, t - window, window);
  if (!(v1 > v0 + 1e-9 * std::abs(v0) && v1 > min_speed)) return false;
  return peak_fraction <= 0.0 || v1 >= peak_fraction * peak_mean_speed(h, window);
}

// Whether the slope creeps to rest at the last sample's time t: its mean speed over the last
// window at most `ratio` times that over the window ending at t/2, v(t) <= ratio v(t/2), with
// v(t/2) > 0. A speed that falls at least as 2^-1 per doubling of time decays like 1/t or
// faster (ratio 0.5: at 1/t the displacement still grows as ln t, faster than 1/t it converges);
// steady flow keeps v(t) = v(t/2) and a mechanism v(t) > v(t/2). False while t < from or
// t/2 < w.
inline bool creeping_to_rest(const DisplacementHistory& h, double window, double from, double ratio) {
  if (h.empty() || window <= 0.0 || ratio <= 0.0) return false;
  const double t = h.back()[0];
  if (t < from || 0.5 * t < window) return false;
  const double v1 = mean_speed(h, t, window), vh = mean_speed(h, 0.5 * t, window);
  return vh > 0.0 && v1 <= ratio * vh;
}

}  // namespace sph
