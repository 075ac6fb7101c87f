// Factor of safety by strength reduction in SPH (the paper's section 4.2, made exact).
//
// Owns the SPH side of the strength-reduction procedure: one geostatic stage at full strength
// (geostatic_stage.h), then one run per SRF, each restarted from that equilibrium state (or,
// with warm_start, from the end state of the largest stable SRF so far) and judged by the
// feature point (the crest). The search over those verdicts and fos.json belong
// to the shared module strength_reduction/ (srf_search.h, fos_result.h).
//
// Judgement of one SRF run (docs/fos.md), by default (`creep`) on the creep exponent of the
// feature point's displacement u since the run's start (normalised by gamma H^2 / E),
// n(t) = log2(u(t) / u(t/2)):
//   failed   when n >= creep_exponent_fail (0.5) at t = t_settle, else stable;
//   stable   earlier, from t_settle / 2 on, once |u(t) - u(t/2)| < converged_change;
//   failed   as soon as delta = E |du| / (gamma H^2) since the geostatic state > delta_fail.
// The `threshold` criterion (before): failed as soon as delta > delta_fail; stable as soon as
// t >= t_settle and delta changed by less than settle_fraction * delta_fail over the last
// t_settle / 2; at t_max = 4 t_settle still moving is failed.
// `arrest` and `onset` (local damping; stable at rest, failed at a runaway, and for onset as
// soon as the slope accelerates, motion_onset.h): below, and docs/fos.md.
// t_settle = 10 periods of the fundamental mode, T1 = 4 H / c_p.
// The runs carry light damping (a fraction of critical) so that a stable slope settles.
#pragma once

#include "scene.h"

#include <nlohmann/json.hpp>

#include <string>

namespace sph {

// How one SRF run is judged (docs/fos.md): `creep` (default) by the creep exponent of the
// feature point's displacement at t_settle, `threshold` by the displacement threshold and its
// convergence over a window (the criterion before; kept for comparison).
// `arrest`: with Cundall's local damping, run until the displacement has stopped (stable) or
// run away (failed), t_settle only a cap.
// `onset`: as `arrest`, and failed as soon as the slope accelerates (motion_onset.h): the mean
// speed over one window exceeds that over the window before.
enum class FosCriterion { creep, threshold, arrest, onset };

struct FosOptions {
  std::string out_dir;     // must exist; fos.json goes there
  int parallel_runs = 0;   // SRF runs at a time; 0: the number of cores (of all MPI ranks)
  bool quiet = false;
  bool resume = false;     // reuse the finished SRF runs of out_dir/fos_runs.json and the
                           // geostatic state of out_dir/fos_geostatic.bin
  FosCriterion criterion = FosCriterion::creep;
  double creep_exponent_fail = 0.5;  // creep: failed when log2(u(t)/u(t/2)) >= this at t_settle
  double converged_change = 1e-3;    // creep, arrest: |u(t) - u(t/2)| below this (normalised) is converged
  double arrest_from_periods = 2.0;  // arrest, onset: the convergence and onset tests start after this many periods
  double onset_window_periods = 1.0; // onset: the window of the mean speeds, in fundamental periods
  double onset_peak_fraction = 0.25; // onset: a rise counts while the speed is at least this fraction of the run's peak
  double delta_fail = 5.0;          // failure threshold on E |du| / (gamma H^2) (creep: runaway)
  double settle_fraction = 0.02;    // threshold: stable when the last window moved less than this * delta_fail
  double damping_fraction = 0.25;   // of critical damping, during the SRF runs
  double local_damping = 0.0;       // Cundall's local damping alpha of the SRF runs (0: off)
  double settle_periods = 10.0;     // t_settle in fundamental periods
  double max_over_settle = 4.0;     // threshold: t_max / t_settle (creep: t_max = t_settle)
  bool interpolate_search = true;   // place bisection points by the runs' creep exponents
  bool warm_start = false;          // start each run from the largest stable SRF's end state
                                    // (false: every run from the geostatic state; docs/fos.md
                                    // says why it is off by default)
  bool write_fields = false;        // the final particle fields of every SRF run, to
                                    // out_dir/runs/srf_<SRF>/fields.{h5,xdmf} (field_writer.h)
};

// The arrest criterion with its defaults: no viscous damping, Cundall's alpha 0.8 (the value
// of explicit finite-difference codes for static problems), a cap t_settle of 160 periods
// (every run near the FOS decided before it in the measurements of docs/fos.md).
inline void use_arrest_criterion(FosOptions& o) {
  o.criterion = FosCriterion::arrest;
  o.damping_fraction = 0.0;
  o.local_damping = 0.8;
  o.settle_periods = 160.0;
}

// The onset criterion: the arrest criterion's runs (and defaults), judged failed as soon as the
// slope accelerates after its first response (docs/fos.md, The onset criterion).
inline void use_onset_criterion(FosOptions& o) {
  use_arrest_criterion(o);
  o.criterion = FosCriterion::onset;
}

// Runs the procedure; returns fos.json's content (schema in docs/fos.md). ["bracketed"] false:
// the plan could not bracket (the caller exits 3). The scene must pass
// slope::check_strength_reduction_scene (scene_rules.h).
nlohmann::json run_factor_of_safety(const slope::Scene& scene, const FosOptions& options);

}  // namespace sph
