// The verdict of one SRF run of the factor-of-safety search (docs/fos.md): one type per
// criterion, ThresholdVerdict, CreepVerdict, ArrestVerdict and OnsetVerdict, behind FosVerdict.
//
// Owns the judgement of a run from the feature point's recorded history, samples (t, value)
// with t the simulated time since the run's start and the value normalised by
// u_ref = gamma H^2 / E: delta, the displacement since the geostatic state, and u, since the
// run's own start (the same for a run from the geostatic state). Asked at every sample, a
// verdict says failed or stable, with its reason, or nothing while the run goes on. Every
// criterion fails a run as soon as delta exceeds delta_fail (a runaway); then
//   threshold: stable once t >= t_settle and delta changed by less than
//              settle_fraction * delta_fail over the last t_settle / 2; at t_max still moving
//              is failed;
//   creep:     stable from t_settle / 2 on once |u(t) - u(t/2)| < converged_change; at t_settle
//              failed when the creep exponent n = log2(u(t) / u(t/2)) >= creep_exponent_fail;
//   arrest:    creep's tests, the convergence (the slope at rest) from arrest_from on, t_settle
//              only a cap;
//   onset:     arrest's, and failed as soon as the slope accelerates (motion_onset.h).
// Each type also says how often a run is sampled, how long it goes at most, what its verdict
// adds to the run's record and how the criterion reads in fos.json.
// Pure: no solver; tested on synthetic histories (sph/tests/analyses/test_fos_verdict.cpp).
#pragma once

#include "fos_analysis.h"
#include "motion_onset.h"
#include "srf_search.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

namespace sph {

// The numbers a criterion judges by, in seconds where a time (FosOptions gives most in
// fundamental periods; criterion_settings converts).
struct CriterionSettings {
  FosCriterion kind = FosCriterion::onset;
  double period = 0.0;               // the fundamental period T1 = 4 H / c_p (s)
  double delta_fail = 5.0;           // every criterion: failed as soon as delta exceeds this
  double t_settle = 0.0;             // creep: when n is judged; arrest, onset: a cap (s)
  double t_max = 0.0;                // threshold: the cap; the others: t_settle (s)
  double settle_fraction = 0.02;     // threshold: converged below settle_fraction * delta_fail
  double creep_exponent_fail = 0.5;  // creep, arrest, onset: failed when n >= this at t_settle
  double converged_change = 1e-3;    // creep, arrest, onset: |u(t) - u(t/2)| below this is at rest
  double arrest_from = 0.0;          // arrest, onset: the convergence and onset tests from this time on (s)
  double onset_window_periods = 1.0; // onset: the window of the mean speeds, in periods
  double onset_peak_fraction = 0.25; // onset: a rise counts from this fraction of the run's peak speed on
  double decay_ratio = 0.0;          // onset: stable once v(t) <= decay_ratio v(t/2) (0: off)
  double decay_from = 0.0;           // onset: that test from this time on (s)
};

// The settings of `options` for a scene of fundamental period `period` (s).
CriterionSettings criterion_settings(const FosOptions& options, double period);

// The feature point's history of one run: delta and u sampled at the same times, from (0, ...).
struct RunHistory {
  DisplacementHistory delta;  // since the geostatic state
  DisplacementHistory u;      // since the run's start
};

// A run's verdict.
struct Verdict {
  bool failed = false;
  std::string reason;
  double creep_exponent = NAN;  // n where the verdict judged it (0: converged); NaN where not
};

// The creep exponent of the displacement u since the run's start over the last octave of time:
// n = log2(u(t) / u(t/2)) (u = A t^n gives n exactly; a converged u gives 0, steady flow 1).
// A change u(t) - u(t/2) below `converged` counts as converged (n = 0); u(t/2) <= 0 gives +inf.
double creep_exponent(const DisplacementHistory& u, double t, double converged);

// How a criterion judges a run (the common interface of the four).
class FosVerdict {
public:
  explicit FosVerdict(const CriterionSettings& settings) : s_(settings) {}
  virtual ~FosVerdict() = default;

