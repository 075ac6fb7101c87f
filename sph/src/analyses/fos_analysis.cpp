#include "fos_analysis.h"

#include "fos_distribution.h"
#include "fos_result.h"
#include "fos_resume.h"
#include "fos_verdict.h"
#include "fos_warm_start.h"
#include "geostatic_stage.h"
#include "particle_generator.h"
#include "sph_solver.h"
#include "srf_run.h"
#include "srf_search.h"
#include "state_io.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sph {

namespace {

using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

// The geostatic stage's SRF: the option's, or by default the scene's (geostatic_srf_of).
double geostatic_srf(const slope::Scene& scene, const FosOptions& opt) {
  return std::isnan(opt.geostatic_srf) ? geostatic_srf_of(scene) : opt.geostatic_srf;
}

// The geostatic stage, once, at the SRF geostatic_srf() (all cores): the same stage as `run`'s, or with
// --resume the state a search in the folder kept (not when its runs were made with other scene
// settings: the state is that scene's). Under MPI rank 0 runs it and hands its state to the
// other ranks, bit for bit. `geo` ends in that state.
SphSolver::State geostatic_start(const slope::Scene& scene, SphSolver& geo, const FosOptions& opt,
                                 const FosRecords& records, const RunLayout& layout, bool quiet) {
  SphSolver::State geostatic;
  if (layout.root()) {
    std::optional<SphSolver::State> kept;
    if (opt.resume && !records.geostatic_of_other_stage(geostatic_srf(scene, opt)))
      kept = records.kept_geostatic(geo.particles().size(), quiet);
    if (kept) {
      geo.restore_state(*kept);
      geostatic = std::move(*kept);
    } else {
      Stage stage = geostatic_stage(scene, geo);
      stage.srf = geostatic_srf(scene, opt);
      run_stage(geo, stage, quiet);
      geostatic = geo.save_state();
      records.write_geostatic(geostatic);
    }
  }
  if (layout.ranks > 1) {
    std::vector<char> bytes;
    if (layout.root()) bytes = pack_state(geostatic);
    share_bytes(bytes, layout);
    if (!layout.root()) {
      geostatic = unpack_state(bytes);
      geo.restore_state(geostatic);
    }
  }
  return geostatic;
}

// The solver settings of the SRF runs (`geo`: the geostatic solver, for the critical damping).
SrfRunSettings srf_run_settings(const slope::Scene& scene, const FosOptions& opt, const SphSolver& geo) {
  const double gamma = scene.material.density * std::hypot(scene.gravity[0], scene.gravity[1]);
  const double H = scene.height();
  SrfRunSettings s;
  s.u_ref = gamma * H * H / scene.material.youngs_modulus;
  s.damping = opt.damping_fraction * geo.critical_damping();
  s.local_damping = opt.local_damping;
  s.viscosity_alpha = opt.viscosity_alpha >= 0.0 ? opt.viscosity_alpha : scene.sph.viscosity_alpha;
  s.artificial_stress = opt.artificial_stress;
  s.small_strain = opt.small_strain;
  return s;
}

// What the solver says about itself in fos.json: the resolution and the criterion (the
// verdict's description, then the run settings the criteria share).
slope::srm::SolverInfo solver_info(const slope::Scene& scene, const FosOptions& opt, const SphSolver& geo,
                                   const SrfRunSettings& s, const FosVerdict& verdict, int workers, bool warm) {
  slope::srm::SolverInfo info;
  info.solver = "sph";
  info.batch = workers;
  const LatticeCover cover = lattice_cover(scene, scene.sph.dx);
  info.resolution = {{"dx", scene.sph.dx}, {"h", geo.smoothing_length()}, {"particles", geo.real_count()},
                     {"lattice_cover_m", {cover.cover_x, cover.cover_y}}, {"lattice_fits", cover.fits()}};
  info.criterion = verdict.describe();
  info.criterion.update({{"u_ref_m", s.u_ref},
                         {"damping_per_s", s.damping},
                         {"damping_fraction_of_critical", opt.damping_fraction},
                         {"local_damping", opt.local_damping},
                         {"viscosity_alpha", s.viscosity_alpha},
                         {"artificial_stress", s.artificial_stress >= 0.0 ? s.artificial_stress
                                                                          : scene.sph.artificial_stress},
                         {"artificial_stress_form", s.artificial_stress >= 0.0 ? "relative" : "gray"},
                         {"warm_start", warm},
                         {"geostatic_srf", geostatic_srf(scene, opt)},
                         {"kinematics", opt.small_strain ? "small_strain" : "large_strain"},
                         {"start_rule", opt.start == SrfStartRule::by_flow_rule ? "by_flow_rule"
                                        : opt.start == SrfStartRule::warm       ? "warm"
                                                                                : "geostatic"},
                         {"interpolated_search", opt.interpolate_search}});
  return info;
}

// --resume: the runs already finished (fos_runs.json, read on rank 0 and handed to all) under
// the same `settings`, replayed by SRF (bit for bit) instead of run again.
std::vector<slope::srm::SrfRun> finished_runs(const FosRecords& records, const nlohmann::json& settings,
                                              const RunLayout& layout, bool quiet) {
  std::vector<char> bytes;
  if (layout.root()) bytes = records.runs_file();
  share_bytes(bytes, layout);
  std::vector<slope::srm::SrfRun> finished = records.finished_runs(bytes, settings, layout.root());
  if (!quiet) std::printf("[fos] resume: %zu finished SRF runs\n", finished.size());
  return finished;
}

// One round of the search (srf_search.h's BatchRunner): the SRFs finished before replayed, the
// others run over the ranks, each rank's side by side in threads that share its cores, each
// run reporting its progress and verdict as it goes (every rank its own runs: a round waits for
// its slowest run, which can take hours on a fine lattice); then (--fields) their final states
// written, every rank's verdicts gathered on every rank, so that every rank follows the same
// search, and the warm start moved on.
struct SearchRound {
  const FosOptions& opt;
  const RunLayout& layout;
  const SrfRunner& runner;
  const std::vector<slope::srm::SrfRun>& finished;
  WarmStart& warm;
  bool warm_start;
  bool quiet;
  bool write_fields;

