#include "srf_search.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sph {

namespace {

struct Bracket {
  double stable = -INFINITY, failed = INFINITY;
  void add(double srf, bool f) {
    if (f) failed = std::min(failed, srf);
    else stable = std::max(stable, srf);
  }
};

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

SrfSearchResult search_factor_of_safety(const slope::StrengthReduction& plan, int batch,
                                        const SrfBatchEvaluator& evaluate) {
  SrfSearchResult r;
  Bracket b;
  batch = std::max(1, batch);
  auto run = [&](std::vector<double> srfs) {
    const std::vector<bool> failed = evaluate(srfs);
    for (size_t k = 0; k < srfs.size(); ++k) {
      r.tried.emplace_back(srfs[k], failed[k]);
      b.add(srfs[k], failed[k]);
    }
  };
  const double start = std::clamp(1.0, plan.min, plan.max);
  const double eps = 1e-9;

  // Bracketing: upwards from the start while stable, downwards while failed.
  double next_up = start, next_down = start;
  bool first = true;
  while (!(std::isfinite(b.stable) && std::isfinite(b.failed))) {
    std::vector<double> srfs;
    const bool go_up = first || !std::isfinite(b.failed);
    for (int k = 0; k < batch; ++k) {
      if (go_up) {
        if (next_up > plan.max + eps) break;
        srfs.push_back(std::min(next_up, plan.max));
        next_up = srfs.back() + plan.step;
        if (first) next_down = start - plan.step;
      } else {
        if (next_down < plan.min - eps) break;
        srfs.push_back(std::max(next_down, plan.min));
        next_down = srfs.back() - plan.step;
      }
    }
    first = false;
    if (srfs.empty()) break;
    // The paper's plan steps one SRF at a time in order, and stops at the first failure.
    run(srfs);
    if (plan.plan == slope::SrfPlan::paper && std::isfinite(b.failed) && std::isfinite(b.stable)) break;
    if (go_up && std::isfinite(b.failed) && !std::isfinite(b.stable)) {
      // Failed already at the start: continue downwards from below it.
      next_down = std::min(next_down, b.failed - plan.step);
    }
  }
  if (!std::isfinite(b.failed)) {
    r.message = "stable at every SRF tried up to strength_reduction.max = " + fmt(plan.max) +
                ": the factor of safety is above it";
    r.stable = b.stable;
    return r;
  }
  if (!std::isfinite(b.stable)) {
    r.message = "failed at every SRF tried down to strength_reduction.min = " + fmt(plan.min) +
                ": the factor of safety is below it";
    r.failed = b.failed;
    return r;
  }
  if (plan.plan == slope::SrfPlan::bisect) {
    while (b.failed - b.stable > plan.tolerance + eps) {
      std::vector<double> srfs;
      for (int k = 1; k <= batch; ++k)
        srfs.push_back(b.stable + (b.failed - b.stable) * k / (batch + 1));
      run(srfs);
    }
    r.fos = 0.5 * (b.stable + b.failed);
  } else {
    r.fos = b.failed;  // the paper: the SRF at which the failure appears
  }
  r.bracketed = true;
  r.stable = b.stable;
  r.failed = b.failed;
  return r;
}

}  // namespace sph
