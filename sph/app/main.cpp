// slope-sph: command-line front end of the SPH solver.
//   slope-sph run SCENE --out DIR [--set key=value ...] [--threads N] [--quiet] [--resume]
//   slope-sph fos SCENE --out DIR [--set key=value ...] [--parallel N] [--quiet] [--resume] [--warm-start | --cold-start]
//                 [--criterion onset|arrest|creep|threshold] [--onset-window P] [--onset-peak-fraction F] [--onset-decay-ratio R] [--rest-change C] [--rest-from-periods P] [--creep-exponent N] [--damping F] [--local-damping A] [--viscosity A] [--artificial-stress E] [--equal-spacing] [--delta-fail X] [--settle-periods Y]
//                 [--kinematics small_strain|large_strain] [--geostatic-srf S] [--fields]
// Exit codes: 0 done, 2 bad input (one line FILE: KEY: message; also a command-line usage error
// or an output directory that cannot be created; nothing written), 3 the strength-reduction
// plan could not bracket the factor of safety, 4 the run diverged, 5 an output file could not
// be written (one line: the file and the reason; what was written before stays whole), 1 an
// internal error,
// 130 / 143 `run` stopped by SIGINT / SIGTERM after writing its checkpoint (continue with --resume);
// --resume with no usable checkpoint exits 2.
// The contract is shared with slope-fem and slope-lem: docs/input_validation.md.
#include "atomic_file.h"
#include "field_writer.h"
#include "fos_analysis.h"
#include "mpi_context.h"
#include "omp_environment.h"
#include "particle_generator.h"
#include "scene.h"
#include "scene_rules.h"
#include "scene_run.h"
#include "sph_solver.h"

#include <CLI/CLI.hpp>
#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace {

// `text` on one line (newlines become spaces).
std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

int run_main(int argc, char** argv);

}  // namespace

int main(int argc, char** argv) {
  sph::limit_omp_spin(argv);     // before any OpenMP or MPI call (omp_environment.h)
  sph::keep_hdf5_from_closing_files_at_exit();  // before any HDF5 call (field_writer.h)
  sph::mpi::init(&argc, &argv);  // only when started by an MPI launcher (mpi_context.h)
  try {
    const int rc = run_main(argc, argv);
    sph::mpi::finalize();
    return rc;
  } catch (const sph::Diverged& e) {
    std::fprintf(stderr, "slope-sph: %s\n", one_line(e.what()).c_str());
    return 4;
  } catch (const slope::OutputError& e) {
    std::fprintf(stderr, "slope-sph: cannot write %s\n", one_line(e.what()).c_str());
    return slope::kExitOutputError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slope-sph: internal error: %s\n", one_line(e.what()).c_str());
    return 1;
  }
}

