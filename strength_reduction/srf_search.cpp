// Strength-reduction search (see srf_search.h).
#include "srf_search.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace slope::srm {

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

SearchResult search_factor_of_safety(const StrengthReduction& plan, int batch, const BatchRunner& run,
                                     const std::function<void(const std::vector<SrfRun>&)>& on_batch,
                                     bool interpolate) {
  SearchResult r;
  batch = std::max(1, batch);
  auto run_batch = [&](const std::vector<double>& srfs) {
    std::vector<SrfRun> done = run(srfs);
    for (SrfRun& d : done) {
      if (d.failed) r.failed = std::min(r.failed, d.srf);
      else r.stable = std::max(r.stable, d.srf);
      r.runs.push_back(std::move(d));
    }
    if (on_batch) on_batch(r.runs);
  };
  auto have_bracket = [&]() { return std::isfinite(r.stable) && std::isfinite(r.failed); };
  const double start = std::clamp(1.0, plan.min, plan.max);
  const double eps = 1e-9;

  // Stepping: upwards from the start while stable, downwards while failed.
  double next_up = start, next_down = start - plan.step;
  bool reached_max = false, reached_min = start <= plan.min + eps;  // the start is tried first
  bool first = true;
  while (!have_bracket()) {
    const bool go_up = first || !std::isfinite(r.failed);
    std::vector<double> srfs;
    // A step past an end of the range lands on the end itself, once: "stable up to max" and
    // "failed down to min" are said only of a search that tried that end.
    for (int k = 0; k < batch; ++k) {
      if (go_up) {
        if (reached_max) break;
        srfs.push_back(std::min(next_up, plan.max));
        reached_max = srfs.back() >= plan.max - eps;
        next_up = srfs.back() + plan.step;
      } else {
        if (reached_min) break;
        srfs.push_back(std::max(next_down, plan.min));
        reached_min = srfs.back() <= plan.min + eps;
        next_down = srfs.back() - plan.step;
      }
    }
    first = false;
    if (srfs.empty()) break;
    run_batch(srfs);
    // Failed already at the start: continue downwards from below the smallest failure.
    if (go_up && std::isfinite(r.failed) && !std::isfinite(r.stable))
      next_down = std::min(next_down, r.failed - plan.step);
  }
  if (!std::isfinite(r.failed)) {
    r.message = "stable at every SRF tried up to strength_reduction.max = " + fmt(plan.max) +
                ": the factor of safety is above it";
    return r;
  }
  if (!std::isfinite(r.stable)) {
    r.message = "failed at every SRF tried down to strength_reduction.min = " + fmt(plan.min) +
                ": the factor of safety is below it";
    return r;
  }
  if (plan.plan == SrfPlan::bisect) {
    auto indicator_at = [&](double srf) {
      for (const SrfRun& x : r.runs)
        if (x.srf == srf) return x.indicator;
      return static_cast<double>(NAN);
    };
    bool equal_spacing = !interpolate;
    while (r.failed - r.stable > plan.tolerance + eps) {
      const double lo = r.stable, hi = r.failed, width = hi - lo;
      const double a = indicator_at(lo), b = indicator_at(hi);
      const bool interpolated = !equal_spacing && std::isfinite(a) && std::isfinite(b) && a < 0 && b > 0;
      std::vector<double> srfs;
      if (interpolated) {
        // Around the interpolated zero, 0.9 tolerance apart (batch >= 2: the zero lies between
        // two of them if the interpolation is good to (batch - 1) 0.45 tolerance), kept a
        // twentieth of the bracket inside its ends.
        const double root = lo + width * (-a) / (b - a);
        const double g = 0.9 * plan.tolerance, margin = 0.05 * width;
        for (int k = 0; k < batch; ++k) {
          const double p = std::clamp(root + (k - 0.5 * (batch - 1)) * g, lo + margin, hi - margin);
          if (srfs.empty() || p > srfs.back() + 1e-12) srfs.push_back(p);
        }
      } else {
        for (int k = 1; k <= batch; ++k) srfs.push_back(lo + width * k / (batch + 1));
      }
      run_batch(srfs);
      // Safeguard: an interpolated batch that did not halve the bracket is followed by an
      // equally spaced one, then interpolation again.
      equal_spacing = !interpolate || (interpolated && r.failed - r.stable > 0.5 * width);
    }
    r.fos = 0.5 * (r.stable + r.failed);
  } else {
    r.fos = r.failed;  // the paper: the SRF at which the failure appears
  }
  r.bracketed = true;
  return r;
}

}  // namespace slope::srm
