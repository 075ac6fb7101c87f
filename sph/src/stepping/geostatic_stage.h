// The stages of an SPH run, and the one definition of the geostatic stage.
//
// This module owns how a stage is run (damping, strength reduction factor, the step loop with
// its progress line) and what the geostatic stage is, for `slope-sph run` and `slope-sph fos`
// alike:
//   geostatic stage: gravity at full strength (SRF 1) with mass-proportional damping zeta
//     (sph.damping, or when negative the critical damping of the fundamental vertical mode,
//     2 pi c_p / (2 H)), from t = 0 to sph.geostatic_time; the quasi-static equilibrium every
//     later stage starts from. sph.geostatic_time = 0 means no geostatic stage: `run` starts
//     from the unstressed state, and `fos` refuses the scene (its SRF runs need the
//     equilibrium; scene_rules.h).
#pragma once

#include "scene.h"
#include "sph_solver.h"

#include <functional>

namespace sph {

struct Stage {
  const char* name;  // shown in progress lines
  double until;      // s, simulated time at which the stage ends
  double damping;    // 1/s, mass-proportional damping zeta
  double srf;        // strength reduction factor
};

// The geostatic stage of the scene, for this solver (its sound speed sets the auto damping).
Stage geostatic_stage(const slope::Scene& scene, const SphSolver& solver);

// Runs the solver to stage.until at the stage's damping and SRF, with a progress line unless
// `quiet`; `after_step` (optional) is called after every step. Throws Diverged.
void run_stage(SphSolver& solver, const Stage& stage, bool quiet,
               const std::function<void(const StepDiagnostics&)>& after_step = {});

}  // namespace sph