namespace {

int run_main(int argc, char** argv) {
  CLI::App app{"slope-sph: SPH simulation of rock-slope collapse (Drucker-Prager, plastic factor)"};
  app.require_subcommand(1);

  std::string scene_path, out_dir;
  std::vector<std::string> overrides;
  int threads = 0;
  bool quiet = false, no_fields = false, resume = false;

  CLI::App* run = app.add_subcommand("run", "run a scene and write its fields and summary");
  run->add_option("scene", scene_path, "scene file (TOML)")->required();
  run->add_option("--out", out_dir, "output directory (created)")->required();
  run->add_option("--set", overrides, "override a scene key, e.g. --set sph.dx=0.08");
  run->add_option("--threads", threads, "OpenMP threads (default: all cores)");
  run->add_flag("--quiet", quiet, "no progress lines");
  run->add_flag("--no-fields", no_fields, "do not write fields.h5");
  run->add_flag("--resume", resume, "continue from DIR/checkpoint.h5");

  int parallel = 0;
  CLI::App* fos = app.add_subcommand("fos", "factor of safety by strength reduction (fos.json)");
  fos->add_option("scene", scene_path, "scene file (TOML)")->required();
  fos->add_option("--out", out_dir, "output directory (created)")->required();
  fos->add_option("--set", overrides, "override a scene key, e.g. --set sph.dx=0.08");
  fos->add_option("--parallel", parallel, "SRF runs at a time (default: the number of cores; a warm-started search one at a time)");
  // The stability criterion and its parameters (docs/fos.md), for sensitivity studies. A value
  // not given is the chosen criterion's own default (fos_analysis.h).
  double delta_fail = sph::FosOptions{}.delta_fail, settle_periods = 0.0;
  fos->add_option("--delta-fail", delta_fail, "failure threshold on E|du|/(gamma H^2) (default 5)")
      ->check(CLI::Range(1e-3, 1e6));
  fos->add_option("--settle-periods", settle_periods,
                  "t_settle in fundamental periods (default: onset, arrest 160, a cap; creep, threshold 10)")
      ->check(CLI::Range(1e-2, 1e4));
  std::string criterion = "onset";
  fos->add_option("--criterion", criterion,
                  "how a run is judged: onset (default), arrest, creep or threshold (docs/fos.md)")
      ->check(CLI::IsMember({"creep", "threshold", "arrest", "onset"}));
  double onset_window = sph::FosOptions{}.onset_window_periods;
  fos->add_option("--onset-window", onset_window,
                  "onset criterion: window of the mean speeds, in fundamental periods (default 1)")
      ->check(CLI::Range(0.1, 100.0));
  double onset_peak_fraction = sph::FosOptions{}.onset_peak_fraction;
  fos->add_option("--onset-peak-fraction", onset_peak_fraction,
                  "onset criterion: a speed rise counts from this fraction of the run's peak speed on (default 0.25)")
      ->check(CLI::Range(0.0, 1.0));
  double onset_decay_ratio = sph::FosOptions{}.onset_decay_ratio;
  fos->add_option("--onset-decay-ratio", onset_decay_ratio,
                  "onset criterion: stable once the mean speed is at most this times that at half the run's time "
                  "(from 10 periods on; default 0.5: a speed that falls faster than 1/t; 0: off)")
      ->check(CLI::Range(0.0, 1.0));
  double rest_change = sph::FosOptions{}.converged_change;
  fos->add_option("--rest-change", rest_change,
                  "creep, arrest, onset: at rest (stable) once |u(t) - u(t/2)| is below this, u normalised by "
                  "gamma H^2 / E (default 0.001)")
      ->check(CLI::Range(1e-8, 1.0));
  double rest_from = sph::FosOptions{}.arrest_from_periods;
  fos->add_option("--rest-from-periods", rest_from,
                  "arrest, onset: the rest and acceleration tests from this many fundamental periods on (default 2)")
      ->check(CLI::Range(0.0, 1000.0));
  double creep_exponent = sph::FosOptions{}.creep_exponent_fail;
  fos->add_option("--creep-exponent", creep_exponent, "creep criterion: failed when log2(u(t)/u(t/2)) >= this (default 0.5)")
      ->check(CLI::Range(0.01, 1.0));
  double damping = 0.0;
  fos->add_option("--damping", damping,
                  "viscous damping of the SRF runs, fraction of critical (default: onset, arrest 0; creep, threshold 0.25)")
      ->check(CLI::Range(0.0, 10.0));
  double local_damping = 0.0;
  fos->add_option("--local-damping", local_damping,
                  "Cundall's local damping alpha of the SRF runs, in [0, 0.99] (default: onset, arrest 0.8; creep, "
                  "threshold 0: off)")
      ->check(CLI::Range(0.0, 0.99));
  double viscosity = 0.0;
  fos->add_option("--viscosity", viscosity,
                  "Monaghan's linear artificial viscosity alpha of the SRF runs, in [0, 2] (default: onset, arrest "
                  "1.0; creep, threshold the scene's sph.viscosity_alpha)")
      ->check(CLI::Range(0.0, 2.0));  // the time step does not count the viscosity: 4 diverges
  double artificial_stress = 0.0;
  fos->add_option("--artificial-stress", artificial_stress,
                  "artificial stress epsilon of the SRF runs in the relative form (zero on the reference lattice), "
                  "in [0, 1], 0: off (default: onset, arrest 0.3; creep, threshold the scene's sph.artificial_stress, "
                  "Gray's form)")
      ->check(CLI::Range(0.0, 1.0));
  bool bisect_only = false;
  fos->add_flag("--equal-spacing", bisect_only,
                "bisect with equally spaced points (default: placed by the runs' creep exponents)");
  bool warm_start = false, cold_start = false;
  CLI::Option* warm_flag =
      fos->add_flag("--warm-start", warm_start,
                    "start each SRF run from the end state of the largest stable SRF run so far (default: so for an "
                    "associated material, psi = phi; docs/fos.md)");
  fos->add_flag("--cold-start", cold_start,
                "start each SRF run from the geostatic state (default: so for a non-associated material)")
      ->excludes(warm_flag);
  double geostatic_srf = sph::FosOptions{}.geostatic_srf;
  fos->add_option("--geostatic-srf", geostatic_srf,
                  "strength reduction factor of the geostatic stage, in [0.05, 1] (default: min(1, "
                  "strength_reduction.min); docs/fos.md)")
      ->check(CLI::Range(0.05, 1.0));
  std::string kinematics = "small_strain";
  fos->add_option("--kinematics", kinematics,
                  "the SRF runs' kinematics: small_strain (default: the configuration of the start state) or "
                  "large_strain (the particles move, the paper's; docs/fos.md)")
      ->check(CLI::IsMember({"large_strain", "small_strain"}));
  bool fields = false;
  fos->add_flag("--fields", fields,
                "write the final particle fields of every SRF run to DIR/runs/srf_<SRF>/ (fields.h5, fields.xdmf)");
  fos->add_flag("--quiet", quiet, "no progress lines");
  fos->add_flag("--resume", resume, "reuse the finished SRF runs of DIR/fos_runs.json");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::fprintf(stderr, "slope-sph: <usage>: %s (see slope-sph --help)\n", one_line(e.what()).c_str());
    return 2;
  }
  if (threads > 0) omp_set_num_threads(threads);

