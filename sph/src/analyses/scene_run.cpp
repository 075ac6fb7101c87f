#include "scene_run.h"

#include <omp.h>

#include "checkpoint.h"
#include "column_verification.h"
#include "failure_path.h"
#include "field_writer.h"
#include "fos_result.h"
#include "geostatic_stage.h"
#include "particle_generator.h"
#include "sph_solver.h"
#include "stability_record.h"

#include <algorithm>
#include <csignal>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

namespace sph {

namespace {

nlohmann::json feature_record(const SphSolver& s) {
  const Particles& p = s.particles();
  const size_t i = s.feature_index();
  return {{"id", p.id[i]},          {"x0", p.x0[i]}, {"y0", p.y0[i]},
          {"ux", p.x[i] - p.x0[i]}, {"uy", p.y[i] - p.y0[i]},
          {"speed", std::hypot(p.vx[i], p.vy[i])}};
}

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int sig) {
  if (g_signal != 0) {  // the second signal: stop at once
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_signal = sig;
}

// SIGINT and SIGTERM set g_signal while an instance lives; the previous handlers come back after.
class SignalGuard {
public:
  SignalGuard() {
    g_signal = 0;
    struct sigaction a {};
    a.sa_handler = on_signal;
    sigemptyset(&a.sa_mask);
    sigaction(SIGINT, &a, &old_int_);
    sigaction(SIGTERM, &a, &old_term_);
  }
  ~SignalGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

private:
  struct sigaction old_int_ {}, old_term_ {};
};

struct Interrupted {
  int signal;
};

}  // namespace

nlohmann::json run_scene(const slope::Scene& scene, const RunOptions& opt) {
  using clock = std::chrono::steady_clock;
  const auto wall_start = clock::now();
  SphSolver solver(scene);
  solver.setup();

  const std::string checkpoint_path = opt.out_dir.empty() ? std::string() : opt.out_dir + "/checkpoint.h5";
  Checkpoint resumed;
  if (opt.resume) {
    if (checkpoint_path.empty()) throw ResumeError("--resume needs an output directory");
    try {
      resumed = read_checkpoint(checkpoint_path);
    } catch (const std::runtime_error& e) {
      throw ResumeError(e.what());
    }
    if (resumed.scene_name != scene.name || resumed.dx != scene.sph.dx ||
        resumed.state.particles.size() != solver.particles().size())
      throw ResumeError(checkpoint_path + ": written by another scene or resolution (scene '" + resumed.scene_name +
                        "', dx " + std::to_string(resumed.dx) + ", " + std::to_string(resumed.state.particles.size()) +
                        " particles)");
    solver.restore_state(resumed.state);
  }

  std::unique_ptr<FieldWriter> writer;
  if (!opt.out_dir.empty() && opt.write_fields) {
    if (opt.resume) {
      std::string warning;
      writer = std::make_unique<FieldWriter>(opt.out_dir, /*with_dummies=*/true, resumed.snapshot_times,
                                             resumed.snapshot_counts, resumed.snapshot_dummy_counts,
                                             resumed.field_names, &warning);
      if (!warning.empty()) std::fprintf(stderr, "slope-sph: warning: %s\n", warning.c_str());
    } else {
      writer = std::make_unique<FieldWriter>(opt.out_dir, /*with_dummies=*/true);
    }
  }

  const slope::SphSettings& cfg = scene.sph;
  const double t_geo = cfg.geostatic_time, t_end = cfg.geostatic_time + cfg.end_time;
  double next_output = 0.0;
  double dt_min = INFINITY, dt_max = 0.0;
  long particle_steps = 0;
  nlohmann::json summary;
  summary["scene"] = scene.name;
  summary["scene_file"] = scene.file;
  summary["status"] = "completed";

  auto snapshot_if_due = [&](bool force) {
    if (!writer) return;
    if (force || solver.time() >= next_output - 1e-12) {
      writer->write(solver.particles(), solver.time());
      if (cfg.output_interval > 0)
        while (next_output <= solver.time() + 1e-12) next_output += cfg.output_interval;
      else
        next_output = INFINITY;
    }
  };

  // Failure-path events of plastic scenes, checked every 0.01 s of simulated time.
  std::unique_ptr<FailureTracker> tracker;
  if (solver.plastic()) tracker = std::make_unique<FailureTracker>(scene, cfg.dx);
  const double check_interval = 0.01;
  double next_check = t_geo;

  StepDiagnostics last;
  double wall_before = 0.0;
  // The energy balance and the walls' contacts (stability_record.h), sampled with the failure
  // checks' interval from the start of the run stage (the geostatic stage is damped on purpose).
  StabilityRecord stability;
  const ElasticModuli moduli = ElasticModuli::from(scene.material.youngs_modulus,
                                                   scene.material.poisson_ratio, scene.plane);
  double total_mass = 0.0;
  for (size_t i = 0; i < solver.particles().size(); ++i)
    if (solver.particles().kind[i] == Kind::real) total_mass += solver.particles().mass[i];
  const double energy_scale = total_mass * std::hypot(scene.gravity[0], scene.gravity[1]) * scene.height();
  stability.next_energy_time = t_geo;
  if (opt.resume) {
    next_output = resumed.next_output;
    next_check = resumed.next_check;
    dt_min = resumed.dt_min;
    dt_max = resumed.dt_max;
    particle_steps = resumed.particle_steps;
    wall_before = resumed.wall_before_s;
    last = resumed.state.last;
    stability = resumed.stability;
    if (tracker) tracker->restore(resumed.events, resumed.peak_energy);
    summary["resumed"] = {{"from_time", resumed.state.time}, {"from_step", resumed.state.steps},
                          {"wall_time_before_s", wall_before}};
    if (!opt.quiet)
      std::printf("[resume] from %s: t = %.6g s, step %ld\n", checkpoint_path.c_str(), resumed.state.time,
                  resumed.state.steps);
  }

  // Checkpoints: every sph.checkpoint_interval s of wall time, on SIGINT/SIGTERM, at the end.
  const double checkpoint_interval = checkpoint_path.empty() ? 0.0 : cfg.checkpoint_interval;
  std::unique_ptr<SignalGuard> signals;
  if (!checkpoint_path.empty()) signals = std::make_unique<SignalGuard>();
  auto last_checkpoint = clock::now();
  auto save_checkpoint = [&]() {
    Checkpoint c;
    c.state = solver.save_state();
    c.scene_name = scene.name;
    c.dx = cfg.dx;
    c.stage = solver.time() < t_geo - 1e-12 ? 0 : 1;
    c.next_output = next_output;
    c.next_check = next_check;
    c.dt_min = dt_min;
    c.dt_max = dt_max;
    c.particle_steps = particle_steps;
    c.wall_before_s = wall_before + std::chrono::duration<double>(clock::now() - wall_start).count();
    c.stability = stability;
    if (tracker) {
      c.has_tracker = true;
      c.peak_energy = tracker->peak_energy();
      c.events = tracker->events();
    }
    if (writer) {
      c.snapshot_times = writer->times();
      c.snapshot_counts = writer->counts();
      c.snapshot_dummy_counts = writer->dummy_counts();
      c.field_names = writer->field_names();
    }
    write_checkpoint(checkpoint_path, c);
    last_checkpoint = clock::now();
  };

  try {
    if (!opt.resume) snapshot_if_due(true);
    // The geostatic stage loads gravity at full strength with damping (geostatic_stage.h); the
    // run stage is undamped at the scene's strength reduction factor.
    const Stage geostatic = geostatic_stage(scene, solver);
    const Stage run{"run", t_end, 0.0, scene.strength_reduction.srf};
    auto after_step = [&](const StepDiagnostics& d) {
      last = d;
      particle_steps += static_cast<long>(solver.real_count());
      dt_min = std::min(dt_min, d.dt);
      dt_max = std::max(dt_max, d.dt);
      stability.add_step(d.contacts, d.contact_depth);
      if (solver.time() >= stability.next_energy_time - 1e-12) {
        const MechanicalEnergy e = mechanical_energy(solver.particles(), scene.gravity, moduli);
        stability.add_energy(e, energy_scale + e.kinetic);  // the scale is fixed at the first sample
        stability.next_energy_time = solver.time() + check_interval;
      }
      snapshot_if_due(false);
      if (tracker && solver.time() >= next_check) {
        const size_t before = tracker->events().size();
        tracker->check(solver.particles(), solver.time(), solver.feature_index(), solver.kinetic_energy());
        if (!opt.quiet && tracker->events().size() > before)
          for (const auto& [name, t] : tracker->events())
            if (std::abs(t - solver.time()) < 1e-12) std::printf("[event] t = %.3f s: %s\n", t, name.c_str());
        next_check += check_interval;
      }
      if (checkpoint_path.empty()) return;
      if (g_signal != 0 ||
          (checkpoint_interval > 0 &&
           std::chrono::duration<double>(clock::now() - last_checkpoint).count() >= checkpoint_interval))
        save_checkpoint();
      if (g_signal != 0) throw Interrupted{g_signal};
    };
    for (const Stage& stage : {geostatic, run}) run_stage(solver, stage, opt.quiet, after_step);
    if (writer && (writer->times().empty() || writer->times().back() < solver.time()))
      snapshot_if_due(true);
    if (checkpoint_interval > 0) save_checkpoint();
  } catch (const Diverged& e) {
    summary["status"] = "diverged";
    summary["message"] = e.what();
    std::fprintf(stderr, "slope-sph: %s\n", e.what());
  } catch (const Interrupted& e) {
    summary["status"] = "interrupted";
    summary["signal"] = e.signal;
    summary["message"] = std::string("stopped by signal ") + std::to_string(e.signal) + " at t = " +
                         std::to_string(solver.time()) + " s (step " + std::to_string(solver.steps()) +
                         "); continue with --resume";
    std::fprintf(stderr, "slope-sph: %s; checkpoint %s\n", summary["message"].get<std::string>().c_str(),
                 checkpoint_path.c_str());
  }
  signals.reset();
  // The energy at the end too (a diverged run's last state included: a blow-up shows as a
  // drift, or as a non-finite one).
  if (solver.time() >= t_geo - 1e-12)
    stability.add_energy(mechanical_energy(solver.particles(), scene.gravity, moduli), energy_scale);

  const double wall = wall_before + std::chrono::duration<double>(clock::now() - wall_start).count();
  summary["particles"] = {{"real", solver.real_count()},
                          {"dummy", solver.dummy_count()},
                          {"ghost", solver.ghost_count()}};
  summary["settings"] = {{"dx", cfg.dx},
                         {"h", solver.smoothing_length()},
                         {"kernel", slope::to_string(cfg.kernel)},
                         {"kernel_correction", slope::to_string(cfg.kernel_correction)},
                         {"boundary_treatment", slope::to_string(cfg.boundary)},
                         {"crack_faces", slope::to_string(cfg.crack_faces)},
                         {"lattice_fits", lattice_cover(scene, cfg.dx).fits()},
                         {"plane", slope::to_string(scene.plane)},
                         {"material", slope::to_string(scene.material.model)},
                         {"srf", scene.strength_reduction.srf},
                         {"geostatic_srf", 1.0},
                         {"plastic_factor", cfg.plastic_factor},
                         {"geostatic_damping", geostatic_stage(scene, solver).damping},
                         {"sound_speed", solver.sound_speed()}};
  summary["steps"] = solver.steps();
  summary["simulated_time"] = solver.time();
  summary["dt"] = {{"min", std::isfinite(dt_min) ? dt_min : 0.0}, {"max", dt_max}};
  summary["wall_time_s"] = wall;
  summary["ns_per_particle_step"] = particle_steps > 0 ? 1e9 * wall / particle_steps : 0.0;
  // Steps of this process (a resumed run counts from the resume).
  summary["threads"] = {{"team", omp_get_max_threads()},
                        {"adaptive", solver.governor().adaptive()},
                        {"steps_on_one_thread", solver.governor().steps_on_one()},
                        {"steps_on_full_team", solver.governor().steps_on_full()}};
  summary["final"] = {{"max_velocity", last.vmax},
                      {"kinetic_energy", solver.kinetic_energy()},
                      {"feature_point", feature_record(solver)}};
  if (writer)
    summary["outputs"] = {{"fields", "fields.h5"}, {"xdmf", "fields.xdmf"},
                          {"snapshots", writer->snapshots()}, {"times", writer->times()}};
  if (tracker) summary["failure"] = tracker->report(solver.particles());
  summary["stability"] = stability.report(cfg.dx, wall_crossings(solver.particles(), solver.wall_contact(), 0.0));
  if (scene.verification == slope::VerificationCase::gravity_column) {
    const ColumnErrors e = gravity_column_errors(solver.particles(), scene, cfg.dx);
    summary["verification"] = {{"case", "gravity_column"},
                               {"sigma_yy_rel_l2", e.sigma_yy_rel_l2},
                               {"sigma_xx_rel_l2", e.sigma_xx_rel_l2},
                               {"bottom_rows_max_rel_dev", e.bottom_rows_max_rel_dev},
                               {"bottom_rows_cv", e.bottom_rows_cv},
                               {"k0", e.k0},
                               {"final_max_velocity", last.vmax}};
  }
  if (!opt.out_dir.empty()) slope::srm::write_json_atomically(opt.out_dir + "/summary.json", summary);
  return summary;
}

}  // namespace sph
