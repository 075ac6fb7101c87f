// One SRF run of the factor-of-safety search: set up from a start state (the geostatic one, or
// with warm_start the end state of a stable run), stepped at the reduced strength until its
// verdict (fos_verdict.h), its record for fos.json.
//
// Owns the run's solver settings (damping, artificial viscosity and stress), the sampling of
// the feature point into the run's history (delta since the geostatic position, u since the
// run's start, both over u_ref), the progress and verdict lines, the failure surface of a
// failed run and the run's final fields (--fields). The verdict and its criterion are
// fos_verdict.h's; which runs go where, fos_distribution.h's.
#pragma once

#include "fos_distribution.h"
#include "fos_verdict.h"
#include "scene.h"
#include "sph_solver.h"
#include "srf_search.h"

#include <array>
#include <cmath>
#include <memory>
#include <string>

namespace sph {

// The solver settings of the SRF runs and the displacement scale.
struct SrfRunSettings {
  double u_ref = 1.0;              // gamma H^2 / E, m
  double damping = 0.0;            // viscous damping (SphSolver::set_damping), 1/s
  double local_damping = 0.0;      // Cundall's alpha (SphSolver::set_local_damping)
  double viscosity_alpha = 0.0;    // artificial viscosity of the SRF runs
  double artificial_stress = -1.0; // relative-form artificial stress (< 0: the scene's, Gray's form)
  bool small_strain = false;       // SphSolver::set_small_strain
};

// The state an SRF run starts from: the end state of the run at `srf`, or the geostatic state
// (srf -inf).
struct SrfStart {
  double srf = -INFINITY;
  std::shared_ptr<const SphSolver::State> state;
};

// The SRF runs of one search: the scene, the settings, the verdict and the feature point's
// geostatic position, from which every run's delta is measured whatever its start.
class SrfRunner {
public:
  SrfRunner(const slope::Scene& scene, const SrfRunSettings& settings, const FosVerdict& verdict,
            const std::array<double, 2>& feature_origin)
      : scene_(scene), settings_(settings), verdict_(verdict), origin_(feature_origin) {}

  // One run at `srf` from `start`. `end_state` (optional) receives the final state.
  // `progress_label` (empty: none) heads a progress line every 30 s of wall time; its ETA is to
  // the verdict's cap, which an event may end sooner. `spare`: threads to take between steps.
  slope::srm::SrfRun run(const SrfStart& start, double srf, SphSolver::State* end_state = nullptr,
                         const std::string& progress_label = {}, SpareThreads* spare = nullptr) const;

private:
  const slope::Scene& scene_;
  const SrfRunSettings settings_;
  const FosVerdict& verdict_;
  const std::array<double, 2> origin_;
};

// The line of a finished SRF run; `who` heads it ("rank 1: " under MPI).
void print_verdict(const std::string& who, const slope::srm::SrfRun& run);

// --fields: `state` as one snapshot (real particles and dummies) in out_dir/name/.
void write_state_snapshot(const std::string& out_dir, const std::string& name, const SphSolver::State& state);
// --fields: a run's final state in out_dir/runs/srf_<SRF>/, named in its record ("fields").
void write_run_fields(const std::string& out_dir, slope::srm::SrfRun& run, const SphSolver::State& end);

}  // namespace sph