  slope::Scene scene;
  try {
    scene = slope::read_scene(scene_path, overrides);
    if (fos->parsed()) slope::check_strength_reduction_scene(scene, slope::Solver::sph);
    slope::prepare_output_directory(out_dir);
  } catch (const slope::SceneError& e) {
    std::fprintf(stderr, "%s\n", one_line(e.what()).c_str());
    return 2;
  }
  if (const sph::LatticeCover c = sph::lattice_cover(scene, scene.sph.dx); !c.fits() && sph::mpi::rank() == 0)
    std::fprintf(stderr,
                 "slope-sph: note: %s: sph.dx = %g m does not divide the domain's %g m x %g m box: the particles "
                 "cover %.4g m x %.4g m\n",
                 scene.file.c_str(), scene.sph.dx, c.length_x, c.length_y, c.cover_x, c.cover_y);
  if (fos->parsed()) {
    sph::FosOptions fo;
    fo.out_dir = out_dir;
    fo.parallel_runs = parallel;
    fo.delta_fail = delta_fail;
    fo.start = warm_start ? sph::SrfStartRule::warm
               : cold_start ? sph::SrfStartRule::geostatic
                            : sph::SrfStartRule::by_flow_rule;
    fo.write_fields = fields;
    fo.geostatic_srf = geostatic_srf;
    fo.small_strain = kinematics == "small_strain";
    if (criterion == "onset") sph::use_onset_criterion(fo);
    else if (criterion == "arrest") sph::use_arrest_criterion(fo);
    else sph::use_creep_criterion(fo, criterion == "threshold" ? sph::FosCriterion::threshold : sph::FosCriterion::creep);
    if (fos->count("--damping") > 0) fo.damping_fraction = damping;
    if (fos->count("--local-damping") > 0) fo.local_damping = local_damping;
    if (fos->count("--viscosity") > 0) fo.viscosity_alpha = viscosity;
    if (fos->count("--artificial-stress") > 0) fo.artificial_stress = artificial_stress;
    if (fos->count("--settle-periods") > 0) fo.settle_periods = settle_periods;
    fo.interpolate_search = !bisect_only;
    fo.creep_exponent_fail = creep_exponent;
    fo.onset_window_periods = onset_window;
    fo.onset_peak_fraction = onset_peak_fraction;
    fo.onset_decay_ratio = onset_decay_ratio;
    fo.converged_change = rest_change;
    fo.arrest_from_periods = rest_from;
    fo.quiet = quiet;
    fo.resume = resume;
    const nlohmann::json j = sph::run_factor_of_safety(scene, fo);
    if (sph::mpi::rank() != 0) return j["bracketed"].get<bool>() ? 0 : 3;  // rank 0 reports
    if (!j["bracketed"].get<bool>()) {
      std::fprintf(stderr, "slope-sph: %s: cannot bracket the factor of safety: %s (%zu SRF runs; see %s/fos.json)\n",
                   scene.file.c_str(), j["message"].get<std::string>().c_str(), j["srf_runs"].get<size_t>(),
                   out_dir.c_str());
      return 3;
    }
    std::printf("slope-sph: %s FOS = %.3f, bracket [%.3f, %.3f], %zu SRF runs, %.1f s wall; %s/fos.json\n",
                scene.name.c_str(), j["fos"].get<double>(), j["bracket"][0].get<double>(),
                j["bracket"][1].get<double>(), j["srf_runs"].get<size_t>(), j["wall_time_s"].get<double>(),
                out_dir.c_str());
    return 0;
  }
  sph::RunOptions opt;
  opt.out_dir = out_dir;
  opt.write_fields = !no_fields;
  opt.quiet = quiet;
  opt.resume = resume;
  nlohmann::json summary;
  try {
    summary = sph::run_scene(scene, opt);
  } catch (const sph::ResumeError& e) {
    std::fprintf(stderr, "slope-sph: --resume: %s\n", one_line(e.what()).c_str());
    return 2;
  }
  if (summary["status"] == "interrupted") return 128 + summary["signal"].get<int>();
  std::printf("slope-sph: %s %s in %.1f s (%ld steps, %zu real particles); results in %s/\n",
              scene.name.c_str(), summary["status"].get<std::string>().c_str(),
              summary["wall_time_s"].get<double>(), summary["steps"].get<long>(),
              summary["particles"]["real"].get<size_t>(), out_dir.c_str());
  if (summary.contains("verification")) {
    for (const auto& [k, v] : summary["verification"].items())
      if (v.is_number()) std::printf("  %-26s %.6g\n", k.c_str(), v.get<double>());
  }
  return summary["status"] == "completed" ? 0 : 4;
}

}  // namespace
