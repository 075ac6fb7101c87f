#include "fos_analysis.h"

#include "atomic_file.h"

#include "failure_path.h"
#include "field_writer.h"
#include "fos_result.h"
#include "geostatic_stage.h"
#include "motion_onset.h"
#include "mpi_context.h"
#include "particle_generator.h"
#include "progress.h"
#include "sph_solver.h"
#include "srf_search.h"
#include "state_io.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <thread>

namespace sph {

namespace {

using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

struct Criterion {
  FosCriterion kind;
  double u_ref;      // gamma H^2 / E, m
  double delta_fail;
  double settle_change;  // threshold criterion: delta change over a window that counts as converged
  double creep_exponent_fail;  // creep criterion: failed when n >= this
  double converged_change;     // creep criterion: u(t) - u(t/2) below this counts as n = 0
  double arrest_from;          // arrest criterion: the convergence test from this time on (s)
  double period;               // the fundamental period T1 (s)
  double t_settle, t_max, damping;
  double local_damping;  // Cundall's alpha (SphSolver::set_local_damping)
  double viscosity_alpha;  // artificial viscosity of the SRF runs (the scene's where the option is < 0)
  double artificial_stress;  // relative-form artificial stress of the SRF runs (< 0: the scene's, Gray's form)
  double onset_window;   // onset criterion: the window of the mean speeds (s)
  double onset_peak_fraction;  // onset criterion: a rise counts from this fraction of the run's peak speed on
};

// The creep exponent of the displacement u since the run's start over the last octave of time:
// n = log2(u(t) / u(t/2)) (u = A t^n gives n exactly; a converged u gives 0, steady flow 1).
// A change u(t) - u(t/2) below `converged` counts as converged (n = 0).
double creep_exponent(const std::vector<std::array<double, 2>>& u, double t, double converged) {
  const double a = value_at(u, 0.5 * t), b = u.back()[1];
  if (b - a < converged) return 0.0;
  if (a <= 0.0) return INFINITY;
  return std::log2(b / a);
}

// arrest and onset: judged by events (at rest, runaway, onset), t_settle only a cap.
bool judged_by_events(FosCriterion k) { return k == FosCriterion::arrest || k == FosCriterion::onset; }

struct Start {
  double srf = -INFINITY;
  std::shared_ptr<const SphSolver::State> state;
};

// Wall seconds between the progress lines of an SRF run (several run at once, for up to hours).
constexpr double kSrfProgressSeconds = 30.0;

// The threads of a batch's runs that have finished, for the runs still going, which take them
// into their own teams between steps: a batch waits for its slowest run, and near the FOS a
// stable run can take ten times as long as the failed one beside it. The results do not depend
// on the team (parallel.h), so only the wall time changes. SLOPE_SHARE_THREADS=0 in the
// environment keeps every run on the team it started with (for measurements).
class SpareThreads {
public:
  SpareThreads() {
    const char* env = std::getenv("SLOPE_SHARE_THREADS");
    enabled_ = env == nullptr || std::string(env) != "0";
  }
  void give(int n) {
    if (enabled_) spare_.fetch_add(n);
  }
  // Every spare thread (0 when none), for the caller's team.
  int take() { return spare_.load(std::memory_order_relaxed) > 0 ? spare_.exchange(0) : 0; }

private:
  bool enabled_ = true;
  std::atomic<int> spare_{0};
};

// The line of a finished SRF run.
void print_verdict(const std::string& who, const slope::srm::SrfRun& r) {
  std::printf("[fos] %sSRF %.4f: %s after %.3f s simulated (E|du|/(gamma H^2) = %.3g), %.1f s wall\n", who.c_str(),
              r.srf, r.failed ? "failed" : "stable", r.details["simulated_time"].get<double>(),
              r.normalised_displacement, r.wall_time_s);
  std::fflush(stdout);
}

// One SRF run from `start`; the feature point's displacement is measured from its geostatic
// position (ux0, uy0) whatever the start. `end_state` (optional) receives the final state.
// `progress_label` (empty: none) heads a progress line every kSrfProgressSeconds; its ETA is
// to the cap (t_settle, or t_max under the threshold criterion), which an event may end sooner.
slope::srm::SrfRun run_one_srf(const slope::Scene& scene, const Start& start, double ux0, double uy0,
                               double srf, const Criterion& c, SphSolver::State* end_state = nullptr,
                               const std::string& progress_label = {}, SpareThreads* spare = nullptr) {
  const auto t0 = clock_type::now();
  SphSolver solver(scene);
  solver.setup();
  solver.restore_state(*start.state);
  solver.set_strength_reduction(srf);
  solver.set_damping(c.damping);
  solver.set_local_damping(c.local_damping);
  solver.set_viscosity_alpha(c.viscosity_alpha);
  if (c.artificial_stress >= 0.0) solver.set_artificial_stress(c.artificial_stress, true);
  const double t_start = solver.time();
  // The feature point's position (one search of the particles by id per sample).
  auto feature = [&]() {
    const size_t i = solver.feature_index();
    return std::array<double, 2>{solver.particles().x[i], solver.particles().y[i]};
  };
  // delta: since the geostatic state; u: since the run's own start, which the creep criterion
  // judges (for a run from the geostatic state the same as delta).
  const std::array<double, 2> s = feature();
  auto normalised_distance = [&](const std::array<double, 2>& p, double x0, double y0) {
    return std::hypot(p[0] - x0, p[1] - y0) / c.u_ref;
  };
  std::vector<std::array<double, 2>> history{{0.0, normalised_distance(s, ux0, uy0)}};
  std::vector<std::array<double, 2>> u_history{{0.0, 0.0}};
  // Samples of the feature point: 50 per t_settle; for the arrest and onset criteria, whose
  // t_settle is only a cap, 10 per period.
  const bool arrest = judged_by_events(c.kind);
  const double sample = std::max(arrest ? 0.1 * c.period : c.t_settle / 50.0, 1e-4);
  double next_sample = sample;
  std::string verdict, reason;
  double exponent = NAN;
  long steps = 0;
  const double cap = c.kind == FosCriterion::threshold ? c.t_max : c.t_settle;
  Progress progress(progress_label, 0.0, cap, progress_label.empty(), scene.sph.progress_every, kSrfProgressSeconds);
  try {
    while (verdict.empty()) {
      const StepDiagnostics diag = solver.step();
      ++steps;
      if (spare)
        if (const int more = spare->take(); more > 0) omp_set_num_threads(omp_get_max_threads() + more);
      const double t = solver.time() - t_start;
      if (progress.due(steps)) {
        char note[64];
        std::snprintf(note, sizeof note, "E|du|/(gamma H^2) = %.3g (ETA: to the cap)", history.back()[1]);
        progress.print(steps, t, diag.dt, diag.vmax, note);
      }
      if (t < next_sample) continue;
      next_sample += sample;
      const std::array<double, 2> pos = feature();
      const double d = normalised_distance(pos, ux0, uy0);
      history.push_back({t, d});
      u_history.push_back({t, normalised_distance(pos, s[0], s[1])});
      if (d > c.delta_fail) {
        verdict = "failed";
        reason = "E|du|/(gamma H^2) exceeded delta_fail";
        break;
      }
      if (c.kind != FosCriterion::threshold) {
        // Stable once the displacement has stopped, |u(t) - u(t/2)| below converged_change:
        // creep from t_settle / 2 on, without waiting for t_settle; arrest and onset from
        // arrest_from on (their t_settle is only a cap). Onset: failed as soon as the mean
        // speed over the last window exceeds that over the window before, both after
        // arrest_from, while the slope moves (motion_onset.h). At t_settle, judged by the creep
        // exponent.
        const double change = u_history.back()[1] - value_at(u_history, 0.5 * t);
        if (t >= (arrest ? c.arrest_from : 0.5 * c.t_settle) && std::abs(change) < c.converged_change) {
          exponent = 0.0;
          verdict = "stable";
          reason = arrest ? "displacement arrested" : "displacement converged";
        } else if (c.kind == FosCriterion::onset &&
                   accelerating(u_history, c.onset_window, c.arrest_from, c.converged_change / c.period,
                                c.onset_peak_fraction)) {
          verdict = "failed";
          reason = "the slope accelerates: mean speed over the last window above that over the window before";
        } else if (t >= c.t_settle) {
          exponent = creep_exponent(u_history, t, c.converged_change);
          verdict = exponent >= c.creep_exponent_fail ? "failed" : "stable";
          reason = std::string(arrest ? "still moving at t_settle: " : "") +
                   (verdict == "failed" ? "creep exponent at or above creep_exponent_fail"
                                        : "creep exponent below creep_exponent_fail") +
                   (arrest ? "" : " at t_settle");
        }
        continue;
      }
      // Change over the last t_settle / 2.
      double change = INFINITY;
      for (auto it = history.rbegin(); it != history.rend(); ++it)
        if ((*it)[0] <= t - 0.5 * c.t_settle) {
          change = d - (*it)[1];
          break;
        }
      if (t >= c.t_settle && std::abs(change) < c.settle_change) {
        verdict = "stable";
        reason = "displacement converged";
      } else if (t >= c.t_max) {
        verdict = std::abs(change) < c.settle_change ? "stable" : "failed";
        reason = verdict == "stable" ? "displacement converged at t_max" : "still moving at t_max";
      }
    }
  } catch (const Diverged& e) {
    verdict = "failed";
    reason = std::string("diverged: ") + e.what();
  }
  const size_t i = solver.feature_index();
  const double t_run = solver.time() - t_start;
  slope::srm::SrfRun run;
  run.srf = srf;
  run.failed = verdict == "failed";
  run.normalised_displacement = history.back()[1];
  run.displacement = history.back()[1] * c.u_ref;
  // The failure surface of a failed run: the centreline of its largest plastic band (eps_p
  // at least a quarter of the run's largest), on the initial positions, to compare with FEM
  // and limit equilibrium.
  if (run.failed) {
    const Particles& p = solver.particles();
    double eps_max = 0.0;
    for (size_t k = 0; k < p.size(); ++k)
      if (p.kind[k] == Kind::real) eps_max = std::max(eps_max, p.eps_p[k]);
    const std::vector<Band> bands =
        FailureTracker(scene, scene.sph.dx, std::max(0.25 * eps_max, 1e-6)).bands(p);
    if (!bands.empty()) run.failure_surface = bands.front().initial_centreline;
  }
  run.details = {{"reason", reason},
                 {"simulated_time", t_run},
                 {"early_stop", t_run < (c.kind == FosCriterion::threshold ? c.t_max : c.t_settle) - 1e-12},
                 {"steps", steps},
                 {"final_displacement", {solver.particles().x[i] - ux0, solver.particles().y[i] - uy0}},
                 {"final_speed", std::hypot(solver.particles().vx[i], solver.particles().vy[i])},
                 {"history", history},
                 {"start_srf", std::isfinite(start.srf) ? nlohmann::json(start.srf) : nlohmann::json()}};
  if (c.kind != FosCriterion::threshold) {
    run.details["creep_exponent"] = std::isfinite(exponent) ? nlohmann::json(exponent) : nlohmann::json();
    // The search's indicator (srf_search.h): n - creep_exponent_fail, where n was judged (the
    // arrest criterion gives none: its verdicts come from events, not from n).
    if (c.kind == FosCriterion::creep && std::isfinite(exponent))
      run.indicator = exponent - c.creep_exponent_fail;
  }
  run.wall_time_s = seconds_since(t0);
  if (end_state) *end_state = solver.save_state();
  return run;
}

// fos_runs.json: the finished SRF runs, losslessly (encode_run), for --resume, with the settings
// they were made under (run_settings): a run is replayed only under the same settings.
constexpr const char* kRunsSchema = "slope-sph-fos-runs/2";

// What a scene gives an SRF run besides its SRF: geometry, material and the SPH settings that
// enter a step or the geostatic stage (not the outputs, progress or checkpoints of `run`).
nlohmann::json scene_settings(const slope::Scene& s) {
  auto vec = [](const slope::Vec2& v) { return nlohmann::json::array({v[0], v[1]}); };
  nlohmann::json polygon = nlohmann::json::array(), cracks = nlohmann::json::array(),
                 walls = nlohmann::json::array();
  for (const slope::Vec2& v : s.polygon) polygon.push_back(vec(v));
  for (const slope::Crack& c : s.cracks) cracks.push_back({vec(c.a), vec(c.b), c.width});
  for (const slope::Wall& w : s.walls)
    walls.push_back({static_cast<int>(w.type), vec(w.a), vec(w.b), w.extend_a, w.extend_b});
  const slope::Material& m = s.material;
  const slope::SphSettings& p = s.sph;
  return {{"geometry", {{"polygon", polygon}, {"cracks", cracks}, {"walls", walls}, {"gravity", vec(s.gravity)},
                        {"plane", static_cast<int>(s.plane)}, {"feature_point", vec(s.feature_point)}}},
          {"material", {{"model", static_cast<int>(m.model)}, {"density", m.density},
                        {"youngs_modulus", m.youngs_modulus}, {"poisson_ratio", m.poisson_ratio},
                        {"cohesion", m.cohesion}, {"friction_angle", m.friction_angle},
                        {"dilatancy_angle", m.dilatancy_angle}, {"fit", static_cast<int>(m.fit)}}},
          {"sph", {{"dx", p.dx}, {"h_over_dx", p.h_over_dx}, {"kernel", static_cast<int>(p.kernel)},
                   {"kernel_correction", static_cast<int>(p.kernel_correction)}, {"cfl", p.cfl},
                   {"viscosity_alpha", p.viscosity_alpha}, {"viscosity_beta", p.viscosity_beta},
                   {"wall_viscosity_alpha", p.wall_viscosity_alpha}, {"artificial_stress", p.artificial_stress},
                   {"plastic_factor", p.plastic_factor}, {"plastic_factor_strain", p.plastic_factor_strain},
                   {"boundary", static_cast<int>(p.boundary)}, {"crack_faces", static_cast<int>(p.crack_faces)},
                   {"ghost_range", p.ghost_range}, {"geostatic_time", p.geostatic_time}, {"damping", p.damping}}}};
}

// The settings of a search's runs: the scene's, the criterion's (less the search's own
// interpolated_search, which picks SRFs but changes no run) and the resolution.
nlohmann::json run_settings(const slope::Scene& scene, const slope::srm::SolverInfo& info) {
  nlohmann::json criterion = info.criterion;
  criterion.erase("interpolated_search");
  return {{"scene", scene_settings(scene)}, {"criterion", criterion}, {"resolution", info.resolution}};
}

// The first key of `kept` that differs from `now`, as a JSON pointer ("/criterion/delta_fail").
std::string first_difference(const nlohmann::json& kept, const nlohmann::json& now) {
  const nlohmann::json patch = nlohmann::json::diff(kept, now);
  return patch.empty() ? std::string() : patch.front().value("path", std::string("/"));
}

std::vector<char> read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return {};
  return std::vector<char>(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

void write_bytes_atomically(const std::string& path, const std::vector<char>& bytes) {
  slope::write_file_atomically(
      path, [&](std::ostream& f) { f.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); },
      /*binary=*/true);
}

}  // namespace

nlohmann::json run_factor_of_safety(const slope::Scene& scene, const FosOptions& opt) {
  const auto t0 = clock_type::now();
  // SRF runs at a time: --parallel, else one per core of all ranks (each rank's cores: the
  // machine's cores over the ranks on the machine).
  const int ranks = mpi::size(), me = mpi::rank();
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int rank_threads = std::max(1, cores / mpi::local_size());
  const int workers = opt.parallel_runs > 0 ? opt.parallel_runs : (ranks > 1 ? ranks * rank_threads : cores);
  const double gamma = scene.material.density * std::hypot(scene.gravity[0], scene.gravity[1]);
  const double H = scene.height();

  // Geostatic stage, once, at full strength (all cores): the same stage as `run`'s. Under MPI
  // rank 0 runs it and hands its state to the other ranks, bit for bit.
  const bool root = mpi::rank() == 0;
  const bool quiet = opt.quiet || !root;
  SphSolver geo(scene);
  geo.setup();
  SphSolver::State geostatic;
  const std::string geo_path = opt.out_dir.empty() ? std::string() : opt.out_dir + "/fos_geostatic.bin";
  const std::string runs_path = opt.out_dir.empty() ? std::string() : opt.out_dir + "/fos_runs.json";
  if (root) {
    bool restored = false;
    // A folder whose runs were made with other scene settings keeps a geostatic state of
    // that scene: it is not reused either.
    bool same_scene = true;
    if (opt.resume && !runs_path.empty()) {
      const std::vector<char> kept = read_bytes(runs_path);
      const nlohmann::json j = nlohmann::json::parse(kept.begin(), kept.end(), nullptr, false);
      if (!kept.empty() && !j.is_discarded() && j.is_object() && j.contains("settings") &&
          j["settings"].is_object() && j["settings"].contains("scene") &&
          j["settings"]["scene"] != scene_settings(scene)) {
        same_scene = false;
        std::fprintf(stderr, "slope-sph: warning: %s: made with other scene settings (%s); running the geostatic stage\n",
                     runs_path.c_str(), ("/scene" + first_difference(j["settings"]["scene"], scene_settings(scene))).c_str());
      }
    }
    if (opt.resume && same_scene && !geo_path.empty()) {
      const std::vector<char> bytes = read_bytes(geo_path);
      if (!bytes.empty()) {
        try {
          SphSolver::State s = unpack_state(bytes);
          if (s.particles.size() == geo.particles().size()) {
            geo.restore_state(s);
            geostatic = std::move(s);
            restored = true;
            if (!quiet) std::printf("[fos] resume: geostatic state from %s\n", geo_path.c_str());
          }
        } catch (const std::runtime_error& e) {
          std::fprintf(stderr, "slope-sph: warning: %s: %s; running the geostatic stage\n", geo_path.c_str(), e.what());
        }
      }
    }
    if (!restored) {
      run_stage(geo, geostatic_stage(scene, geo), quiet);
      geostatic = geo.save_state();
      if (!geo_path.empty()) write_bytes_atomically(geo_path, pack_state(geostatic));
    }
  }
  if (mpi::size() > 1) {
    std::vector<char> bytes;
    if (root) bytes = pack_state(geostatic);
    mpi::broadcast(bytes);
    if (!root) {
      geostatic = unpack_state(bytes);
      geo.restore_state(geostatic);
    }
  }
  const double geo_wall = seconds_since(t0);
  if (!quiet)
    std::printf("[fos] geostatic stage: %.3f s simulated in %.1f s wall (%zu real particles)\n",
                geo.time(), geo_wall, geo.real_count());

  Criterion c;
  c.kind = opt.criterion;
  c.u_ref = gamma * H * H / scene.material.youngs_modulus;
  c.delta_fail = opt.delta_fail;
  c.settle_change = opt.settle_fraction * opt.delta_fail;
  c.creep_exponent_fail = opt.creep_exponent_fail;
  c.converged_change = opt.converged_change;
  const double period = 4.0 * H / geo.sound_speed();
  c.period = period;
  c.arrest_from = opt.arrest_from_periods * period;
  c.t_settle = opt.settle_periods * period;
  c.t_max = c.kind == FosCriterion::threshold ? opt.max_over_settle * c.t_settle : c.t_settle;
  c.damping = opt.damping_fraction * geo.critical_damping();
  c.local_damping = opt.local_damping;
  c.viscosity_alpha = opt.viscosity_alpha >= 0.0 ? opt.viscosity_alpha : scene.sph.viscosity_alpha;
  c.artificial_stress = opt.artificial_stress;
  c.onset_window = opt.onset_window_periods * period;
  c.onset_peak_fraction = opt.onset_peak_fraction;

  slope::srm::SolverInfo info;
  info.solver = "sph";
  info.batch = workers;
  const LatticeCover cover = lattice_cover(scene, scene.sph.dx);
  info.resolution = {{"dx", scene.sph.dx}, {"h", geo.smoothing_length()}, {"particles", geo.real_count()},
                     {"lattice_cover_m", {cover.cover_x, cover.cover_y}}, {"lattice_fits", cover.fits()}};
  // The criterion's name and text, its own fields, then those the criteria share.
  const std::string local_damping_runs =
      "feature-point displacement u since the run's start, with Cundall's local damping: ";
  const std::string arrest_rules =
      "stable as soon as, from arrest_from on, |u(t) - u(t/2)| < converged_change (the "
      "slope has come to rest); failed as soon as delta = E|du|/(gamma H^2) since the "
      "geostatic state exceeds delta_fail (runaway); at t_settle (a cap), failed when "
      "n = log2(u(t)/u(t/2)) >= creep_exponent_fail, else stable";
  const std::string arrest_text = local_damping_runs + arrest_rules;
  const std::string onset_text =
      local_damping_runs +
      "failed as soon as the mean speed over the last onset_window exceeds that over the "
      "window before (the slope accelerates: a mechanism drives it), both windows after "
      "arrest_from, while it moves faster than converged_change per fundamental period and "
      "at least onset_peak_fraction of its largest one-window mean speed so far; " +
      arrest_rules;
  const char* creep_text =
      "creep exponent of the feature point's displacement u since the run's start, "
      "n = log2(u(t)/u(t/2)), at t = t_settle: failed when n >= creep_exponent_fail "
      "(the displacement grows at least as fast as the square root of time; steady flow "
      "gives 1, a converged displacement 0), else stable; stable earlier when, from "
      "t_settle/2 on, |u(t) - u(t/2)| < converged_change; failed as soon as delta = "
      "E|du|/(gamma H^2) since the geostatic state exceeds delta_fail (runaway)";
  const char* threshold_text =
      "feature-point displacement since the geostatic state, delta = E|du|/(gamma H^2): "
      "failed when delta > delta_fail; stable when, after t_settle, delta changed by less "
      "than settle_fraction * delta_fail over the last t_settle/2; at t_max still moving "
      "is failed";
  switch (c.kind) {
    case FosCriterion::arrest: info.criterion = {{"name", "arrest"}, {"text", arrest_text}}; break;
    case FosCriterion::onset: info.criterion = {{"name", "onset"}, {"text", onset_text}}; break;
    case FosCriterion::creep: info.criterion = {{"name", "creep"}, {"text", creep_text}}; break;
    case FosCriterion::threshold: info.criterion = {{"name", "threshold"}, {"text", threshold_text}}; break;
  }
  if (c.kind == FosCriterion::onset)
    info.criterion.update({{"onset_window_s", c.onset_window},
                           {"onset_window_periods", opt.onset_window_periods},
                           {"onset_peak_fraction", opt.onset_peak_fraction}});
  if (c.kind == FosCriterion::threshold)
    info.criterion["settle_fraction"] = opt.settle_fraction;
  else
    info.criterion.update({{"creep_exponent_fail", c.creep_exponent_fail}, {"converged_change", c.converged_change}});
  if (judged_by_events(c.kind)) info.criterion["arrest_from_s"] = c.arrest_from;
  info.criterion.update({{"delta_fail", c.delta_fail},
                         {"u_ref_m", c.u_ref},
                         {"t_settle_s", c.t_settle},
                         {"t_max_s", c.t_max},
                         {"damping_per_s", c.damping},
                         {"damping_fraction_of_critical", opt.damping_fraction},
                         {"local_damping", opt.local_damping},
                         {"viscosity_alpha", c.viscosity_alpha},
                         {"artificial_stress", c.artificial_stress >= 0.0 ? c.artificial_stress
                                                                          : scene.sph.artificial_stress},
                         {"artificial_stress_form", c.artificial_stress >= 0.0 ? "relative" : "gray"},
                         {"warm_start", opt.warm_start},
                         {"interpolated_search", opt.interpolate_search}});

  // A batch: SRF k runs on rank k mod (ranks), each rank's runs side by side in threads that
  // share its cores; the verdicts are then gathered on every rank, so every rank follows the
  // same search. A run's result does not depend on the threads it had, so the search and its
  // fos.json are the same for any number of ranks.
  // --resume: the runs already finished (fos_runs.json, read on rank 0 and handed to all),
  // replayed by SRF (bit for bit) instead of run again.
  std::vector<slope::srm::SrfRun> finished;
  const nlohmann::json settings = run_settings(scene, info);
  if (opt.resume) {
    std::vector<char> bytes;
    if (root && !runs_path.empty()) bytes = read_bytes(runs_path);
    if (mpi::size() > 1) mpi::broadcast(bytes);
    if (!bytes.empty()) {
      try {
        const nlohmann::json j = nlohmann::json::parse(bytes.begin(), bytes.end());
        if (j.at("schema") != kRunsSchema || j.at("scene") != scene.name)
          throw std::runtime_error("another schema or scene");
        if (j.at("settings") != settings)
          throw std::runtime_error("made with other settings (" + first_difference(j.at("settings"), settings) + ")");
        for (const auto& r : j.at("runs")) finished.push_back(slope::srm::decode_run(r));
      } catch (const std::exception& e) {
        finished.clear();
        if (root) std::fprintf(stderr, "slope-sph: warning: %s: %s; running every SRF\n", runs_path.c_str(), e.what());
      }
    }
    if (!quiet) std::printf("[fos] resume: %zu finished SRF runs\n", finished.size());
  }
  auto find_finished = [&](double srf) -> const slope::srm::SrfRun* {
    for (const auto& r : finished)
      if (std::memcmp(&r.srf, &srf, sizeof(double)) == 0) return &r;
    return nullptr;
  };

  // Warm start (docs/fos.md): new runs start from the end state of the largest SRF judged
  // stable so far, when it lies below theirs (every SRF the search tries after a stable one
  // lies above it), else from the geostatic state. The state is kept for the largest stable
  // SRF only, written to out_dir/fos_state_<srf bits>.bin for --resume; under MPI the rank that
  // ran it hands it to the others.
  const std::shared_ptr<const SphSolver::State> geostatic_ptr =
      std::make_shared<const SphSolver::State>(geostatic);
  Start start{-INFINITY, geostatic_ptr};
  const size_t f0 = geo.feature_index();
  const double ux0 = geo.particles().x[f0], uy0 = geo.particles().y[f0];
  auto state_path = [&](double srf) {
    uint64_t bits;
    std::memcpy(&bits, &srf, sizeof bits);
    char name[64];
    std::snprintf(name, sizeof name, "/fos_state_%016llx.bin", static_cast<unsigned long long>(bits));
    return opt.out_dir + name;
  };
  auto start_for = [&](double srf) -> Start {
    if (opt.warm_start && start.srf < srf) return start;
    return {-INFINITY, geostatic_ptr};
  };

  // --fields: the final state of each run as one snapshot (real particles and dummies), its
  // directory named in the run's record, and the geostatic state in runs/geostatic/, from which
  // the runs' own displacements are measured. Each rank writes the runs it ran.
  const bool write_fields = opt.write_fields && !opt.out_dir.empty();
  auto write_snapshot = [&](const std::string& name, const SphSolver::State& state) {
    const std::string dir = opt.out_dir + "/" + name;
    std::filesystem::create_directories(dir);
    FieldWriter writer(dir, true);
    writer.write(state.particles, state.time);
  };
  if (write_fields && root) write_snapshot("runs/geostatic", geostatic);
  auto write_run_fields = [&](slope::srm::SrfRun& run, const SphSolver::State& end) {
    const std::string name = "runs/srf_" + slope::srm::srf_tag(run.srf);
    write_snapshot(name, end);
    run.details["fields"] = name + "/fields.xdmf";
  };

  // Under MPI the lines of a rank's own runs carry its number.
  const std::string who = ranks > 1 ? "rank " + std::to_string(me) + ": " : "";
  auto run_batch = [&](const std::vector<double>& srfs) {
    std::vector<slope::srm::SrfRun> results(srfs.size());
    std::vector<SphSolver::State> end_states(srfs.size());
    std::vector<size_t> todo;
    for (size_t k = 0; k < srfs.size(); ++k) {
      if (const slope::srm::SrfRun* r = find_finished(srfs[k])) {
        results[k] = *r;
        if (!quiet) std::printf("[fos] SRF %.4f: finished before, replayed\n", srfs[k]);
      } else {
        todo.push_back(k);
      }
    }
    std::vector<size_t> mine;
    for (size_t i = me; i < todo.size(); i += ranks) mine.push_back(todo[i]);
    std::vector<std::thread> threads;
    SpareThreads spare;
    const int inner = ranks > 1 ? std::max(1, rank_threads / std::max<int>(1, mine.size()))
                                : std::max(1, workers / std::max<int>(1, todo.size()));
    // Each run reports its progress and its verdict as it goes (every rank its own runs): a
    // batch waits for its slowest run, which can take hours on a fine lattice.
    for (size_t k : mine)
      threads.emplace_back([&, k]() {
        omp_set_num_threads(inner);
        const bool keep = opt.warm_start || write_fields;
        char label[64] = "";
        if (!opt.quiet) std::snprintf(label, sizeof label, "%sSRF %.4f", who.c_str(), srfs[k]);
        results[k] = run_one_srf(scene, start_for(srfs[k]), ux0, uy0, srfs[k], c, keep ? &end_states[k] : nullptr,
                                 label, &spare);
        // The team it ended with (its own and those it took), recorded and handed on.
        const int team = omp_get_max_threads();
        results[k].details["threads_at_end"] = team;
        spare.give(team);
        if (!opt.quiet) print_verdict(who, results[k]);
      });
    for (auto& t : threads) t.join();
    // After the join, one at a time: HDF5 is not thread-safe, and an error reaches the caller.
    if (write_fields)
      for (size_t k : mine) write_run_fields(results[k], end_states[k]);
    if (ranks > 1) {
      nlohmann::json local = nlohmann::json::array();
      for (size_t k : mine) local.push_back({k, slope::srm::encode_run(results[k])});
      for (const std::string& part : mpi::all_gather(local.dump()))
        for (const auto& e : nlohmann::json::parse(part)) results[e[0].get<size_t>()] = slope::srm::decode_run(e[1]);
    }
    if (opt.warm_start) {
      // The largest stable SRF of the batch becomes the start of later runs if above the
      // current start: its state from the rank that ran it, from its file (a replayed run), or
      // run again from the start it had (the same start, so the same state bit for bit).
      size_t best = srfs.size();
      for (size_t k = 0; k < srfs.size(); ++k)
        if (!results[k].failed && srfs[k] > start.srf && (best == srfs.size() || srfs[k] > srfs[best])) best = k;
      if (best < srfs.size()) {
        const auto pos = std::find(todo.begin(), todo.end(), best);
        std::vector<char> bytes;
        int owner = 0;
        if (pos != todo.end()) {
          owner = static_cast<int>((pos - todo.begin()) % ranks);
          if (me == owner) bytes = pack_state(end_states[best]);
        } else if (root) {
          if (!opt.out_dir.empty()) bytes = read_bytes(state_path(srfs[best]));
          if (!bytes.empty()) {
            try {
              if (unpack_state(bytes).particles.size() != geostatic.particles.size()) bytes.clear();
            } catch (const std::runtime_error&) {
              bytes.clear();
            }
          }
          if (bytes.empty()) {
            if (!quiet) std::printf("[fos] SRF %.4f: state not kept, run again for the warm start\n", srfs[best]);
            SphSolver::State s;
            run_one_srf(scene, start_for(srfs[best]), ux0, uy0, srfs[best], c, &s);
            bytes = pack_state(s);
          }
        }
        if (ranks > 1) mpi::broadcast(bytes, owner);
        if (root && !opt.out_dir.empty()) write_bytes_atomically(state_path(srfs[best]), bytes);
        start = {srfs[best], pos != todo.end() && me == owner
                                 ? std::make_shared<const SphSolver::State>(std::move(end_states[best]))
                                 : std::make_shared<const SphSolver::State>(unpack_state(bytes))};
      }
    }
    std::fflush(stdout);
    return results;
  };
  auto write_runs = [&](const std::vector<slope::srm::SrfRun>& runs) {
    nlohmann::json j = {
        {"schema", kRunsSchema}, {"scene", scene.name}, {"settings", settings}, {"runs", nlohmann::json::array()}};
    for (const auto& r : runs) j["runs"].push_back(slope::srm::encode_run(r));
    slope::srm::write_json_atomically(runs_path, j);
  };
  auto write_partial = [&](const std::vector<slope::srm::SrfRun>& runs) {
    if (root && !opt.out_dir.empty()) {
      write_runs(runs);
      slope::srm::write_json_atomically(opt.out_dir + "/fos.json", slope::srm::partial_fos_json(scene, info, runs));
    }
  };
  const slope::srm::SearchResult s =
      slope::srm::search_factor_of_safety(scene.strength_reduction, workers, run_batch, write_partial,
                                          opt.interpolate_search);

  // Savings: early stopping (simulated time not run, wall estimated at each run's own rate)
  // and the geostatic state reused by every run after the first.
  double sim_saved = 0.0, wall_saved = 0.0, run_wall = 0.0;
  for (const auto& r : s.runs) {
    const double ts = r.details["simulated_time"].get<double>(), w = r.wall_time_s;
    run_wall += w;
    if (ts > 0 && ts < c.t_max) {  // t_max: the longest a run goes
      sim_saved += c.t_max - ts;
      wall_saved += w * (c.t_max - ts) / ts;
    }
  }
  info.details = {{"particles", geo.real_count()},
                  {"geostatic", {{"simulated_time", geo.time()}, {"wall_time_s", geo_wall}}},
                  {"parallel_runs", workers},
                  {"mpi_ranks", ranks},
                  {"savings",
                   {{"early_stop_simulated_time_s", sim_saved},
                    {"early_stop_wall_time_s_estimate", wall_saved},
                    {"geostatic_reuse_wall_time_s", geo_wall * std::max<double>(0, s.runs.size() - 1)},
                    {"srf_runs_wall_time_s", run_wall}}}};
  const nlohmann::json j = slope::srm::fos_json(scene, info, s, seconds_since(t0));
  if (root && !opt.out_dir.empty()) slope::srm::write_json_atomically(opt.out_dir + "/fos.json", j);
  return j;
}

}  // namespace sph
