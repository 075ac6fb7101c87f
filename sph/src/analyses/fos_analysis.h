// Factor of safety by strength reduction in SPH (the paper's section 4.2, made exact).
//
// Owns the SPH side of the strength-reduction procedure: one geostatic stage at full strength
// (geostatic_stage.h), then one run per SRF, each restarted from that equilibrium state (or,
// warm, from the end state of the largest stable SRF so far: SrfStartRule) and judged by the
// feature point (the crest). The search over those verdicts and fos.json belong
// to the shared module strength_reduction/ (srf_search.h, fos_result.h). Its pieces:
// fos_analysis.cpp the search driver, srf_run.h one SRF run, fos_verdict.h the verdict of a
// run under each criterion, fos_resume.h the records --resume reads, fos_distribution.h the
// spread of a round's runs over ranks and threads, fos_warm_start.h the warm start.
//
// Judgement of one SRF run (docs/fos.md), by default (`onset`) with Cundall's local damping:
// stable once at rest, failed as soon as the slope accelerates after its first response
// (motion_onset.h) or delta exceeds delta_fail. `creep`, on the creep exponent of the feature
// point's displacement u since the run's start (normalised by gamma H^2 / E),
// n(t) = log2(u(t) / u(t/2)), with light viscous damping:
//   failed   when n >= creep_exponent_fail (0.5) at t = t_settle, else stable;
//   stable   earlier, from t_settle / 2 on, once |u(t) - u(t/2)| < converged_change;
//   failed   as soon as delta = E |du| / (gamma H^2) since the geostatic state > delta_fail.
// The `threshold` criterion (before): failed as soon as delta > delta_fail; stable as soon as
// t >= t_settle and delta changed by less than settle_fraction * delta_fail over the last
// t_settle / 2; at t_max = 4 t_settle still moving is failed.
// `arrest`: onset's runs, failed only at a runaway. Below, and docs/fos.md.
// t_settle (creep: 10, onset and arrest: a cap of 160) periods of the fundamental mode, T1 = 4 H / c_p.
#pragma once

#include "scene.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace sph {

// How one SRF run is judged (docs/fos.md):
// `onset` (default): with Cundall's local damping, stable once at rest, failed as soon as the
// slope accelerates (motion_onset.h): the mean speed over one window exceeds that over the
// window before; t_settle only a cap. Its FOS does not move with delta_fail or the cap.
// `arrest`: the same runs, failed only when the displacement runs away.
// `creep` (the default before 2026-12-20) by the creep exponent of the feature point's
// displacement at t_settle, `threshold` by the displacement threshold and its convergence
// over a window (kept for comparison).
enum class FosCriterion { creep, threshold, arrest, onset };

// Where the SRF runs start (docs/fos.md, Where the runs start):
// `by_flow_rule` (default): warm for an associated material (psi = phi), whose collapse load
//   does not depend on the loading path, and there the warm start lands nearer the exact
//   factors of safety at a fraction of the cost; from the geostatic state for a non-associated
//   one, whose FOS depends on the path, as the FEM reference and Griffiths & Lane solve every
//   SRF from the initial state;
// `geostatic` (--cold-start): every run from the geostatic state;
// `warm` (--warm-start): every run from the end state of the largest stable SRF so far.
enum class SrfStartRule { by_flow_rule, geostatic, warm };

// Whether the runs start warm under `rule` for `material`.
inline bool warm_starts(SrfStartRule rule, const slope::Material& material) {
  if (rule == SrfStartRule::by_flow_rule) return material.dilatancy_angle == material.friction_angle;
  return rule == SrfStartRule::warm;
}
// The same for a scene's materials: by the flow rule, warm only when every Drucker-Prager
// material is associated.
inline bool warm_starts(SrfStartRule rule, const std::vector<slope::Material>& materials) {
  if (rule != SrfStartRule::by_flow_rule) return rule == SrfStartRule::warm;
  for (const slope::Material& m : materials)
    if (m.model == slope::MaterialModel::drucker_prager && !warm_starts(rule, m)) return false;
  return true;
}

