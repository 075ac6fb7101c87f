#include "scene_run.h"

#include <omp.h>

#include "checkpoint.h"
#include "column_verification.h"
#include "deposit.h"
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

// A layered scene's materials, by name, with the regions each fills.
nlohmann::json materials_record(const slope::Scene& scene) {
  nlohmann::json out = nlohmann::json::array();
  for (size_t k = 0; k < scene.materials.size(); ++k) {
    const slope::Material& m = scene.materials[k];
    nlohmann::json regions = nlohmann::json::array();
    for (const slope::Region& r : scene.regions)
      if (r.material == static_cast<int>(k)) regions.push_back(r.name);
    out.push_back({{"name", m.name}, {"model", slope::to_string(m.model)}, {"density", m.density},
                   {"youngs_modulus", m.youngs_modulus}, {"poisson_ratio", m.poisson_ratio},
                   {"cohesion", m.cohesion}, {"friction_angle", m.friction_angle},
                   {"dilatancy_angle", m.dilatancy_angle}, {"regions", regions}});
  }
  return out;
}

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

// One `slope-sph run`: its steps in the order of the algorithm, each named for what it does.
// Owns the solver, the field writer, the failure tracker, the stability record and the
// checkpoint state of a run; run() is the whole of it.
class SceneRun {
public:
  SceneRun(const slope::Scene& scene, const RunOptions& opt)
      : scene_(scene), opt_(opt), cfg_(scene.sph), solver_(scene),
        checkpoint_path_(opt.out_dir.empty() ? std::string() : opt.out_dir + "/checkpoint.h5"),
        t_geo_(cfg_.geostatic_time), t_end_(cfg_.geostatic_time + cfg_.end_time) {}

  nlohmann::json run() {
    solver_.setup();
    if (opt_.resume) read_checkpoint_to_resume();
    open_field_writer();
    summary_["scene"] = scene_.name;
    summary_["scene_file"] = scene_.file;
    summary_["status"] = "completed";
    set_up_records();
    if (opt_.resume) restore_records();
    step_through_stages();
    write_summary();
    return summary_;
  }

private:
  using clock = std::chrono::steady_clock;

  void read_checkpoint_to_resume() {
    if (checkpoint_path_.empty()) throw ResumeError("--resume needs an output directory");
    try {
      resumed_ = read_checkpoint(checkpoint_path_);
    } catch (const std::runtime_error& e) {
      throw ResumeError(e.what());
    }
    // Real and dummy particles are the scene's at its dx; ghosts come and go with the motion
    // (the checkpoint's are restored with the state), so they are not compared.
    auto lasting = [](const Particles& p) {
      size_t n = 0;
      for (size_t i = 0; i < p.size(); ++i) n += p.kind[i] != Kind::ghost;
      return n;
    };
    const size_t n_resumed = lasting(resumed_.state.particles);
    if (resumed_.scene_name != scene_.name || resumed_.dx != cfg_.dx || n_resumed != lasting(solver_.particles()))
      throw ResumeError(checkpoint_path_ + ": written by another scene or resolution (scene '" + resumed_.scene_name +
                        "', dx " + std::to_string(resumed_.dx) + ", " + std::to_string(n_resumed) +
                        " real and dummy particles)");
    solver_.restore_state(resumed_.state);
  }

  void open_field_writer() {
    if (opt_.out_dir.empty() || !opt_.write_fields) return;
    if (opt_.resume) {
      std::string warning;
      writer_ = std::make_unique<FieldWriter>(opt_.out_dir, /*with_dummies=*/true, resumed_.snapshot_times,
                                              resumed_.snapshot_counts, resumed_.snapshot_dummy_counts,
                                              resumed_.field_names, &warning);
      if (!warning.empty()) std::fprintf(stderr, "slope-sph: warning: %s\n", warning.c_str());
    } else {
      writer_ = std::make_unique<FieldWriter>(opt_.out_dir, /*with_dummies=*/true);
    }
  }

