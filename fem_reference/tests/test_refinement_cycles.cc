// The search of one adaptive refinement cycle (refinement_cycles.h), on a model slope "failed
// above a known FOS", without deal.II: a cycle plan that holds SRF 1 inside it, where the search
// starts, and whose step from 1 passes the plan's end, still brackets (before, the search reported
// "stable up to max" without trying max, and the widening alternated for ever); and a cycle
// whose bracket has moved out of the plan widens to it.
#include "refinement_cycles.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

slope::StrengthReduction base_plan() {
  slope::StrengthReduction s;
  s.plan = slope::SrfPlan::bisect;
  s.min = 0.5;
  s.max = 2.0;
  s.step = 0.1;
  s.tolerance = 0.01;
  return s;
}

// Failed above `fos`; counts the solves.
std::function<slope::srm::SrfRun(double)> model(double fos, int* solves) {
  return [fos, solves](double srf) {
    ++*solves;
    slope::srm::SrfRun r;
    r.srf = srf;
    r.failed = srf > fos;
    return r;
  };
}

}  // namespace

TEST(FemRefinementCycles, PlanHoldingOneBracketsWhenTheStepPassesItsEnd) {
  const auto base = base_plan();
  // The associated vertical cut's cycle 1 (2026-12-25): cycle 0 bracketed [1.0625, 1.06875]; the
  // plan [0.9625, 1.06875] with step 0.1 starts at 1 and steps to 1.1, past its end.
  const auto plan = slope::fem::cycle_plan(base, 1.0625, 1.06875, 0.1);
  EXPECT_NEAR(plan.min, 0.9625, 1e-12);
  EXPECT_NEAR(plan.max, 1.06875, 1e-12);
  for (double fos : {1.03, 0.98, 1.068}) {
    int solves = 0;
    const auto r = slope::fem::search_cycle(base, plan, model(fos, &solves), {});
    ASSERT_TRUE(r.bracketed) << "FOS " << fos << ": " << r.message;
    EXPECT_LE(r.stable, fos);
    EXPECT_GT(r.failed, fos);
    EXPECT_LE(r.failed - r.stable, base.tolerance + 1e-9);
    EXPECT_EQ(solves, static_cast<int>(r.runs.size()));  // no SRF solved twice
    std::printf("FOS %.3f: bracket [%.5f, %.5f] in %d runs\n", fos, r.stable, r.failed, solves);
  }
}

TEST(FemRefinementCycles, BracketOutsideThePlanWidensToIt) {
  const auto base = base_plan();
  const auto plan = slope::fem::cycle_plan(base, 1.50, 1.51, 0.02);  // [1.48, 1.51]
  for (double fos : {1.30, 1.70}) {
    int solves = 0;
    const auto r = slope::fem::search_cycle(base, plan, model(fos, &solves), {});
    ASSERT_TRUE(r.bracketed) << "FOS " << fos << ": " << r.message;
    EXPECT_LE(r.stable, fos);
    EXPECT_GT(r.failed, fos);
    EXPECT_EQ(solves, static_cast<int>(r.runs.size()));
  }
}
