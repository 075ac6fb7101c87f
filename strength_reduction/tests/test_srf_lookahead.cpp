// The look-ahead search (srf_lookahead.h): on model slopes "failed above a known FOS", whose
// failed runs take longer than the stable ones (as the FEM's do) and stop when cancelled, the
// search on 2 and 3 workers uses the same runs in the same order as the serial search, and so
// gives its bracket and FOS exactly; its counts add up; an error in a run reaches the caller.
#include "srf_lookahead.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace {

using slope::srm::SrfRun;

slope::StrengthReduction bisect_plan(double min, double max) {
  slope::StrengthReduction s;
  s.plan = slope::SrfPlan::bisect;
  s.min = min;
  s.max = max;
  s.step = 0.1;
  s.tolerance = 0.01;
  return s;
}

// The serial search of `plan` with one SRF per batch, as a SerialSearch.
slope::srm::SerialSearch serial(const slope::StrengthReduction& plan) {
  return [plan](const std::function<SrfRun(double)>& solve) {
    return slope::srm::search_factor_of_safety(plan, 1, [&](const std::vector<double>& srfs) {
      std::vector<SrfRun> runs;
      for (double s : srfs) runs.push_back(solve(s));
      return runs;
    });
  };
}

// A model run: failed above `fos`; a stable run takes `stable_ms`, a failed one `failed_ms`
// (in steps of 1 ms, checking the cancel flag between them).
slope::srm::CancellableSolve model(double fos, int stable_ms, int failed_ms) {
  return [=](double srf, const std::atomic<bool>& cancel) {
    SrfRun r;
    r.srf = srf;
    r.failed = srf > fos;
    r.displacement = srf;  // a figure of the run's own, to see it carried into the result
    for (int k = 0; k < (r.failed ? failed_ms : stable_ms) && !cancel.load(); ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return r;
  };
}

}  // namespace

TEST(SrfLookahead, GivesTheSerialSearchRunForRun) {
  const auto plan = bisect_plan(0.5, 3.0);
  int cancelled = 0;
  for (double fos : {0.53, 0.77, 1.0, 1.0042, 1.373, 1.96, 2.5, 2.995}) {
    std::vector<double> serial_order;
    const auto reference = slope::srm::search_with_lookahead(serial(plan), model(fos, 1, 6), 1,
                                                             [&](const SrfRun& r) { serial_order.push_back(r.srf); });
    ASSERT_TRUE(reference.bracketed) << fos;
    for (int workers : {2, 3}) {
      std::vector<double> order;
      slope::srm::LookaheadStats stats;
      const auto r = slope::srm::search_with_lookahead(serial(plan), model(fos, 1, 6), workers,
                                                       [&](const SrfRun& x) { order.push_back(x.srf); }, &stats);
      EXPECT_EQ(r.bracketed, reference.bracketed);
      EXPECT_EQ(r.stable, reference.stable) << "FOS " << fos << ", " << workers << " workers";
      EXPECT_EQ(r.failed, reference.failed);
      EXPECT_EQ(r.fos, reference.fos);
      ASSERT_EQ(r.runs.size(), reference.runs.size());
      for (size_t k = 0; k < r.runs.size(); ++k) {
        EXPECT_EQ(r.runs[k].srf, reference.runs[k].srf) << "run " << k;
        EXPECT_EQ(r.runs[k].failed, reference.runs[k].failed);
        EXPECT_EQ(r.runs[k].displacement, reference.runs[k].srf);
      }
      EXPECT_EQ(order, serial_order);  // on_used: the search's runs, in its order
      EXPECT_EQ(stats.workers, workers);
      EXPECT_EQ(stats.runs_used, static_cast<int>(r.runs.size()));
      EXPECT_EQ(stats.runs_started, stats.runs_used + stats.runs_cancelled + stats.runs_discarded);
      cancelled += stats.runs_cancelled + stats.runs_discarded;
      std::printf("FOS %.4f, %d workers: %zu runs used, %d started, %d cancelled, %d discarded\n", fos, workers,
                  r.runs.size(), stats.runs_started, stats.runs_cancelled, stats.runs_discarded);
    }
  }
  EXPECT_GT(cancelled, 0);  // the look-ahead guessed wrong somewhere, and it did not matter
}

TEST(SrfLookahead, ReportsAPlanThatCannotBracketAsTheSerialSearch) {
  const auto plan = bisect_plan(0.5, 1.6);
  const auto reference = slope::srm::search_with_lookahead(serial(plan), model(2.0, 1, 3), 1);
  const auto r = slope::srm::search_with_lookahead(serial(plan), model(2.0, 1, 3), 2);
  EXPECT_FALSE(r.bracketed);
  EXPECT_EQ(r.message, reference.message);
  EXPECT_EQ(r.runs.size(), reference.runs.size());
}

TEST(SrfLookahead, AnErrorInARunReachesTheCaller) {
  const auto plan = bisect_plan(0.5, 3.0);
  auto solve = [](double srf, const std::atomic<bool>&) -> SrfRun {
    if (srf > 1.25) throw std::runtime_error("solver failed");
    SrfRun r;
    r.srf = srf;
    return r;
  };
  EXPECT_THROW(slope::srm::search_with_lookahead(serial(plan), solve, 2), std::runtime_error);
}