  // The failure-path events of plastic scenes (checked every check_interval of simulated
  // time), and the energy balance and the walls' contacts (stability_record.h), sampled with
  // the same interval from the start of the run stage (the geostatic stage is damped on
  // purpose).
  void set_up_records() {
    if (solver_.plastic()) tracker_ = std::make_unique<FailureTracker>(scene_, cfg_.dx);
    next_check_ = t_geo_;
    double total_mass = 0.0;
    for (size_t i = 0; i < solver_.particles().size(); ++i)
      if (solver_.particles().kind[i] == Kind::real) total_mass += solver_.particles().mass[i];
    energy_scale_ = total_mass * std::hypot(scene_.gravity[0], scene_.gravity[1]) * scene_.height();
    stability_.next_energy_time = t_geo_;
  }

  void restore_records() {
    next_output_ = resumed_.next_output;
    next_check_ = resumed_.next_check;
    dt_min_ = resumed_.dt_min;
    dt_max_ = resumed_.dt_max;
    particle_steps_ = resumed_.particle_steps;
    wall_before_ = resumed_.wall_before_s;
    last_ = resumed_.state.last;
    stability_ = resumed_.stability;
    if (tracker_) tracker_->restore(resumed_.events, resumed_.peak_energy);
    summary_["resumed"] = {{"from_time", resumed_.state.time}, {"from_step", resumed_.state.steps},
                           {"wall_time_before_s", wall_before_}};
    if (!opt_.quiet)
      std::printf("[resume] from %s: t = %.6g s, step %ld\n", checkpoint_path_.c_str(), resumed_.state.time,
                  resumed_.state.steps);
  }

  void write_snapshot_if_due(bool force) {
    if (!writer_) return;
    if (force || solver_.time() >= next_output_ - 1e-12) {
      writer_->write(solver_.particles(), solver_.time());
      if (cfg_.output_interval > 0)
        while (next_output_ <= solver_.time() + 1e-12) next_output_ += cfg_.output_interval;
      else
        next_output_ = INFINITY;
    }
  }

  void save_checkpoint() {
    Checkpoint c;
    c.state = solver_.save_state();
    c.scene_name = scene_.name;
    c.dx = cfg_.dx;
    c.stage = solver_.time() < t_geo_ - 1e-12 ? 0 : 1;
    c.next_output = next_output_;
    c.next_check = next_check_;
    c.dt_min = dt_min_;
    c.dt_max = dt_max_;
    c.particle_steps = particle_steps_;
    c.wall_before_s = wall_before_ + std::chrono::duration<double>(clock::now() - wall_start_).count();
    c.stability = stability_;
    if (tracker_) {
      c.has_tracker = true;
      c.peak_energy = tracker_->peak_energy();
      c.events = tracker_->events();
    }
    if (writer_) {
      c.snapshot_times = writer_->times();
      c.snapshot_counts = writer_->counts();
      c.snapshot_dummy_counts = writer_->dummy_counts();
      c.field_names = writer_->field_names();
    }
    write_checkpoint(checkpoint_path_, c);
    last_checkpoint_ = clock::now();
  }

  // After every step: the step's statistics, the energy sample, a snapshot when due, the
  // failure events, and a checkpoint on a signal or every sph.checkpoint_interval s of wall
  // time (a signal then stops the run).
  void after_step(const StepDiagnostics& d) {
    last_ = d;
    particle_steps_ += static_cast<long>(solver_.real_count());
    dt_min_ = std::min(dt_min_, d.dt);
    dt_max_ = std::max(dt_max_, d.dt);
    stability_.add_step(d.contacts, d.contact_depth);
    if (solver_.time() >= stability_.next_energy_time - 1e-12) {
      const MechanicalEnergy e = mechanical_energy(solver_.particles(), scene_.gravity, solver_.moduli());
      stability_.add_energy(e, energy_scale_ + e.kinetic, solver_.time());  // the scale is fixed at the first sample
      stability_.next_energy_time = solver_.time() + kCheckInterval;
    }
    write_snapshot_if_due(false);
    if (tracker_ && solver_.time() >= next_check_) {
      const size_t before = tracker_->events().size();
      tracker_->check(solver_.particles(), solver_.time(), solver_.feature_index(), solver_.kinetic_energy());
      if (!opt_.quiet && tracker_->events().size() > before)
        for (const auto& [name, t] : tracker_->events())
          if (std::abs(t - solver_.time()) < 1e-12) std::printf("[event] t = %.3f s: %s\n", t, name.c_str());
      next_check_ += kCheckInterval;
    }
    if (checkpoint_path_.empty()) return;
    if (g_signal != 0 || (checkpoint_interval_ > 0 && std::chrono::duration<double>(clock::now() - last_checkpoint_)
                                                              .count() >= checkpoint_interval_))
      save_checkpoint();
    if (g_signal != 0) throw Interrupted{g_signal};
  }