  std::vector<slope::srm::SrfRun> operator()(const std::vector<double>& srfs) const {
    std::vector<slope::srm::SrfRun> results(srfs.size());
    std::vector<SphSolver::State> end_states(srfs.size());
    const std::vector<size_t> todo = replay_finished(srfs, finished, results, quiet);
    const std::vector<size_t> mine = runs_of_rank(todo, layout);
    // Under MPI the lines of a rank's own runs carry its number.
    const std::string who = layout.ranks > 1 ? "rank " + std::to_string(layout.me) + ": " : "";
    const bool keep = warm_start || write_fields;
    auto run = [&](size_t k, SpareThreads& spare) {
      char label[64] = "";
      if (!opt.quiet) std::snprintf(label, sizeof label, "%sSRF %.4f", who.c_str(), srfs[k]);
      return runner.run(warm.start_for(srfs[k]), srfs[k], keep ? &end_states[k] : nullptr, label, &spare);
    };
    auto done = [&](size_t k) {
      if (!opt.quiet) print_verdict(who, results[k]);
    };
    run_side_by_side(mine, threads_per_run(layout, mine.size(), todo.size()), results, run, done);
    // After the join, one at a time: HDF5 is not thread-safe, and an error reaches the caller.
    if (write_fields)
      for (size_t k : mine) write_run_fields(opt.out_dir, results[k], end_states[k]);
    gather_runs(results, mine, layout);
    warm.advance(srfs, results, todo, end_states);
    std::fflush(stdout);
    return results;
  }
};

// fos.json's solver details: the particles, the geostatic stage, the layout and the savings of
// early stopping (simulated time not run up to t_max, the longest a run goes; wall estimated at
// each run's own rate) and of the geostatic state reused by every run after the first.
nlohmann::json search_details(const slope::srm::SearchResult& s, const SphSolver& geo, double geo_wall, double t_max,
                              const RunLayout& layout, int batch) {
  double sim_saved = 0.0, wall_saved = 0.0, run_wall = 0.0;
  for (const auto& r : s.runs) {
    const double ts = r.details["simulated_time"].get<double>(), w = r.wall_time_s;
    run_wall += w;
    if (ts > 0 && ts < t_max) {
      sim_saved += t_max - ts;
      wall_saved += w * (t_max - ts) / ts;
    }
  }
  return {{"particles", geo.real_count()},
          {"geostatic", {{"simulated_time", geo.time()}, {"wall_time_s", geo_wall}}},
          {"parallel_runs", batch},
          {"mpi_ranks", layout.ranks},
          {"savings",
           {{"early_stop_simulated_time_s", sim_saved},
            {"early_stop_wall_time_s_estimate", wall_saved},
            {"geostatic_reuse_wall_time_s", geo_wall * std::max<double>(0, s.runs.size() - 1)},
            {"srf_runs_wall_time_s", run_wall}}}};
}

}  // namespace

