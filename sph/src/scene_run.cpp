#include "scene_run.h"

#include "column_verification.h"
#include "failure_path.h"
#include "field_writer.h"
#include "fos_result.h"
#include "geostatic_stage.h"
#include "sph_solver.h"

#include <algorithm>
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

}  // namespace

nlohmann::json run_scene(const slope::Scene& scene, const RunOptions& opt) {
  using clock = std::chrono::steady_clock;
  const auto wall_start = clock::now();
  SphSolver solver(scene);
  solver.setup();

  std::unique_ptr<FieldWriter> writer;
  if (!opt.out_dir.empty() && opt.write_fields)
    writer = std::make_unique<FieldWriter>(opt.out_dir, /*with_dummies=*/true);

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
  try {
    snapshot_if_due(true);
    // The geostatic stage loads gravity at full strength with damping (geostatic_stage.h); the
    // run stage is undamped at the scene's strength reduction factor.
    const Stage geostatic = geostatic_stage(scene, solver);
    const Stage run{"run", t_end, 0.0, scene.strength_reduction.srf};
    auto after_step = [&](const StepDiagnostics& d) {
      last = d;
      particle_steps += static_cast<long>(solver.real_count());
      dt_min = std::min(dt_min, d.dt);
      dt_max = std::max(dt_max, d.dt);
      snapshot_if_due(false);
      if (tracker && solver.time() >= next_check) {
        const size_t before = tracker->events().size();
        tracker->check(solver.particles(), solver.time(), solver.feature_index(), solver.kinetic_energy());
        if (!opt.quiet && tracker->events().size() > before)
          for (const auto& [name, t] : tracker->events())
            if (std::abs(t - solver.time()) < 1e-12) std::printf("[event] t = %.3f s: %s\n", t, name.c_str());
        next_check += check_interval;
      }
    };
    for (const Stage& stage : {geostatic, run}) run_stage(solver, stage, opt.quiet, after_step);
    if (writer && (writer->times().empty() || writer->times().back() < solver.time()))
      snapshot_if_due(true);
  } catch (const Diverged& e) {
    summary["status"] = "diverged";
    summary["message"] = e.what();
    std::fprintf(stderr, "slope-sph: %s\n", e.what());
  }

  const double wall = std::chrono::duration<double>(clock::now() - wall_start).count();
  summary["particles"] = {{"real", solver.real_count()},
                          {"dummy", solver.dummy_count()},
                          {"ghost", solver.ghost_count()}};
  summary["settings"] = {{"dx", cfg.dx},
                         {"h", solver.smoothing_length()},
                         {"kernel", slope::to_string(cfg.kernel)},
                         {"kernel_correction", slope::to_string(cfg.kernel_correction)},
                         {"boundary_treatment", slope::to_string(cfg.boundary)},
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
  summary["final"] = {{"max_velocity", last.vmax},
                      {"kinetic_energy", solver.kinetic_energy()},
                      {"feature_point", feature_record(solver)}};
  if (writer)
    summary["outputs"] = {{"fields", "fields.h5"}, {"xdmf", "fields.xdmf"},
                          {"snapshots", writer->snapshots()}, {"times", writer->times()}};
  if (tracker) summary["failure"] = tracker->report(solver.particles());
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
