#include "srf_run.h"

#include "failure_path.h"
#include "field_writer.h"
#include "fos_result.h"
#include "progress.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

namespace sph {

namespace {

using clock_type = std::chrono::steady_clock;

// Wall seconds between the progress lines of an SRF run (several run at once, for up to hours).
constexpr double kSrfProgressSeconds = 30.0;

// The solver of a run: the scene's, restored to `start`, at the run's SRF and settings.
void prepare(SphSolver& solver, const SrfStart& start, double srf, const SrfRunSettings& s) {
  solver.setup();
  solver.restore_state(*start.state);
  solver.set_strength_reduction(srf);
  solver.set_damping(s.damping);
  solver.set_local_damping(s.local_damping);
  solver.set_viscosity_alpha(s.viscosity_alpha);
  if (s.artificial_stress >= 0.0) solver.set_artificial_stress(s.artificial_stress, true);
  solver.set_small_strain(s.small_strain);
}

// The feature point's history of one run (fos_verdict.h's RunHistory): delta since its
// geostatic position, u since its position at the run's start, both over u_ref, from (0, ...).
class FeatureTrack {
public:
  FeatureTrack(const SphSolver& solver, const std::array<double, 2>& origin, double u_ref)
      : solver_(solver), origin_(origin), u_ref_(u_ref), t_start_(solver.time()), start_(position()) {
    history_.delta.push_back({0.0, distance(start_, origin_)});
    history_.u.push_back({0.0, 0.0});
  }
  // Simulated time since the run's start.
  double time() const { return solver_.time() - t_start_; }
  // A sample at the run's time t.
  void sample(double t) {
    const std::array<double, 2> p = position();
    history_.delta.push_back({t, distance(p, origin_)});
    history_.u.push_back({t, distance(p, start_)});
  }
  const RunHistory& history() const { return history_; }

private:
  // The feature point's position (one search of the particles by id per sample).
  std::array<double, 2> position() const { return solver_.feature_position(); }
  double distance(const std::array<double, 2>& p, const std::array<double, 2>& q) const {
    return std::hypot(p[0] - q[0], p[1] - q[1]) / u_ref_;
  }