  // The verdict at the last sample of `h`, or none while the run goes on: failed as soon as
  // delta > delta_fail, else the criterion's own tests.
  std::optional<Verdict> judge(const RunHistory& h) const;
  // Simulated seconds between the samples of the feature point: 50 per t_settle (at least 1e-4).
  virtual double sample_interval() const { return std::max(s_.t_settle / 50.0, 1e-4); }
  // The longest a run goes (s): t_settle (threshold: t_max); an event may end it sooner.
  virtual double cap() const { return s_.t_settle; }
  // What a verdict adds to its run's record (details, and the search's indicator, srf_search.h).
  virtual void record(const Verdict& /*verdict*/, slope::srm::SrfRun& /*run*/) const {}
  // The criterion in fos.json: its name, text and own numbers, then delta_fail, t_settle_s and
  // t_max_s (the run settings' numbers are the caller's).
  nlohmann::json describe() const;
  const CriterionSettings& settings() const { return s_; }

protected:
  // The criterion's tests after the runaway test.
  virtual std::optional<Verdict> judge_motion(const RunHistory& h) const = 0;
  // {"name", "text"} and the criterion's own numbers.
  virtual nlohmann::json own_description() const = 0;

  const CriterionSettings s_;
};

// `threshold`: by the displacement delta since the geostatic state and its change over a window.
class ThresholdVerdict final : public FosVerdict {
public:
  explicit ThresholdVerdict(const CriterionSettings& settings)
      : FosVerdict(settings), settle_change_(settings.settle_fraction * settings.delta_fail) {}
  double cap() const override { return s_.t_max; }

protected:
  std::optional<Verdict> judge_motion(const RunHistory& h) const override;
  nlohmann::json own_description() const override;

private:
  double settle_change_;  // a change of delta over t_settle / 2 below this is converged
};

// The criteria judged on u since the run's start (creep, arrest, onset): stable once u has
// stopped, failed when the creep exponent at t_settle is at or above creep_exponent_fail.
class MotionVerdict : public FosVerdict {
public:
  using FosVerdict::FosVerdict;
  // creep_exponent in the run's details (null where not judged).
  void record(const Verdict& verdict, slope::srm::SrfRun& run) const override;

protected:
  std::optional<Verdict> judge_motion(const RunHistory& h) const final;
  nlohmann::json own_description() const override;
  // From when |u(t) - u(t/2)| < converged_change counts as stable.
  virtual double converged_from() const = 0;
  // The reason of a stable verdict by that test.
  virtual const char* converged_reason() const = 0;
  // The reason of the verdict by the creep exponent at t_settle.
  virtual std::string exponent_reason(bool failed) const = 0;
  // Whether the slope accelerates at the last sample (before the exponent is judged).
  virtual bool accelerates(const DisplacementHistory& /*u*/) const { return false; }
  // Whether it creeps to rest at the last sample (judged after accelerates).
  virtual bool creeps_to_rest(const DisplacementHistory& /*u*/) const { return false; }
  // The reason of a verdict by the creep exponent, without where.
  static std::string exponent_rule(bool failed);
};

// `creep`: by the creep exponent at t_settle; its indicator is n - creep_exponent_fail.
class CreepVerdict final : public MotionVerdict {
public:
  using MotionVerdict::MotionVerdict;
  void record(const Verdict& verdict, slope::srm::SrfRun& run) const override;

protected:
  nlohmann::json own_description() const override;
  double converged_from() const override { return 0.5 * s_.t_settle; }
  const char* converged_reason() const override { return "displacement converged"; }
  std::string exponent_reason(bool failed) const override;
};

// `arrest`: judged by events, the slope at rest (stable) or running away (failed), from
// arrest_from on; t_settle a cap, 10 samples per period.
class ArrestVerdict : public MotionVerdict {
public:
  using MotionVerdict::MotionVerdict;
  double sample_interval() const override { return std::max(0.1 * s_.period, 1e-4); }

protected:
  nlohmann::json own_description() const override;
  double converged_from() const override { return s_.arrest_from; }
  const char* converged_reason() const override { return "displacement arrested"; }
  std::string exponent_reason(bool failed) const override;
};

// `onset`: arrest's runs, failed as soon as the slope accelerates after its first response.
class OnsetVerdict final : public ArrestVerdict {
public:
  using ArrestVerdict::ArrestVerdict;

protected:
  nlohmann::json own_description() const override;
  bool accelerates(const DisplacementHistory& u) const override;
  bool creeps_to_rest(const DisplacementHistory& u) const override;

private:
  double window() const { return s_.onset_window_periods * s_.period; }
};

// The verdict type of settings.kind.
std::unique_ptr<FosVerdict> make_verdict(const CriterionSettings& settings);

}  // namespace sph
