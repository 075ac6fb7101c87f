// Strength-reduction search: on a model slope whose verdict is "failed above a known FOS", the
// plans find it, bracket it within the tolerance, step where docs/fos.md says they step, and
// report when they cannot bracket.
#include "srf_search.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using slope::srm::SrfRun;

// A model slope: failed above `fos`, or, given an indicator f(srf), where f > 0 (as the SPH creep
// exponent minus its failure value); without f the runs carry no indicator (as the FEM's).
slope::srm::BatchRunner model(double fos, double (*f)(double), std::vector<double>* order) {
  return [fos, f, order](const std::vector<double>& srfs) {
    std::vector<SrfRun> runs;
    for (double s : srfs) {
      if (order) order->push_back(s);
      SrfRun r;
      r.srf = s;
      if (f) r.indicator = f(s);
      r.failed = f ? r.indicator > 0 : s > fos;
      runs.push_back(r);
    }
    return runs;
  };
}

slope::srm::BatchRunner threshold(double fos, std::vector<double>* order = nullptr) {
  return model(fos, nullptr, order);
}

slope::StrengthReduction plan(slope::SrfPlan p, double min, double max, double step = 0.1) {
  slope::StrengthReduction s;
  s.plan = p;
  s.min = min;
  s.max = max;
  s.step = step;
  s.tolerance = 0.02;
  return s;
}

}  // namespace

TEST(SrfSearch, BisectionBracketsTheFactorOfSafety) {
  for (int batch : {1, 2, 3}) {
    std::vector<double> order;
    const auto r = slope::srm::search_factor_of_safety(plan(slope::SrfPlan::bisect, 0.5, 3.0), batch,
                                                       threshold(1.373, &order));
    ASSERT_TRUE(r.bracketed);
    EXPECT_LE(r.stable, 1.373);
    EXPECT_GT(r.failed, 1.373);
    EXPECT_LE(r.failed - r.stable, 0.02 + 1e-12);
    EXPECT_NEAR(r.fos, 1.373, 0.01);
    EXPECT_EQ(r.runs.size(), order.size());
    std::printf("batch %d: FOS %.4f in [%.4f, %.4f] after %zu runs\n", batch, r.fos, r.stable, r.failed,
                order.size());
  }
}

// The stepping starts at clamp(1, min, max) and goes up by `step`: with batch 1 and FOS 1.373
// the runs are 1.0, 1.1, 1.2, 1.3, 1.4, then the bisection of [1.3, 1.4]: 1.35, 1.375, 1.3625.
TEST(SrfSearch, BisectionStepsFromOneThenHalves) {
  std::vector<double> order;
  const auto r = slope::srm::search_factor_of_safety(plan(slope::SrfPlan::bisect, 0.5, 3.0), 1,
                                                     threshold(1.373, &order));
  const std::vector<double> expected{1.0, 1.1, 1.2, 1.3, 1.4, 1.35, 1.375, 1.3625};
  ASSERT_EQ(order.size(), expected.size());
  for (size_t k = 0; k < expected.size(); ++k) EXPECT_NEAR(order[k], expected[k], 1e-12) << "run " << k;
  EXPECT_NEAR(r.fos, 0.5 * (1.3625 + 1.375), 1e-12);
}

TEST(SrfSearch, StartIsClampedIntoTheRange) {
  std::vector<double> order;
  const auto r = slope::srm::search_factor_of_safety(plan(slope::SrfPlan::bisect, 2.0, 6.0, 0.5), 2,
                                                     threshold(3.3, &order));
  ASSERT_TRUE(r.bracketed);
  ASSERT_GE(order.size(), 2u);
  EXPECT_DOUBLE_EQ(order[0], 2.0);
  EXPECT_DOUBLE_EQ(order[1], 2.5);
  EXPECT_LE(r.stable, 3.3);
  EXPECT_GT(r.failed, 3.3);
}

TEST(SrfSearch, FactorOfSafetyBelowOne) {
  const auto r = slope::srm::search_factor_of_safety(plan(slope::SrfPlan::bisect, 0.3, 3.0), 2, threshold(0.74));
  ASSERT_TRUE(r.bracketed);
  EXPECT_LE(r.stable, 0.74);
  EXPECT_GT(r.failed, 0.74);
  const auto p = slope::srm::search_factor_of_safety(plan(slope::SrfPlan::paper, 0.3, 3.0), 1, threshold(0.74));
  ASSERT_TRUE(p.bracketed);
  EXPECT_NEAR(p.failed, 0.8, 1e-9);
  EXPECT_NEAR(p.stable, 0.7, 1e-9);
  EXPECT_NEAR(p.fos, 0.8, 1e-9);
}

TEST(SrfSearch, PaperPlanStepsToTheFirstFailure) {
  const auto r = slope::srm::search_factor_of_safety(plan(slope::SrfPlan::paper, 0.5, 3.0), 1, threshold(1.05));
  ASSERT_TRUE(r.bracketed);
  EXPECT_NEAR(r.fos, 1.1, 1e-9);  // the paper's reading: the first SRF that fails
  EXPECT_NEAR(r.stable, 1.0, 1e-9);
  ASSERT_EQ(r.runs.size(), 2u);
}