struct FosOptions {
  std::string out_dir;     // must exist; fos.json goes there
  int parallel_runs = 0;   // SRF runs at a time; 0: the number of cores (of all MPI ranks), a warm search 1
  bool quiet = false;
  bool resume = false;     // reuse the finished SRF runs of out_dir/fos_runs.json and the
                           // geostatic state of out_dir/fos_geostatic.bin
  // The defaults are the onset criterion's (use_onset_criterion); use_creep_criterion and
  // use_arrest_criterion set those of the others.
  FosCriterion criterion = FosCriterion::onset;
  double creep_exponent_fail = 0.5;  // creep: failed when log2(u(t)/u(t/2)) >= this at t_settle
  double converged_change = 1e-3;    // creep, arrest: |u(t) - u(t/2)| below this (normalised) is converged
  double arrest_from_periods = 2.0;  // arrest, onset: the convergence and onset tests start after this many periods
  double onset_window_periods = 1.0; // onset: the window of the mean speeds, in fundamental periods
  double onset_peak_fraction = 0.25; // onset: a rise counts while the speed is at least this fraction of the run's peak
  double onset_decay_ratio = 0.5;    // onset: stable once the speed v(t) <= this * v(t/2) (0: off; motion_onset.h)
  double onset_decay_from_periods = 10.0;  // onset: that test from this many periods on
  double delta_fail = 5.0;          // failure threshold on E |du| / (gamma H^2) (creep: runaway)
  double settle_fraction = 0.02;    // threshold: stable when the last window moved less than this * delta_fail
  double damping_fraction = 0.0;    // of critical damping, during the SRF runs (creep: 0.25)
  double local_damping = 0.8;       // Cundall's local damping alpha of the SRF runs (0: off; creep: 0)
  // Monaghan's linear artificial viscosity of the SRF runs (< 0: the scene's sph.viscosity_alpha;
  // creep: the scene's). 1.0 slows the 2 dx mode that tension behind the crest makes grow on
  // fine lattices at h/dx 1.2 (the tensile instability; docs/fos.md, The tensile instability of
  // the rest state); its viscous stress in the slow slide, ~ alpha c h rho / 8 times the strain
  // rate, is below a pascal.
  double viscosity_alpha = 1.0;
  // Artificial stress epsilon of the SRF runs in the relative form (interactions.h: zero on the
  // reference lattice, a restoring term against the 2 dx mode, which without it regrows near
  // the FOS on the finest lattices; docs/fos.md, The relative artificial stress); 0: off;
  // < 0: the scene's sph.artificial_stress in Gray's form (creep, threshold).
  double artificial_stress = 0.3;
  double settle_periods = 160.0;    // t_settle in fundamental periods (creep: 10; onset, arrest: a cap)
  double max_over_settle = 4.0;     // threshold: t_max / t_settle (creep: t_max = t_settle)
  bool interpolate_search = true;   // place bisection points by the runs' creep exponents
  SrfStartRule start = SrfStartRule::by_flow_rule;  // where the runs start (above)
  // The strength reduction factor of the geostatic stage (docs/fos.md, SPH: procedure); NaN
  // (default): geostatic_srf_of(scene), at least as strong as every run of the search, so that
  // a slope whose FOS lies below 1 does not slump before its runs start.
  double geostatic_srf = NAN;
  // The SRF runs' kinematics (docs/fos.md, Small strain): true (default), small strain
  // (SphSolver::set_small_strain: the configuration of the start state, as in limit analysis
  // and the FEM reference); false, large strain (the paper's: the slope moves, and a slide can
  // come to rest in a new, flatter shape that stands, which the verdict then calls stable).
  bool small_strain = true;
  bool write_fields = false;        // the final particle fields of every SRF run, to
                                    // out_dir/runs/srf_<SRF>/fields.{h5,xdmf} (field_writer.h)
};

// The geostatic stage's SRF by default: min(1, strength_reduction.min), full strength unless
// the search tries SRFs below 1.
inline double geostatic_srf_of(const slope::Scene& scene) { return std::min(1.0, scene.strength_reduction.min); }

// The onset criterion with its defaults (those of FosOptions): no viscous damping, Cundall's
// alpha 0.8 (the value of explicit finite-difference codes for static problems), a cap t_settle
// of 160 periods (most runs are decided by an event well before it; docs/fos.md), artificial
// viscosity 1.0 and the relative artificial stress 0.3; failed as soon as the slope
// accelerates after its first response, stable once at rest or, from 10 periods on, once its
// speed falls faster than 1/t (onset_decay_ratio 0.5).
inline void use_onset_criterion(FosOptions& o) {
  o.criterion = FosCriterion::onset;
  o.onset_decay_ratio = 0.5;
  o.damping_fraction = 0.0;
  o.local_damping = 0.8;
  o.viscosity_alpha = 1.0;
  o.artificial_stress = 0.3;
  o.settle_periods = 160.0;
}

// The arrest criterion: the onset criterion's runs, failed only when they run away.
inline void use_arrest_criterion(FosOptions& o) {
  use_onset_criterion(o);
  o.criterion = FosCriterion::arrest;
}

// The creep criterion with its defaults: 25 % of critical viscous damping, no local damping,
// the scene's artificial viscosity and artificial stress, t_settle 10 periods; `threshold` runs
// the same way.
inline void use_creep_criterion(FosOptions& o, FosCriterion kind = FosCriterion::creep) {
  o.criterion = kind;
  o.damping_fraction = 0.25;
  o.local_damping = 0.0;
  o.viscosity_alpha = -1.0;
  o.artificial_stress = -1.0;
  o.settle_periods = 10.0;
}

// Runs the procedure; returns fos.json's content (schema in docs/fos.md). ["bracketed"] false:
// the plan could not bracket (the caller exits 3). The scene must pass
// slope::check_strength_reduction_scene (scene_rules.h).
nlohmann::json run_factor_of_safety(const slope::Scene& scene, const FosOptions& options);

}  // namespace sph
