// The onset criterion's test on one displacement history (motion_onset.h): golden values of
// the interpolation and of the first time a synthetic history counts as accelerating, worked
// out by hand (window 1, 10 samples per unit of time).
#include "motion_onset.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace {

using sph::accelerating;
using sph::DisplacementHistory;

// The first sample time at which the history u(t), sampled every 0.1 up to t_end, counts as
// accelerating (window 1, tests from `from` on, min_speed, peak_fraction); NAN if never.
double first_onset(const std::function<double(double)>& u, double t_end, double from, double min_speed,
                   double peak_fraction = 0.0) {
  DisplacementHistory h;
  for (int k = 0; k <= static_cast<int>(std::lround(t_end * 10)); ++k) {
    const double t = 0.1 * k;
    h.push_back({t, u(t)});
    if (accelerating(h, 1.0, from, min_speed, peak_fraction)) return t;
  }
  return NAN;
}

}  // namespace

TEST(MotionOnset, ValueAtInterpolatesLinearlyAndClampsAtTheEnds) {
  const DisplacementHistory h{{0.0, 0.0}, {1.0, 2.0}, {3.0, 3.0}};
  EXPECT_DOUBLE_EQ(sph::value_at(h, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(sph::value_at(h, 2.0), 2.5);
  EXPECT_DOUBLE_EQ(sph::value_at(h, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(sph::value_at(h, 5.0), 3.0);
}

// A slope coming to rest, u = 1 - exp(-t): its speed only falls; never an onset (up to t = 20,
// where the speed, 2e-9, is still far above the round-off of u).
TEST(MotionOnset, ADeceleratingSlopeNeverAccelerates) {
  EXPECT_TRUE(std::isnan(first_onset([](double t) { return 1.0 - std::exp(-t); }, 20.0, 2.0, 0.0)));
}

// Steady flow with the fundamental mode's oscillation on top, u = 0.1 t + 0.05 sin(2 pi t): over
// windows of one period both mean speeds are 0.1; the oscillation is not an onset.
TEST(MotionOnset, AnOscillationOfOneWindowsPeriodIsNotAnOnset) {
  const double pi = std::acos(-1.0);
  EXPECT_TRUE(std::isnan(
      first_onset([pi](double t) { return 0.1 * t + 0.05 * std::sin(2.0 * pi * t); }, 40.0, 2.0, 0.0)));
}

// Speed 1 up to t = 5, then 2: at t = 5.0 both windows moved 1 (no onset); at t = 5.1 the last
// window moved 0.9 + 2 * 0.1 = 1.1 against 1: the first onset.
TEST(MotionOnset, ASpeedThatRisesIsAnOnsetFromTheFirstWindowThatSeesIt) {
  const double t = first_onset([](double s) { return s <= 5.0 ? s : 5.0 + 2.0 * (s - 5.0); }, 20.0, 2.0, 0.0);
  EXPECT_NEAR(t, 5.1, 1e-9);
}

// u = t^2 accelerates from the start, but the first response is not judged: the first test is at
// t = from + 2 windows = 4 (v1 = 7 against v0 = 5).
TEST(MotionOnset, TheFirstResponseIsNotJudged) {
  EXPECT_NEAR(first_onset([](double s) { return s * s; }, 20.0, 2.0, 0.0), 4.0, 1e-9);
  EXPECT_NEAR(first_onset([](double s) { return s * s; }, 20.0, 0.0, 0.0), 2.0, 1e-9);
}

// A slope at rest is not accelerating, whatever its round-off: u = 2e-6 t^2 has v1 = 1.4e-5 at
// t = 4, under min_speed 1.013e-3; v1 = 2e-6 (2t - 1) crosses it after t = 253.75, at the
// sample 253.8.
TEST(MotionOnset, MotionBelowTheMinimumSpeedIsRest) {
  EXPECT_TRUE(std::isnan(first_onset([](double s) { return 2e-6 * s * s; }, 200.0, 2.0, 1.013e-3)));
  EXPECT_NEAR(first_onset([](double s) { return 2e-6 * s * s; }, 300.0, 2.0, 1.013e-3), 253.8, 1e-9);
}

// Speed 1 up to t = 3 (the first response), 0.1 up to t = 6, then 0.15: a rise at 15 % of the
// peak speed 1. At t = 6.1 the last window moved 0.9 * 0.1 + 0.1 * 0.15 = 0.105 against 0.1:
// an onset where a rise counts from a tenth of the peak on, none where from a quarter on.
TEST(MotionOnset, ARiseFarBelowTheFirstResponsesSpeedIsNotAnOnset) {
  auto u = [](double t) { return t <= 3.0 ? t : t <= 6.0 ? 3.0 + 0.1 * (t - 3.0) : 3.3 + 0.15 * (t - 6.0); };
  EXPECT_NEAR(first_onset(u, 20.0, 2.0, 0.0, 0.1), 6.1, 1e-9);
  EXPECT_TRUE(std::isnan(first_onset(u, 20.0, 2.0, 0.0, 0.25)));
  const DisplacementHistory h{{0.0, 0.0}, {1.0, 1.0}, {2.0, 2.0}, {3.0, 3.0}, {4.0, 3.1}};
  EXPECT_DOUBLE_EQ(sph::peak_mean_speed(h, 1.0), 1.0);
}

namespace {

// The first sample time (every 0.1, window 1) at which u(t) counts as creeping to rest with
// `ratio`, from `from` on; NAN if never up to t_end.
double first_rest(const std::function<double(double)>& u, double t_end, double from, double ratio) {
  DisplacementHistory h;
  for (int k = 0; k <= static_cast<int>(std::lround(t_end * 10)); ++k) {
    const double t = 0.1 * k;
    h.push_back({t, u(t)});
    if (sph::creeping_to_rest(h, 1.0, from, ratio)) return t;
  }
  return NAN;
}

}  // namespace

// Creep whose speed falls faster than 1/t, u = 1 - 1/(1 + t)^2 (speed 2/(1 + t)^3). By hand at
// t = 10, over unit windows: u(10) - u(9) = 1/100 - 1/121 = 0.0017355, u(5) - u(4) = 1/25 - 1/36
// = 0.012222, ratio 0.142 <= 0.5: at rest at the first sample judged.
TEST(MotionOnset, CreepFasterThanOneOverTIsAtRestFromWhenItIsJudged) {
  EXPECT_DOUBLE_EQ(first_rest([](double t) { return 1.0 - 1.0 / ((1.0 + t) * (1.0 + t)); }, 40.0, 10.0, 0.5), 10.0);
}

// Steady flow (u = 0.1 t) and a mechanism that speeds up (u = t^2) never creep to rest; nor
// does logarithmic creep u = ln(1 + t), whose speed falls only as 1/t: the ratio over unit
// windows, ln((1+t)/t) / ln((1+t/2)/(t/2)), stays above 0.5 (0.5 + O(1/t)).
TEST(MotionOnset, SteadyFlowAMechanismAndLogarithmicCreepNeverCreepToRest) {
  EXPECT_TRUE(std::isnan(first_rest([](double t) { return 0.1 * t; }, 40.0, 10.0, 0.5)));
  EXPECT_TRUE(std::isnan(first_rest([](double t) { return t * t; }, 40.0, 10.0, 0.5)));
  EXPECT_TRUE(std::isnan(first_rest([](double t) { return std::log(1.0 + t); }, 40.0, 10.0, 0.5)));
}

// Before `from`, and while t/2 is shorter than the window, nothing is judged; ratio 0 is off.
TEST(MotionOnset, CreepToRestIsNotJudgedEarlyOrWhenOff) {
  auto u = [](double t) { return 1.0 - std::exp(-t); };
  EXPECT_DOUBLE_EQ(first_rest(u, 40.0, 5.0, 0.5), 5.0);
  EXPECT_DOUBLE_EQ(first_rest(u, 40.0, 0.0, 0.5), 2.0);  // t/2 >= the window from t = 2 on
  EXPECT_TRUE(std::isnan(first_rest(u, 40.0, 5.0, 0.0)));
}