nlohmann::json run_factor_of_safety(const slope::Scene& scene, const FosOptions& opt) {
  const auto t0 = clock_type::now();
  const RunLayout layout = run_layout(opt.parallel_runs);
  const bool root = layout.root();
  const bool quiet = opt.quiet || !root;
  const FosRecords records(opt.out_dir, scene);

  SphSolver geo(scene);
  geo.setup();
  const SphSolver::State geostatic = geostatic_start(scene, geo, opt, records, layout, quiet);
  const double geo_wall = seconds_since(t0);
  if (!quiet)
    std::printf("[fos] geostatic stage: %.3f s simulated in %.1f s wall (%zu real particles)\n", geo.time(), geo_wall,
                geo.real_count());

  // The runs' settings and verdict; the criterion's times in fundamental periods T1 = 4 H / c_p.
  const SrfRunSettings settings = srf_run_settings(scene, opt, geo);
  const std::unique_ptr<const FosVerdict> verdict =
      make_verdict(criterion_settings(opt, 4.0 * scene.height() / geo.sound_speed()));
  const bool warm_start = warm_starts(opt.start, scene.materials);
  // SRF runs at a time. A warm run starts from the state of the largest stable run before it,
  // and its verdict depends on that state (docs/fos.md, Where the runs start), so runs side by
  // side would make the FOS depend on the number of cores: by default a warm search runs one
  // at a time, with all the threads (of rank 0 under MPI); --parallel sets it.
  const int batch = warm_start && opt.parallel_runs <= 0 ? 1 : layout.workers;
  slope::srm::SolverInfo info = solver_info(scene, opt, geo, settings, *verdict, batch, warm_start);
  const nlohmann::json kept_settings = run_settings(scene, info);
  const std::vector<slope::srm::SrfRun> finished =
      opt.resume ? finished_runs(records, kept_settings, layout, quiet) : std::vector<slope::srm::SrfRun>();

  const size_t f0 = geo.feature_index();
  const SrfRunner runner(scene, settings, *verdict, {geo.particles().x[f0], geo.particles().y[f0]});
  WarmStart warm(warm_start, geostatic, runner, records, layout, quiet);
  // --fields: the geostatic state in runs/geostatic/, from which the runs' own displacements
  // are measured, and each run's final state (each rank writes the runs it ran).
  const bool write_fields = opt.write_fields && !opt.out_dir.empty();
  if (write_fields && root) write_state_snapshot(opt.out_dir, "runs/geostatic", geostatic);
  const SearchRound round{opt, layout, runner, finished, warm, warm_start, quiet, write_fields};
  auto write_partial = [&](const std::vector<slope::srm::SrfRun>& runs) {
    if (root && !opt.out_dir.empty()) {
      records.write_runs(runs, kept_settings);
      slope::srm::write_json_atomically(opt.out_dir + "/fos.json", slope::srm::partial_fos_json(scene, info, runs));
    }
  };
  const slope::srm::SearchResult s = slope::srm::search_factor_of_safety(
      scene.strength_reduction, batch, round, write_partial, opt.interpolate_search);

  info.details = search_details(s, geo, geo_wall, verdict->settings().t_max, layout, batch);
  const nlohmann::json j = slope::srm::fos_json(scene, info, s, seconds_since(t0));
  if (root && !opt.out_dir.empty()) slope::srm::write_json_atomically(opt.out_dir + "/fos.json", j);
  return j;
}

}  // namespace sph
