#include "geostatic_stage.h"

#include "progress.h"

namespace sph {

Stage geostatic_stage(const slope::Scene& scene, const SphSolver& solver) {
  const double zeta = scene.sph.damping >= 0 ? scene.sph.damping : solver.critical_damping();
  return {"geostatic", scene.sph.geostatic_time, zeta, 1.0};
}

void run_stage(SphSolver& solver, const Stage& stage, bool quiet,
               const std::function<void(const StepDiagnostics&)>& after_step) {
  if (solver.time() >= stage.until - 1e-12) return;
  solver.set_damping(stage.damping);
  solver.set_strength_reduction(stage.srf);
  Progress progress(stage.name, solver.time(), stage.until, quiet, solver.scene().sph.progress_every);
  while (solver.time() < stage.until - 1e-12) {
    const StepDiagnostics d = solver.step();
    progress.update(solver.steps(), solver.time(), d.dt, d.vmax);
    if (after_step) after_step(d);
  }
}

}  // namespace sph