  const SphSolver& solver_;
  const std::array<double, 2> origin_;
  const double u_ref_, t_start_;
  const std::array<double, 2> start_;
  RunHistory history_;
};

struct Stepped {
  Verdict verdict;
  long steps = 0;
};

// Steps `solver` until `verdict` judges the run at a sample (every sample_interval() of
// simulated time), or until it diverges (failed).
Stepped step_to_verdict(SphSolver& solver, FeatureTrack& track, const FosVerdict& verdict, Progress& progress,
                        SpareThreads* spare) {
  const double sample = verdict.sample_interval();
  double next_sample = sample;
  long steps = 0;
  try {
    for (;;) {
      const StepDiagnostics diag = solver.step();
      ++steps;
      if (spare)
        if (const int more = spare->take(); more > 0) omp_set_num_threads(omp_get_max_threads() + more);
      const double t = track.time();
      if (progress.due(steps)) {
        char note[64];
        std::snprintf(note, sizeof note, "E|du|/(gamma H^2) = %.3g (ETA: to the cap)", track.history().delta.back()[1]);
        progress.print(steps, t, diag.dt, diag.vmax, note);
      }
      if (t < next_sample) continue;
      next_sample += sample;
      track.sample(t);
      if (std::optional<Verdict> v = verdict.judge(track.history())) return {std::move(*v), steps};
    }
  } catch (const Diverged& e) {
    return {Verdict{true, std::string("diverged: ") + e.what()}, steps};
  }
}

// The failure surface of a failed run: the centreline of its largest plastic band (eps_p at
// least a quarter of the run's largest), on the initial positions, to compare with FEM and
// limit equilibrium.
std::vector<slope::Vec2> failure_surface(const slope::Scene& scene, const Particles& p) {
  double eps_max = 0.0;
  for (size_t k = 0; k < p.size(); ++k)
    if (p.kind[k] == Kind::real) eps_max = std::max(eps_max, p.eps_p[k]);
  const std::vector<Band> bands = FailureTracker(scene, scene.sph.dx, std::max(0.25 * eps_max, 1e-6)).bands(p);
  return bands.empty() ? std::vector<slope::Vec2>() : bands.front().initial_centreline;
}

}  // namespace

slope::srm::SrfRun SrfRunner::run(const SrfStart& start, double srf, SphSolver::State* end_state,
                                  const std::string& progress_label, SpareThreads* spare) const {
  const auto t0 = clock_type::now();
  SphSolver solver(scene_);
  prepare(solver, start, srf, settings_);
  FeatureTrack track(solver, origin_, settings_.u_ref);
  Progress progress(progress_label, 0.0, verdict_.cap(), progress_label.empty(), scene_.sph.progress_every,
                    kSrfProgressSeconds);
  const Stepped stepped = step_to_verdict(solver, track, verdict_, progress, spare);

  const RunHistory& h = track.history();
  const Particles& p = solver.particles();
  const size_t i = solver.feature_index();
  const std::array<double, 2> fp = solver.feature_position();
  const double t_run = track.time();
  slope::srm::SrfRun run;
  run.srf = srf;
  run.failed = stepped.verdict.failed;
  run.normalised_displacement = h.delta.back()[1];
  run.displacement = h.delta.back()[1] * settings_.u_ref;
  if (run.failed) run.failure_surface = failure_surface(scene_, p);
  run.details = {{"reason", stepped.verdict.reason},
                 {"simulated_time", t_run},
                 {"early_stop", t_run < verdict_.cap() - 1e-12},
                 {"steps", stepped.steps},
                 {"final_displacement", {fp[0] - origin_[0], fp[1] - origin_[1]}},
                 {"final_speed", std::hypot(p.vx[i], p.vy[i])},
                 {"history", h.delta},
                 {"start_srf", std::isfinite(start.srf) ? nlohmann::json(start.srf) : nlohmann::json()}};
  verdict_.record(stepped.verdict, run);
  run.wall_time_s = std::chrono::duration<double>(clock_type::now() - t0).count();
  if (end_state) *end_state = solver.save_state();
  return run;
}

void print_verdict(const std::string& who, const slope::srm::SrfRun& r) {
  std::printf("[fos] %sSRF %.4f: %s after %.3f s simulated (E|du|/(gamma H^2) = %.3g), %.1f s wall\n", who.c_str(),
              r.srf, r.failed ? "failed" : "stable", r.details["simulated_time"].get<double>(),
              r.normalised_displacement, r.wall_time_s);
  std::fflush(stdout);
}

void write_state_snapshot(const std::string& out_dir, const std::string& name, const SphSolver::State& state) {
  const std::string dir = out_dir + "/" + name;
  std::filesystem::create_directories(dir);
  FieldWriter writer(dir, true);
  if (state.ux.empty()) {
    writer.write(state.particles, state.time);
    return;
  }
  // A small-strain run's state: drawn in its deformed configuration, start positions plus the
  // displacements the run integrated.
  Particles deformed = state.particles;
  for (size_t i = 0; i < deformed.size(); ++i)
    if (deformed.kind[i] == Kind::real) {
      deformed.x[i] += state.ux[deformed.id[i]];
      deformed.y[i] += state.uy[deformed.id[i]];
    }
  writer.write(deformed, state.time);
}

void write_run_fields(const std::string& out_dir, slope::srm::SrfRun& run, const SphSolver::State& end) {
  const std::string name = "runs/srf_" + slope::srm::srf_tag(run.srf);
  write_state_snapshot(out_dir, name, end);
  run.details["fields"] = name + "/fields.xdmf";
}

}  // namespace sph
