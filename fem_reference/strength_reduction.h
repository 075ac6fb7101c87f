// Strength-reduction plan of the FEM reference: which SRFs to solve and what factor of safety
// (FOS) the results give.
//
// This module owns the search over the strength reduction factor, independent of any solver:
// it calls `solve(srf)` and reads whether the solve converged and the feature point's
// displacement. Two failure signals are reported:
//  - primary: non-convergence of Newton's method within fem.max_iterations in a load step
//    (Griffiths & Lane 1999);
//  - secondary: a jump of the feature point's displacement, |u|(SRF) > jump_factor |u|(SRF_0),
//    with SRF_0 the smallest converged SRF run.
// Plans: "bisect" solves min and max (min must be stable, max must fail), then bisects the
// bracket until it is narrower than the tolerance; "paper" steps from min by `step` until the
// first failure. The FOS is the midpoint of the final bracket [largest stable, smallest failed].
#pragma once

#include "fem_solver.h"
#include "scene.h"

#include <functional>
#include <string>
#include <vector>

namespace slope::fem {

struct PlanOutcome {
  bool bracketed = false;
  double fos = 0.0;
  double stable = 0.0, failed = 0.0;   // bracket by non-convergence
  std::string message;                 // why it could not bracket, if so
  std::vector<SolveResult> runs;       // in the order they were made
  // Displacement-jump signal.
  double jump_factor = 0.0;
  double reference_displacement = 0.0;
  std::vector<bool> jump;              // per run
  bool jump_bracketed = false;
  double jump_stable = 0.0, jump_failed = 0.0;
};

PlanOutcome run_plan(const StrengthReduction& plan, double jump_factor,
                     const std::function<SolveResult(double)>& solve);

}  // namespace slope::fem