  // The geostatic stage loads gravity at full strength with damping (geostatic_stage.h); the
  // run stage is undamped at the scene's strength reduction factor. A divergence or a signal
  // ends the run with its status in the summary.
  void step_through_stages() {
    checkpoint_interval_ = checkpoint_path_.empty() ? 0.0 : cfg_.checkpoint_interval;
    std::unique_ptr<SignalGuard> signals;
    if (!checkpoint_path_.empty()) signals = std::make_unique<SignalGuard>();
    last_checkpoint_ = clock::now();
    try {
      if (!opt_.resume) write_snapshot_if_due(true);
      const Stage geostatic = geostatic_stage(scene_, solver_);
      const Stage run{"run", t_end_, 0.0, scene_.strength_reduction.srf};
      for (const Stage& stage : {geostatic, run})
        run_stage(solver_, stage, opt_.quiet, [this](const StepDiagnostics& d) { after_step(d); });
      if (writer_ && (writer_->times().empty() || writer_->times().back() < solver_.time()))
        write_snapshot_if_due(true);
      if (checkpoint_interval_ > 0) save_checkpoint();
    } catch (const Diverged& e) {
      summary_["status"] = "diverged";
      summary_["message"] = e.what();
      std::fprintf(stderr, "slope-sph: %s\n", e.what());
    } catch (const Interrupted& e) {
      summary_["status"] = "interrupted";
      summary_["signal"] = e.signal;
      summary_["message"] = std::string("stopped by signal ") + std::to_string(e.signal) + " at t = " +
                            std::to_string(solver_.time()) + " s (step " + std::to_string(solver_.steps()) +
                            "); continue with --resume";
      std::fprintf(stderr, "slope-sph: %s; checkpoint %s\n", summary_["message"].get<std::string>().c_str(),
                   checkpoint_path_.c_str());
    }
    signals.reset();
    // The energy at the end too (a diverged run's last state included: a blow-up shows as a
    // drift, or as a non-finite one).
    if (solver_.time() >= t_geo_ - 1e-12)
      stability_.add_energy(mechanical_energy(solver_.particles(), scene_.gravity, solver_.moduli()), energy_scale_,
                          solver_.time());
  }

