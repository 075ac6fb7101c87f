#include "fos_verdict.h"

#include <string>

namespace sph {

CriterionSettings criterion_settings(const FosOptions& opt, double period) {
  CriterionSettings s;
  s.kind = opt.criterion;
  s.period = period;
  s.delta_fail = opt.delta_fail;
  s.t_settle = opt.settle_periods * period;
  s.t_max = s.kind == FosCriterion::threshold ? opt.max_over_settle * s.t_settle : s.t_settle;
  s.settle_fraction = opt.settle_fraction;
  s.creep_exponent_fail = opt.creep_exponent_fail;
  s.converged_change = opt.converged_change;
  s.arrest_from = opt.arrest_from_periods * period;
  s.onset_window_periods = opt.onset_window_periods;
  s.onset_peak_fraction = opt.onset_peak_fraction;
  s.decay_ratio = opt.onset_decay_ratio;
  s.decay_from = opt.onset_decay_from_periods * period;
  return s;
}

double creep_exponent(const DisplacementHistory& u, double t, double converged) {
  const double a = value_at(u, 0.5 * t), b = u.back()[1];
  if (b - a < converged) return 0.0;
  if (a <= 0.0) return INFINITY;
  return std::log2(b / a);
}

std::optional<Verdict> FosVerdict::judge(const RunHistory& h) const {
  if (h.delta.back()[1] > s_.delta_fail) return Verdict{true, "E|du|/(gamma H^2) exceeded delta_fail"};
  return judge_motion(h);
}

nlohmann::json FosVerdict::describe() const {
  nlohmann::json j = own_description();
  j.update({{"delta_fail", s_.delta_fail}, {"t_settle_s", s_.t_settle}, {"t_max_s", s_.t_max}});
  return j;
}

// Threshold: the change of delta over the last t_settle / 2 (infinite before t_settle / 2).
std::optional<Verdict> ThresholdVerdict::judge_motion(const RunHistory& h) const {
  const double t = h.delta.back()[0], d = h.delta.back()[1];
  double change = INFINITY;
  for (auto it = h.delta.rbegin(); it != h.delta.rend(); ++it)
    if ((*it)[0] <= t - 0.5 * s_.t_settle) {
      change = d - (*it)[1];
      break;
    }
  const bool settled = std::abs(change) < settle_change_;
  if (t >= s_.t_settle && settled) return Verdict{false, "displacement converged"};
  if (t >= s_.t_max)
    return Verdict{!settled, settled ? "displacement converged at t_max" : "still moving at t_max"};
  return std::nullopt;
}

nlohmann::json ThresholdVerdict::own_description() const {
  return {{"name", "threshold"},
          {"text",
           "feature-point displacement since the geostatic state, delta = E|du|/(gamma H^2): "
           "failed when delta > delta_fail; stable when, after t_settle, delta changed by less "
           "than settle_fraction * delta_fail over the last t_settle/2; at t_max still moving "
           "is failed"},
          {"settle_fraction", s_.settle_fraction}};
}

// Stable once the displacement has stopped, |u(t) - u(t/2)| below converged_change, from
// converged_from() on; failed as soon as the slope accelerates (onset); at t_settle, judged by
// the creep exponent.
std::optional<Verdict> MotionVerdict::judge_motion(const RunHistory& h) const {
  const double t = h.u.back()[0];
  const double change = h.u.back()[1] - value_at(h.u, 0.5 * t);
  if (t >= converged_from() && std::abs(change) < s_.converged_change)
    return Verdict{false, converged_reason(), 0.0};
  if (accelerates(h.u))
    return Verdict{true, "the slope accelerates: mean speed over the last window above that over the window before"};
  if (creeps_to_rest(h.u))
    return Verdict{false, "the slope creeps to rest: mean speed over the last window at most decay_ratio times that at t/2",
                   creep_exponent(h.u, t, s_.converged_change)};
  if (t >= s_.t_settle) {
    const double n = creep_exponent(h.u, t, s_.converged_change);
    const bool failed = n >= s_.creep_exponent_fail;
    return Verdict{failed, exponent_reason(failed), n};
  }
  return std::nullopt;
}

void MotionVerdict::record(const Verdict& v, slope::srm::SrfRun& run) const {
  run.details["creep_exponent"] =
      std::isfinite(v.creep_exponent) ? nlohmann::json(v.creep_exponent) : nlohmann::json();
}

nlohmann::json MotionVerdict::own_description() const {
  return {{"creep_exponent_fail", s_.creep_exponent_fail}, {"converged_change", s_.converged_change}};
}

std::string MotionVerdict::exponent_rule(bool failed) {
  return failed ? "creep exponent at or above creep_exponent_fail" : "creep exponent below creep_exponent_fail";
}

// The search's indicator (srf_search.h): n - creep_exponent_fail, where n was judged.
void CreepVerdict::record(const Verdict& v, slope::srm::SrfRun& run) const {
  MotionVerdict::record(v, run);
  if (std::isfinite(v.creep_exponent)) run.indicator = v.creep_exponent - s_.creep_exponent_fail;
}

nlohmann::json CreepVerdict::own_description() const {
  nlohmann::json j = MotionVerdict::own_description();
  j.update({{"name", "creep"},
            {"text",
             "creep exponent of the feature point's displacement u since the run's start, "
             "n = log2(u(t)/u(t/2)), at t = t_settle: failed when n >= creep_exponent_fail "
             "(the displacement grows at least as fast as the square root of time; steady flow "
             "gives 1, a converged displacement 0), else stable; stable earlier when, from "
             "t_settle/2 on, |u(t) - u(t/2)| < converged_change; failed as soon as delta = "
             "E|du|/(gamma H^2) since the geostatic state exceeds delta_fail (runaway)"}});
  return j;
}

std::string CreepVerdict::exponent_reason(bool failed) const { return exponent_rule(failed) + " at t_settle"; }

namespace {

// The runs of arrest and onset, and the rules they share.
constexpr const char* kLocalDampingRuns =
    "feature-point displacement u since the run's start, with Cundall's local damping: ";
constexpr const char* kArrestRules =
    "stable as soon as, from arrest_from on, |u(t) - u(t/2)| < converged_change (the "
    "slope has come to rest); failed as soon as delta = E|du|/(gamma H^2) since the "
    "geostatic state exceeds delta_fail (runaway); at t_settle (a cap), failed when "
    "n = log2(u(t)/u(t/2)) >= creep_exponent_fail, else stable";

}  // namespace

nlohmann::json ArrestVerdict::own_description() const {
  nlohmann::json j = MotionVerdict::own_description();
  j.update({{"name", "arrest"},
            {"text", std::string(kLocalDampingRuns) + kArrestRules},
            {"arrest_from_s", s_.arrest_from}});
  return j;
}

std::string ArrestVerdict::exponent_reason(bool failed) const {
  return "still moving at t_settle: " + exponent_rule(failed);
}

// The mean speed over the last window above that over the window before, both after
// arrest_from, while the slope moves faster than converged_change per period (motion_onset.h).
bool OnsetVerdict::accelerates(const DisplacementHistory& u) const {
  return accelerating(u, window(), s_.arrest_from, s_.converged_change / s_.period, s_.onset_peak_fraction);
}

bool OnsetVerdict::creeps_to_rest(const DisplacementHistory& u) const {
  return creeping_to_rest(u, window(), s_.decay_from, s_.decay_ratio);
}

nlohmann::json OnsetVerdict::own_description() const {
  nlohmann::json j = ArrestVerdict::own_description();
  j.update({{"name", "onset"},
            {"text", std::string(kLocalDampingRuns) +
                         "failed as soon as the mean speed over the last onset_window exceeds that over the "
                         "window before (the slope accelerates: a mechanism drives it), both windows after "
                         "arrest_from, while it moves faster than converged_change per fundamental period and "
                         "at least onset_peak_fraction of its largest one-window mean speed so far; " +
                         kArrestRules},
            {"onset_window_s", window()},
            {"onset_window_periods", s_.onset_window_periods},
            {"onset_peak_fraction", s_.onset_peak_fraction}});
  if (s_.decay_ratio > 0.0)
    j.update({{"onset_decay_ratio", s_.decay_ratio}, {"onset_decay_from_s", s_.decay_from},
              {"text", j["text"].get<std::string>() +
                           "; stable as soon as, from onset_decay_from on, the mean speed over the last onset_window is "
                           "at most onset_decay_ratio times that over the window ending at t/2 (the slope creeps to "
                           "rest)"}});
  return j;
}

std::unique_ptr<FosVerdict> make_verdict(const CriterionSettings& s) {
  switch (s.kind) {
    case FosCriterion::threshold: return std::make_unique<ThresholdVerdict>(s);
    case FosCriterion::creep: return std::make_unique<CreepVerdict>(s);
    case FosCriterion::arrest: return std::make_unique<ArrestVerdict>(s);
    case FosCriterion::onset: break;
  }
  return std::make_unique<OnsetVerdict>(s);
}

}  // namespace sph