TEST(SrfSearch, ReportsAPlanThatCannotBracket) {
  const auto up = slope::srm::search_factor_of_safety(plan(slope::SrfPlan::bisect, 0.5, 2.0), 2, threshold(5.0));
  EXPECT_FALSE(up.bracketed);
  EXPECT_NE(up.message.find("stable at every SRF"), std::string::npos) << up.message;
  EXPECT_NEAR(up.stable, 2.0, 1e-9);
  EXPECT_FALSE(std::isfinite(up.failed));
  const auto down = slope::srm::search_factor_of_safety(plan(slope::SrfPlan::bisect, 0.5, 2.0), 2, threshold(0.1));
  EXPECT_FALSE(down.bracketed);
  EXPECT_NE(down.message.find("failed at every SRF"), std::string::npos) << down.message;
  EXPECT_NEAR(down.failed, 0.5, 1e-9);
}

// A step that passes an end of the range lands on the end once: from 1 with step 0.1 in
// [0.5, 1.05] the search tries 1.05 (before, it stopped at 1 and said "stable up to max"
// without trying it); a start at min that fails is not tried twice.
TEST(SrfSearch, StepPastTheEndTriesTheEnd) {
  std::vector<double> order;
  const auto r = slope::srm::search_factor_of_safety(plan(slope::SrfPlan::bisect, 0.5, 1.05), 1,
                                                     threshold(1.03, &order));
  ASSERT_TRUE(r.bracketed) << r.message;
  ASSERT_GE(order.size(), 2u);
  EXPECT_NEAR(order[1], 1.05, 1e-12);
  EXPECT_LE(r.stable, 1.03);
  EXPECT_GT(r.failed, 1.03);
  order.clear();
  const auto up = slope::srm::search_factor_of_safety(plan(slope::SrfPlan::bisect, 0.5, 1.05), 1,
                                                      threshold(5.0, &order));
  EXPECT_FALSE(up.bracketed);
  EXPECT_NEAR(up.stable, 1.05, 1e-12);  // the end it says the FOS lies above
  order.clear();
  const auto down = slope::srm::search_factor_of_safety(plan(slope::SrfPlan::bisect, 1.0, 2.0), 1,
                                                        threshold(0.5, &order));
  EXPECT_FALSE(down.bracketed);
  EXPECT_EQ(order, std::vector<double>{1.0});
}

TEST(SrfSearch, ReportsEveryBatchAsItEnds) {
  std::vector<size_t> seen;
  slope::srm::search_factor_of_safety(plan(slope::SrfPlan::bisect, 0.5, 3.0), 2, threshold(1.373),
                                      [&](const std::vector<SrfRun>& runs) { seen.push_back(runs.size()); });
  ASSERT_FALSE(seen.empty());
  for (size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], 2 * (k + 1));
}

namespace {

slope::srm::BatchRunner with_indicator(double (*f)(double), std::vector<double>* order = nullptr) {
  return model(0.0, f, order);
}

double linear_indicator(double s) { return 4.0 * (s - 1.373); }
// Concave and steep near its zero, flat away from it (like n(SRF) of the SPH slope): the
// interpolation is poor at first.
double knee_indicator(double s) { return std::tanh(30.0 * (s - 1.3271)); }

}  // namespace

// The interpolated placement brackets the same FOS within the tolerance, with fewer runs than
// equally spaced points where the indicator is close to linear, and never more batches than
// twice the equally spaced search's bisection (its safeguard) where it is not.
TEST(SrfSearch, InterpolatedBisectionBracketsWithFewerRuns) {
  for (int batch : {1, 2, 3}) {
    for (auto f : {linear_indicator, knee_indicator}) {
      const double fos = f == linear_indicator ? 1.373 : 1.3271;
      std::vector<double> a, b;
      const auto i = slope::srm::search_factor_of_safety(plan(slope::SrfPlan::bisect, 0.5, 3.0), batch,
                                                         with_indicator(f, &a), {}, true);
      const auto e = slope::srm::search_factor_of_safety(plan(slope::SrfPlan::bisect, 0.5, 3.0), batch,
                                                         with_indicator(f, &b), {}, false);
      ASSERT_TRUE(i.bracketed);
      ASSERT_TRUE(e.bracketed);
      EXPECT_LE(i.stable, fos);
      EXPECT_GT(i.failed, fos);
      EXPECT_LE(i.failed - i.stable, 0.02 + 1e-12);
      std::printf("batch %d, %s indicator: interpolated %zu runs, equally spaced %zu runs\n", batch,
                  f == linear_indicator ? "linear" : "knee", a.size(), b.size());
      if (f == linear_indicator) EXPECT_LT(a.size(), b.size());
      else EXPECT_LE(a.size(), 2 * b.size());
    }
  }
}

// Without indicators (the FEM) the search is the equally spaced one, run for run.
TEST(SrfSearch, NoIndicatorMeansEqualSpacing) {
  std::vector<double> a, b;
  slope::srm::search_factor_of_safety(plan(slope::SrfPlan::bisect, 0.5, 3.0), 2, threshold(1.373, &a), {}, true);
  slope::srm::search_factor_of_safety(plan(slope::SrfPlan::bisect, 0.5, 3.0), 2, threshold(1.373, &b), {}, false);
  EXPECT_EQ(a, b);
}