  // summary.json: counts, settings, timing, threads, the final state, the outputs, the
  // failure path, the stability record and, for the gravity column, its errors.
  void write_summary() {
    const double wall = wall_before_ + std::chrono::duration<double>(clock::now() - wall_start_).count();
    nlohmann::json& summary = summary_;
    summary["particles"] = {{"real", solver_.real_count()},
                            {"dummy", solver_.dummy_count()},
                            {"ghost", solver_.ghost_count()}};
    summary["settings"] = {{"dx", cfg_.dx},
                           {"h", solver_.smoothing_length()},
                           {"kernel", slope::to_string(cfg_.kernel)},
                           {"kernel_correction", slope::to_string(cfg_.kernel_correction)},
                           {"boundary_treatment", slope::to_string(cfg_.boundary)},
                           {"crack_faces", slope::to_string(cfg_.crack_faces)},
                           {"lattice_fits", lattice_cover(scene_, cfg_.dx).fits()},
                           {"plane", slope::to_string(scene_.plane)},
                           {"material", slope::to_string(scene_.material.model)},
                           {"srf", scene_.strength_reduction.srf},
                           {"geostatic_srf", 1.0},
                           {"plastic_factor", cfg_.plastic_factor},
                           {"geostatic_damping", geostatic_stage(scene_, solver_).damping},
                           {"sound_speed", solver_.sound_speed()}};
    if (scene_.layered()) summary["run"]["materials"] = materials_record(scene_);
    summary["steps"] = solver_.steps();
    summary["simulated_time"] = solver_.time();
    summary["dt"] = {{"min", std::isfinite(dt_min_) ? dt_min_ : 0.0}, {"max", dt_max_}};
    summary["wall_time_s"] = wall;
    summary["ns_per_particle_step"] = particle_steps_ > 0 ? 1e9 * wall / particle_steps_ : 0.0;
    // Steps of this process (a resumed run counts from the resume).
    summary["threads"] = {{"team", omp_get_max_threads()},
                          {"adaptive", solver_.governor().adaptive()},
                          {"steps_on_one_thread", solver_.governor().steps_on_one()},
                          {"steps_on_full_team", solver_.governor().steps_on_full()}};
    summary["final"] = {{"max_velocity", last_.vmax},
                        {"kinetic_energy", solver_.kinetic_energy()},
                        {"feature_point", feature_record(solver_)}};
    if (writer_)
      summary["outputs"] = {{"fields", "fields.h5"}, {"xdmf", "fields.xdmf"},
                            {"snapshots", writer_->snapshots()}, {"times", writer_->times()}};
    if (tracker_) summary["failure"] = tracker_->report(solver_.particles());
    summary["stability"] =
        stability_.report(cfg_.dx, wall_crossings(solver_.particles(), solver_.wall_contact(), 0.0));
    if (scene_.verification == slope::VerificationCase::gravity_column) {
      const ColumnErrors e = gravity_column_errors(solver_.particles(), scene_, cfg_.dx);
      summary["verification"] = {{"case", "gravity_column"},
                                 {"sigma_yy_rel_l2", e.sigma_yy_rel_l2},
                                 {"sigma_xx_rel_l2", e.sigma_xx_rel_l2},
                                 {"bottom_rows_max_rel_dev", e.bottom_rows_max_rel_dev},
                                 {"bottom_rows_cv", e.bottom_rows_cv},
                                 {"k0", e.k0},
                                 {"final_max_velocity", last_.vmax}};
    }
    if (scene_.verification == slope::VerificationCase::granular_collapse) {
      const DepositFrame frame = deposit_frame(scene_, cfg_.dx, 2.0 * solver_.smoothing_length());
      summary["deposit"] = deposit_report(measure_deposit(solver_.particles(), frame), frame, stability_.rest_since);
    }
    if (!opt_.out_dir.empty()) slope::srm::write_json_atomically(opt_.out_dir + "/summary.json", summary);
  }

  static constexpr double kCheckInterval = 0.01;  // s of simulated time between failure checks

  const slope::Scene& scene_;
  const RunOptions& opt_;
  const slope::SphSettings& cfg_;
  const clock::time_point wall_start_ = clock::now();
  SphSolver solver_;
  const std::string checkpoint_path_;
  const double t_geo_, t_end_;
  Checkpoint resumed_;
  std::unique_ptr<FieldWriter> writer_;
  std::unique_ptr<FailureTracker> tracker_;
  StabilityRecord stability_;
  StepDiagnostics last_;
  nlohmann::json summary_;
  double next_output_ = 0.0, next_check_ = 0.0;
  double dt_min_ = INFINITY, dt_max_ = 0.0;
  long particle_steps_ = 0;
  double wall_before_ = 0.0, energy_scale_ = 0.0, checkpoint_interval_ = 0.0;
  clock::time_point last_checkpoint_ = clock::now();
};

}  // namespace

nlohmann::json run_scene(const slope::Scene& scene, const RunOptions& opt) { return SceneRun(scene, opt).run(); }

}  // namespace sph
