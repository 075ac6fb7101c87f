// Strength-reduction plan (see strength_reduction.h).
#include "strength_reduction.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace slope::fem {

namespace {

// Second signal: flags runs whose feature displacement exceeds jump_factor times that of the
// smallest converged SRF, and brackets the first flagged SRF from below.
void displacement_signal(PlanOutcome& out) {
  out.jump.assign(out.runs.size(), false);
  double srf0 = INFINITY;
  for (const SolveResult& r : out.runs)
    if (r.converged && r.srf < srf0) {
      srf0 = r.srf;
      out.reference_displacement = r.feature_displacement_norm;
    }
  if (!std::isfinite(srf0)) return;
  double first_flagged = INFINITY;
  for (size_t i = 0; i < out.runs.size(); ++i) {
    const SolveResult& r = out.runs[i];
    out.jump[i] = !std::isfinite(r.feature_displacement_norm) ||
                  r.feature_displacement_norm > out.jump_factor * out.reference_displacement;
    if (out.jump[i]) first_flagged = std::min(first_flagged, r.srf);
  }
  if (!std::isfinite(first_flagged)) return;
  double below = -INFINITY;
  for (size_t i = 0; i < out.runs.size(); ++i)
    if (!out.jump[i] && out.runs[i].srf < first_flagged) below = std::max(below, out.runs[i].srf);
  if (std::isfinite(below)) {
    out.jump_bracketed = true;
    out.jump_stable = below;
    out.jump_failed = first_flagged;
  }
}

}  // namespace

PlanOutcome run_plan(const StrengthReduction& plan, double jump_factor,
                     const std::function<SolveResult(double)>& solve) {
  PlanOutcome out;
  out.jump_factor = jump_factor;
  auto run = [&](double srf) {
    out.runs.push_back(solve(srf));
    return out.runs.back().converged;
  };
  std::ostringstream msg;
  if (plan.plan == SrfPlan::bisect) {
    if (!run(plan.min)) {
      msg << "cannot bracket the FOS: the slope already fails at strength_reduction.min = " << plan.min;
    } else if (run(plan.max)) {
      msg << "cannot bracket the FOS: the slope is still stable at strength_reduction.max = " << plan.max;
    } else {
      out.bracketed = true;
      out.stable = plan.min;
      out.failed = plan.max;
      while (out.failed - out.stable > plan.tolerance) {
        const double mid = 0.5 * (out.stable + out.failed);
        (run(mid) ? out.stable : out.failed) = mid;
      }
    }
  } else {
    double last_stable = NAN;
    const int n = static_cast<int>(std::floor((plan.max - plan.min) / plan.step + 1e-9));
    for (int k = 0; k <= n; ++k) {
      const double srf = plan.min + k * plan.step;
      if (run(srf)) {
        last_stable = srf;
        continue;
      }
      if (std::isnan(last_stable)) {
        msg << "cannot bracket the FOS: the slope already fails at strength_reduction.min = " << plan.min;
      } else {
        out.bracketed = true;
        out.stable = last_stable;
        out.failed = srf;
      }
      break;
    }
    if (!out.bracketed && msg.str().empty())
      msg << "cannot bracket the FOS: the slope is still stable at strength_reduction.max = " << plan.max;
  }
  out.message = msg.str();
  if (out.bracketed) out.fos = 0.5 * (out.stable + out.failed);
  displacement_signal(out);
  return out;
}

}  // namespace slope::fem
