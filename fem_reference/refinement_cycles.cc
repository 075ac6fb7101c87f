// The search of one adaptive refinement cycle (see refinement_cycles.h).
#include "refinement_cycles.h"

#include <algorithm>
#include <cmath>

namespace slope::fem {

StrengthReduction cycle_plan(const StrengthReduction& base, double stable, double failed, double expected_drop) {
  StrengthReduction plan = base;
  const double d = std::max(expected_drop, base.tolerance);
  plan.min = std::max(base.min, stable - d);
  plan.max = std::min(base.max, failed);
  plan.step = d;
  return plan;
}

bool widen_plan(const StrengthReduction& base, const srm::SearchResult& result, StrengthReduction& plan) {
  const double width = plan.max - plan.min;
  if (result.bracketed) return false;
  if (!std::isfinite(result.failed)) {  // stable up to plan.max
    if (plan.max >= base.max) return false;
    plan.min = plan.max;
    plan.max = std::min(base.max, plan.max + 2 * width);
  } else {  // failed down to plan.min
    if (plan.min <= base.min) return false;
    plan.max = plan.min;
    plan.min = std::max(base.min, plan.min - 2 * width);
  }
  plan.step = plan.max - plan.min;
  return true;
}

srm::SearchResult search_cycle(const StrengthReduction& base, StrengthReduction plan,
                               const std::function<srm::SrfRun(double)>& solve,
                               const std::function<void(const std::vector<srm::SrfRun>&)>& on_batch) {
  std::vector<srm::SrfRun> made;  // every run solved in this cycle, in order
  auto run_batch = [&](const std::vector<double>& srfs) {
    std::vector<srm::SrfRun> runs;
    for (double srf : srfs) {
      auto same = [&](const srm::SrfRun& r) { return std::abs(r.srf - srf) <= 1e-9 * std::max(1.0, srf); };
      auto it = std::find_if(made.begin(), made.end(), same);
      if (it == made.end()) {
        made.push_back(solve(srf));
        runs.push_back(made.back());
      } else {
        runs.push_back(*it);
      }
    }
    return runs;
  };
  auto report = [&](const std::vector<srm::SrfRun>&) {
    if (on_batch) on_batch(made);
  };
  // Each widening at least triples the range towards the side that did not bracket, so the
  // base range is reached within a few; the cap only guards against a plan that alternates.
  for (int widenings = 0;; ++widenings) {
    srm::SearchResult result = srm::search_factor_of_safety(plan, 1, run_batch, report);
    if (result.bracketed || widenings >= 32 || !widen_plan(base, result, plan)) {
      if (!result.bracketed && widenings >= 32)
        result.message = "no bracket after 32 widenings of the cycle's SRF range: " + result.message;
      result.runs = made;
      return result;
    }
  }
}

}  // namespace slope::fem
