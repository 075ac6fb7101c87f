// Strength-reduction search: on a slope model whose verdict is "failed above a known FOS",
// the plans find it, bracket it within the tolerance, and report when they cannot.
#include "srf_search.h"

#include <gtest/gtest.h>

namespace {

sph::SrfBatchEvaluator threshold(double fos, int* calls = nullptr) {
  return [fos, calls](const std::vector<double>& srfs) {
    if (calls) *calls += static_cast<int>(srfs.size());
    std::vector<bool> failed;
    for (double s : srfs) failed.push_back(s > fos);
    return failed;
  };
}

slope::StrengthReduction plan(slope::SrfPlan p, double min, double max) {
  slope::StrengthReduction s;
  s.plan = p;
  s.min = min;
  s.max = max;
  s.step = 0.1;
  s.tolerance = 0.02;
  return s;
}

}  // namespace

TEST(SrfSearch, BisectionBracketsTheFactorOfSafety) {
  for (int batch : {1, 2, 3}) {
    int calls = 0;
    const auto r = sph::search_factor_of_safety(plan(slope::SrfPlan::bisect, 0.5, 3.0), batch,
                                                threshold(1.373, &calls));
    ASSERT_TRUE(r.bracketed);
    EXPECT_LE(r.stable, 1.373);
    EXPECT_GT(r.failed, 1.373);
    EXPECT_LE(r.failed - r.stable, 0.02 + 1e-12);
    EXPECT_NEAR(r.fos, 1.373, 0.01);
    std::printf("batch %d: FOS %.4f in [%.4f, %.4f] after %d evaluations\n", batch, r.fos,
                r.stable, r.failed, calls);
  }
}

TEST(SrfSearch, FactorOfSafetyBelowOne) {
  const auto r = sph::search_factor_of_safety(plan(slope::SrfPlan::bisect, 0.3, 3.0), 2,
                                              threshold(0.74));
  ASSERT_TRUE(r.bracketed);
  EXPECT_LE(r.stable, 0.74);
  EXPECT_GT(r.failed, 0.74);
  const auto p = sph::search_factor_of_safety(plan(slope::SrfPlan::paper, 0.3, 3.0), 1,
                                              threshold(0.74));
  ASSERT_TRUE(p.bracketed);
  EXPECT_NEAR(p.failed, 0.8, 1e-9);
  EXPECT_NEAR(p.stable, 0.7, 1e-9);
}

TEST(SrfSearch, PaperPlanStepsByTenthsToTheFirstFailure) {
  const auto r = sph::search_factor_of_safety(plan(slope::SrfPlan::paper, 0.5, 3.0), 1,
                                              threshold(1.05));
  ASSERT_TRUE(r.bracketed);
  EXPECT_NEAR(r.fos, 1.1, 1e-9);  // the paper's reading: the first SRF that fails
  EXPECT_NEAR(r.stable, 1.0, 1e-9);
  ASSERT_EQ(r.tried.size(), 2u);
}

TEST(SrfSearch, ReportsAPlanThatCannotBracket) {
  const auto up = sph::search_factor_of_safety(plan(slope::SrfPlan::bisect, 0.5, 2.0), 2,
                                               threshold(5.0));
  EXPECT_FALSE(up.bracketed);
  EXPECT_NE(up.message.find("stable at every SRF"), std::string::npos) << up.message;
  EXPECT_NEAR(up.stable, 2.0, 1e-9);
  const auto down = sph::search_factor_of_safety(plan(slope::SrfPlan::bisect, 0.5, 2.0), 2,
                                                 threshold(0.1));
  EXPECT_FALSE(down.bracketed);
  EXPECT_NE(down.message.find("failed at every SRF"), std::string::npos) << down.message;
  EXPECT_NEAR(down.failed, 0.5, 1e-9);
}
