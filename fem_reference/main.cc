// slope-fem: command line of the deal.II elastoplastic FEM strength-reduction reference.
//
//   slope-fem fos SCENE --out DIR [--set key=value ...]   factor of safety by strength reduction
//   slope-fem run SCENE --out DIR [--set key=value ...]   one solve at strength_reduction.srf
//
// This file owns the command line, the exit codes (0 ok, 1 internal error or a run that did not
// converge, 2 bad input: a bad scene, a command-line usage error or an output directory that
// cannot be created, one line FILE: KEY: message and nothing written (docs/input_validation.md);
// 3 plan cannot bracket, 5 a result file that cannot be written: one line with the file and the
// reason, what was written before stays whole) and the result files (fos.json, summary.json,
// failure_surface.csv), and the cycles of adaptive refinement (fem.refinement = "adaptive": a
// search, or one solve, per mesh, each mesh refined from the last stable solve of the one
// before; refinement_cycles.h plans each cycle's search);
// it does not include deal.II.
#include "atomic_file.h"
#include "fem_solver.h"
#include "mesh.h"
#include "fos_result.h"
#include "refinement_cycles.h"
#include "scene_rules.h"
#include "srf_lookahead.h"
#include "srf_search.h"
#include "strength.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;
using nlohmann::json;
using namespace slope;
namespace srm = slope::srm;
using srm::srf_tag;

namespace {

// Checks what the FEM reference needs beyond the scene module's validation; throws SceneError.
void validate_for_fem(const Scene& s) {
  for (const Material& m : s.layered() ? s.materials : std::vector<Material>{s.material})
    if (s.plane == PlaneMode::stress && m.model != MaterialModel::elastic)
      throw SceneError(s.file, "loading.plane",
                       "the FEM reference supports plane stress for elastic material only" +
                           (s.layered() ? " (material \"" + m.name + "\" is not)" : std::string()));
  for (size_t w = 0; w < s.walls.size(); ++w) {
    const Wall& wall = s.walls[w];
    const bool axis = std::abs(wall.a[0] - wall.b[0]) <= 1e-12 * s.height() ||
                      std::abs(wall.a[1] - wall.b[1]) <= 1e-12 * s.height();
    if (wall.type == WallType::free_slip && !axis)
      throw SceneError(s.file, "wall[" + std::to_string(w) + "].type",
                       "the FEM reference supports free_slip on horizontal or vertical walls only");
  }
  if (!s.has_feature_point) throw SceneError(s.file, "geometry.feature_point", "missing (the FEM reference needs it)");
  // Cell count estimated from the element size, refused above fem.max_cells before meshing.
  const double h = fem::element_size(s);
  if (h > 0) {
    const auto box = bounding_box(s.polygon);
    const double cells = (box.xmax - box.xmin) * (box.ymax - box.ymin) / (h * h);
    if (cells > s.fem.max_cells) {
      std::ostringstream m;
      m << "would mesh about " << cells << " cells at element size " << h << " m"
        << (s.fem.element_size > 0 ? "" : " (taken from sph.dx)") << ", more than fem.max_cells = " << s.fem.max_cells
        << " (raise fem.max_cells to run it anyway)";
      throw SceneError(s.file, "fem.element_size", m.str());
    }
  }
  fem::build_quad_mesh(s);  // throws when the polygon cannot be meshed
  if (s.fem.path == FemPath::arc_length && fem::MpiSession::size() > 1)
    throw SceneError(s.file, "fem.path",
                     "\"arc_length\" runs on one MPI rank only (got " + std::to_string(fem::MpiSession::size()) +
                         "): run slope-fem without mpirun, or use \"load_steps\"");
  if (s.fem.refinement == FemRefinement::adaptive && fem::MpiSession::size() > 1)
    throw SceneError(s.file, "fem.refinement",
                     "\"adaptive\" runs on one MPI rank only (got " + std::to_string(fem::MpiSession::size()) +
                         "): run slope-fem without mpirun, or use \"uniform\"");
}

// What `fos` needs beyond validate_for_fem(); throws SceneError.
void validate_for_fem_fos(const Scene& s) {
  check_strength_reduction_scene(s, Solver::fem);
  if (s.fem.refinement == FemRefinement::adaptive && s.strength_reduction.plan != SrfPlan::bisect)
    throw SceneError(s.file, "fem.refinement",
                     "\"adaptive\" needs strength_reduction.plan = \"bisect\" (each cycle bisects from the "
                     "bracket of the one before)");
}

// `text` on one line (newlines become spaces).
std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

double unit_weight(const Scene& s) { return s.material.density * std::hypot(s.gravity[0], s.gravity[1]); }

// The FEM reference's own figures of one solve (fos.json's runs, summary.json's run).
json run_record(const fem::SolveResult& r) {
  json j = {{"converged", r.converged},
          {"iterations", r.iterations},
          {"load_steps_converged", r.load_steps_done},
          {"load_step_cuts", r.load_step_cuts},
          {"lambda_converged", r.lambda_converged},
          {"final_relative_residual", r.final_residual},
          {"feature_displacement", {r.feature_displacement[0], r.feature_displacement[1]}},
          {"feature_displacement_norm", r.feature_displacement_norm},
          {"max_plastic_strain", r.max_plastic_strain},
          {"plastic_gauss_points", r.plastic_points}};
  // fem.path = "arc_length": the signal that decided, the load factor reached, the path's steps
  // (absent with the default load steps, whose records stay as they were)
  if (!r.path.empty())
    j["path"] = {{"method", r.path},
                 {"signal", r.path_signal},
                 {"limit", r.path_limit.empty() ? json(nullptr) : json(r.path_limit)},
                 {"lambda_max", r.lambda_max},
                 {"lambda_reached", r.lambda_converged},
                 {"path_steps", r.path_steps},
                 {"step_cuts", r.path_cuts},
                 {"diverged_correctors", r.path_divergences},
                 {"current_stiffness", r.path_stiffness},
                 {"newton_iterations", r.iterations}};
  return j;
}

// The nonlinear solver's settings, as summary.json's "fem" block and fos.json's criterion state them.
json newton_settings(const Scene& s) {
  return {{"max_iterations", s.fem.max_iterations},
          {"tolerance", s.fem.tolerance},
          {"load_steps", s.fem.load_steps},
          {"load_step_cuts", s.fem.load_step_cuts}};
}

// The mesh of one solve: adaptive cycles record it per cycle.
json mesh_figures(const fem::SolveResult& r) {
  return {{"cells", r.n_cells}, {"dofs", r.n_dofs}, {"hanging_node_dofs", r.n_hanging_node_dofs}};
}

// What the error estimate of a solve flagged for the next cycle.
json refinement_marks(const fem::SolveResult& r) {
  return {{"estimated_error", r.estimated_error},
          {"cells_to_refine", r.next_refinement.refine.size()},
          {"cells_to_coarsen", r.next_refinement.coarsen.size()}};
}

json refinement_settings(const Scene& s) {
  return {{"cycles", s.fem.refinement_cycles},
          {"rule", s.fem.refinement_rule == FemRefinementRule::fixed_fraction ? "fixed fraction of the estimated error"
                                                                             : "fixed fraction of the cells"},
          {"refine_fraction", s.fem.refine_fraction},
          {"coarsen_fraction", s.fem.coarsen_fraction},
          {"indicator", s.fem.refinement_indicator == FemRefinementIndicator::displacement
                            ? "Kelly, jumps of the gradient of the displacement (largest stable SRF)"
                        : s.fem.refinement_indicator == FemRefinementIndicator::load_increment
                            ? "Kelly, jumps of the gradient of the last load increment (largest stable SRF)"
                            : "Kelly, jumps of the gradient of the last load increment (smallest failed SRF)"},
          {"max_cells", s.fem.max_cells}};
}

// A layered scene's materials (summary.json's and fos.json's "materials"), in the order of
// Scene::materials; the first is the reference material of the normalised figures.
json materials_record(const Scene& s) {
  json list = json::array();
  for (const Material& m : s.materials) {
    const auto dp = drucker_prager_constants(m, 1.0);
    list.push_back({{"name", m.name},
                    {"model", to_string(m.model)},
                    {"cohesion", m.cohesion},
                    {"friction_angle", m.friction_angle},
                    {"dilatancy_angle", m.dilatancy_angle},
                    {"density", m.density},
                    {"youngs_modulus", m.youngs_modulus},
                    {"poisson_ratio", m.poisson_ratio},
                    {"mc_fit", to_string(m.fit)},
                    {"drucker_prager_srf1", {{"alpha_phi", dp.alpha_phi}, {"k_c", dp.k_c}, {"alpha_psi", dp.alpha_psi}}}});
  }
  return list;
}

// The scene's figures of summary.json (and, through first_scene_info, of fos.json). "material",
// "mc_fit" and "drucker_prager_srf1" are the reference material's (Scene::material); a layered
// scene adds "materials", every material (materials_record).
json scene_info(const Scene& s, const fem::SolveResult& r) {
  const auto dp = drucker_prager_constants(s.material, 1.0);
  json j = {{"scene", s.name},
          {"file", s.file},
          {"plane", to_string(s.plane)},
          {"material", to_string(s.material.model)},
          {"mc_fit", to_string(s.material.fit)},
          {"drucker_prager_srf1", {{"alpha_phi", dp.alpha_phi}, {"k_c", dp.k_c}, {"alpha_psi", dp.alpha_psi}}},
          {"mesh",
           {{"element", s.fem.degree == 1 ? "4-node bilinear quadrilateral"
                        : s.fem.quadratic == FemQuadratic::serendipity
                            ? "8-node serendipity quadrilateral (FE_Q(2), centre node constrained)"
                            : "9-node Lagrange quadrilateral (FE_Q(2))"},
            {"integration", s.fem.integration == FemIntegration::full
                                ? (s.fem.degree == 2 ? "full, 3x3 Gauss" : "full, 2x2 Gauss")
                                : "reduced, 2x2 Gauss"},
            {"volumetric_strain", s.fem.volumetric_strain == FemVolumetricStrain::cell_mean
                                      ? "cell mean (B-bar, constant dilatation per cell)"
                                  : s.fem.volumetric_strain == FemVolumetricStrain::cell_linear
                                      ? "cell linear (B-bar, dilatation projected onto linear functions per cell)"
                                      : "at each Gauss point"},
            {"element_size", r.element_size},
            {"cells", r.n_cells},
            {"dofs", r.n_dofs},
            {"constrained_dofs", r.n_constrained_dofs}}},
          {"fem", newton_settings(s)}};
  if (s.layered()) j["materials"] = materials_record(s);
  return j;
}

// The second failure signal (reported beside the primary one, not used for the FOS): a run is
// flagged when its feature displacement exceeds jump_factor times that of the smallest
// converged SRF; the bracket is [largest unflagged SRF below the first flagged, first flagged].
json displacement_signal(const std::vector<srm::SrfRun>& runs, double jump_factor, std::vector<bool>& jump) {
  jump.assign(runs.size(), false);
  double srf0 = INFINITY, reference = 0.0;
  for (const srm::SrfRun& r : runs)
    if (!r.failed && r.srf < srf0) {
      srf0 = r.srf;
      reference = r.displacement;
    }
  json j = {{"jump_factor", jump_factor}, {"reference_displacement", reference}, {"bracketed", false},
            {"bracket", nullptr}};
  if (!std::isfinite(srf0)) return j;
  double first_flagged = INFINITY;
  for (size_t i = 0; i < runs.size(); ++i) {
    jump[i] = !std::isfinite(runs[i].displacement) || runs[i].displacement > jump_factor * reference;
    if (jump[i]) first_flagged = std::min(first_flagged, runs[i].srf);
  }
  if (!std::isfinite(first_flagged)) return j;
  double below = -INFINITY;
  for (size_t i = 0; i < runs.size(); ++i)
    if (!jump[i] && runs[i].srf < first_flagged) below = std::max(below, runs[i].srf);
  if (std::isfinite(below)) {
    j["bracketed"] = true;
    j["bracket"] = {below, first_flagged};
  }
  return j;
}

// The search's record of one SRF solve: failed when Newton's method does not converge in a
// load step. `marked`: the solve estimated the next mesh (its marks go in the record).
srm::SrfRun srf_run_record(const Scene& s, double srf, const fem::SolveResult& r, bool marked) {
  const double gamma = unit_weight(s), H = s.height();
  srm::SrfRun run;
  run.srf = srf;
  run.failed = !r.converged;
  run.displacement = r.feature_displacement_norm;
  run.normalised_displacement = s.material.youngs_modulus * r.feature_displacement_norm / (gamma * H * H);
  run.wall_time_s = r.wall_time;
  if (run.failed) run.failure_surface = r.failure_surface;
  run.details = run_record(r);
  run.details["initial_stiffness_steps"] = r.initial_stiffness_steps;
  // The signal that decided: convergence of every load step, or the iteration ceiling of one.
  std::ostringstream reason;
  if (!r.path.empty()) {
    // fem.path = "arc_length"
    if (r.path_signal == "converged")
      reason << "converged: the arc-length path reached lambda = 1 in " << r.path_steps << " path steps";
    else if (r.path_signal == "limit_point")
      reason << "limit point at lambda = " << r.lambda_max
             << (r.path_limit == "turned" ? ": the equilibrium path turned back below lambda = 1"
                                          : ": the equilibrium path went flat below lambda = 1 (current stiffness " +
                                                std::to_string(r.path_stiffness) + " < 1e-3)")
             << " (no equilibrium at full gravity on the path)";
    else if (r.path_signal == "non_finite_residual")
      reason << "a non-finite residual on the path from lambda = " << r.lambda_converged;
    else if (r.path_signal == "path_step_ceiling")
      reason << "the path-step ceiling: " << r.path_steps << " path steps without reaching lambda = 1 or a "
             << "limit point (lambda_max " << r.lambda_max << ")";
    else
      reason << "the iteration ceiling (last resort): the path step from lambda = " << r.lambda_converged
             << " did not converge within fem.max_iterations = " << s.fem.max_iterations
             << " Newton iterations at arc lengths halved " << r.path_cuts << " time(s) in the run (last |R|/|F_ext| "
             << r.final_residual << ")";
  } else if (r.converged) {
    reason << "every load step converged (|R| <= fem.tolerance |F_ext|)";
  } else if (!std::isfinite(r.final_residual)) {
    reason << "a non-finite residual in the load step from lambda = " << r.lambda_converged;
  } else {
    reason << "the iteration ceiling: the load step from lambda = " << r.lambda_converged
           << " did not converge within fem.max_iterations = " << s.fem.max_iterations
           << " Newton iterations (last |R|/|F_ext| " << r.final_residual;
    if (s.fem.load_step_cuts > 0) reason << "; " << r.load_step_cuts << " load-step cut(s) in the run";
    reason << ")";
  }
  run.details["reason"] = reason.str();
  run.details["vtu"] = fs::path(r.vtu_file).filename().string();  // .pvtu on N > 1 ranks
  if (marked) run.details["refinement_marks"] = refinement_marks(r);
  return run;
}

// The progress line of a finished SRF solve.
void print_srf_line(double srf, const fem::SolveResult& r) {
  std::cout << "SRF " << srf_tag(srf) << ": " << (r.converged ? "stable (converged)" : "FAILED (no convergence)");
  if (!r.path.empty())
    std::cout << " [path: " << r.path_signal << ", lambda_max " << std::to_string(r.lambda_max) << ", " << r.path_steps
              << " steps]";
  std::cout << ", " << r.iterations << " Newton iterations, |u_feature| = " << r.feature_displacement_norm << " m, "
            << std::setprecision(3) << r.wall_time << " s" << std::setprecision(6) << std::endl;
}

// What fos.json says of the FEM's failure criterion.
srm::SolverInfo fem_solver_info(const Scene& s) {
  srm::SolverInfo info;
  info.solver = "fem";
  info.batch = 1;
  info.criterion = newton_settings(s);
  if (s.fem.path == FemPath::arc_length) {
    info.criterion["path"] = "arc_length";
    info.criterion["text"] =
        "failure = the arc-length path in the gravity load factor lambda (Riks' normal plane on the "
        "displacements, first step 1/fem.load_steps of gravity) turns back below lambda = 1: a converged path step "
        "with d lambda < 0 (limit point; no equilibrium at full gravity on the path), strength c/SRF, tan(phi)/SRF; "
        "as a last resort a path step that does not converge within fem.max_iterations at 10 halvings of the arc "
        "length in a row. Stable = the path reaches lambda = 1 (the last step by load control). Each run's "
        "details.path.signal states which decided. Second signal (reported, not used): feature-point "
        "displacement above fem.jump_factor times that of the smallest converged SRF.";
    return info;
  }
  info.criterion["text"] =
      "failure = Newton's method does not reach |R| <= fem.tolerance * |F_ext| within "
      "fem.max_iterations iterations in a load step (gravity in fem.load_steps increments, each "
      "retried at half size up to fem.load_step_cuts times; failure at the smallest, "
      "strength c/SRF, tan(phi)/SRF). Second signal (reported, not used): feature-point "
      "displacement above fem.jump_factor times that of the smallest converged SRF.";
  return info;
}

// fos.json's record of a finished refinement cycle (`mesh`: one of its solves) and its line.
json cycle_record(int cycle, const fem::SolveResult& mesh, const StrengthReduction& plan, const srm::SearchResult& out,
                  double wall) {
  json record = mesh_figures(mesh);
  record["cycle"] = cycle;
  record["plan"] = {{"min", plan.min}, {"max", plan.max}, {"step", plan.step}};
  record["bracketed"] = out.bracketed;
  record["fos"] = out.bracketed ? json(out.fos) : json(nullptr);
  record["bracket"] = {std::isfinite(out.stable) ? json(out.stable) : json(nullptr),
                       std::isfinite(out.failed) ? json(out.failed) : json(nullptr)};
  record["srf_runs"] = out.runs.size();
  record["wall_time_s"] = wall;
  std::cout << "cycle " << cycle << ": " << mesh.n_cells << " cells, " << mesh.n_dofs << " dofs: "
            << (out.bracketed ? "FOS = " + std::to_string(out.fos) : std::string("not bracketed")) << ", bracket ["
            << out.stable << ", " << out.failed << "], " << out.runs.size() << " SRF runs, " << std::setprecision(3)
            << wall << " s" << std::setprecision(6) << std::endl;
  return record;
}

// The next mesh after a bracketed cycle: the refinement estimated on its largest stable SRF or,
// for the "mechanism" indicator, on its smallest failed one, appended to `options`.
void add_next_refinement(const Scene& s, const srm::SearchResult& out,
                         const std::map<double, fem::SolveResult>& results, json& record, fem::SolveOptions& options) {
  const double from = s.fem.refinement_indicator == FemRefinementIndicator::mechanism ? out.failed : out.stable;
  const fem::SolveResult& marked = results.at(from);
  record["refinement_from_srf"] = from;
  record["refinement_marks"] = refinement_marks(marked);
  options.refinement.push_back(marked.next_refinement);
}

// Rank 0 writes failure_surface.csv (when the search found one) and fos.json.
void write_fos_results(const fs::path& dir, json& j, bool root) {
  if (!root) return;
  if (!j["failure_surface"].is_null()) {
    slope::write_file_atomically((dir / "failure_surface.csv").string(), [&](std::ostream& csv) {
      csv << "x,y\n";
      for (const auto& p : j["failure_surface"]["points"]) csv << p[0].get<double>() << "," << p[1].get<double>() << "\n";
    });
    j["failure_surface"]["csv"] = "failure_surface.csv";
  }
  srm::write_json_atomically((dir / "fos.json").string(), j);
}

// `fos`: the search for the FOS on the structured mesh (cycle 0) and, with fem.refinement =
// "adaptive", on fem.refinement_cycles meshes more, each refined from the error estimate of the
// largest stable SRF of the cycle before (fem_solver.h: RefinementRecipe) and searched from its
// bracket (refinement_cycles.h). The FOS is the last cycle's; fos.json's details.refinement
// records every cycle.
int command_fos(const Scene& s, const fs::path& dir, bool timing, int workers) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool adaptive = s.fem.refinement == FemRefinement::adaptive;
  const int n_cycles = adaptive ? 1 + s.fem.refinement_cycles : 1;
  fem::SolveOptions options;
  options.failure_surface = true;
  options.timing = timing;
  json first_scene_info;  // of the current cycle's first run
  int iterations = 0, cycle = 0;
  std::map<double, fem::SolveResult> cycle_results;  // by SRF, the current cycle's solves used
  // One SRF run: failed when Newton's method does not converge in a load step. With several
  // workers (--parallel) the runs are solved on the look-ahead's threads (srf_lookahead.h), each
  // quiet, and stop when the search no longer needs them; `use` then does what the serial search
  // does with a run, on this thread and in the search's order.
  std::mutex solved_mutex;
  std::map<double, fem::SolveResult> solved;  // by SRF, finished solves not yet used
  auto solve = [&](double srf, const std::atomic<bool>& cancel) {
    fem::SolveOptions o = options;
    const std::string stem = adaptive ? "solution_c" + std::to_string(cycle) + "_" : "solution_";
    o.vtu_path = (dir / (stem + srf_tag(srf) + ".vtu")).string();
    o.cancel = &cancel;
    o.quiet = workers > 1;
    std::cout << ("SRF " + srf_tag(srf) + ": solving\n") << std::flush;
    fem::SolveResult r = fem::solve_at_srf(s, srf, o);
    if (r.cancelled) {
      std::cout << ("SRF " + srf_tag(srf) + ": cancelled (the search no longer needs it)\n") << std::flush;
      srm::SrfRun none;
      none.srf = srf;
      return none;
    }
    srm::SrfRun run = srf_run_record(s, srf, r, o.mark_refinement);
    const std::lock_guard<std::mutex> lock(solved_mutex);
    solved[srf] = std::move(r);
    return run;
  };
  std::vector<srm::SrfRun> used;  // the current cycle's runs, in the search's order
  std::function<void(const std::vector<srm::SrfRun>&)> write_partial;
  auto use = [&](const srm::SrfRun& run) {
    fem::SolveResult r;
    {
      const std::lock_guard<std::mutex> lock(solved_mutex);
      r = std::move(solved.at(run.srf));
      solved.erase(run.srf);
    }
    print_srf_line(run.srf, r);
    if (first_scene_info.is_null()) {
      first_scene_info = scene_info(s, r);
      first_scene_info["parallel"] = {
          {"mpi_ranks", r.mpi_ranks}, {"threads", r.threads}, {"linear_solver", r.linear_solver},
          {"srf_workers", workers}};
      if (adaptive) first_scene_info["mesh"]["hanging_node_dofs"] = r.n_hanging_node_dofs;
    }
    iterations += r.iterations;
    cycle_results[run.srf] = std::move(r);
    used.push_back(run);
    write_partial(used);
  };
  srm::SolverInfo info = fem_solver_info(s);
  const bool root = fem::MpiSession::rank() == 0;
  json cycles = json::array();  // adaptive: one record per finished cycle
  write_partial = [&](const std::vector<srm::SrfRun>& runs) {
    if (adaptive) info.details["refinement"] = {{"settings", refinement_settings(s)}, {"cycles", cycles}};
    if (root) srm::write_json_atomically((dir / "fos.json").string(), srm::partial_fos_json(s, info, runs));
  };
  json lookahead = json::array();  // per cycle: the look-ahead's counts

  srm::SearchResult out;
  StrengthReduction plan = s.strength_reduction;
  double expected_drop = s.strength_reduction.step;  // refinement_cycles.h
  for (cycle = 0; cycle < n_cycles; ++cycle) {
    const auto tc = std::chrono::steady_clock::now();
    options.mark_refinement = cycle + 1 < n_cycles;
    first_scene_info = json();
    cycle_results.clear();
    used.clear();
    if (adaptive)
      std::cout << "cycle " << cycle << " of " << n_cycles - 1 << ": " << options.refinement.size()
                << " refinement step(s), SRF plan [" << plan.min << ", " << plan.max << "] step " << plan.step << "\n"
                << std::flush;
    const srm::SerialSearch search = [&](const std::function<srm::SrfRun(double)>& solve_one) {
      return fem::search_cycle(s.strength_reduction, plan, solve_one, {});
    };
    srm::LookaheadStats stats;
    out = srm::search_with_lookahead(search, solve, workers, use, &stats);
    lookahead.push_back({{"workers", stats.workers}, {"runs_started", stats.runs_started},
                         {"runs_used", stats.runs_used}, {"runs_cancelled", stats.runs_cancelled},
                         {"runs_discarded", stats.runs_discarded}});
    if (!adaptive) break;
    const fem::SolveResult& mesh = cycle_results.begin()->second;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - tc).count();
    json record = cycle_record(cycle, mesh, plan, out, wall);
    if (out.bracketed && options.mark_refinement) add_next_refinement(s, out, cycle_results, record, options);
    const double previous_fos = cycles.empty() ? NAN : cycles.back()["fos"].get<double>();
    cycles.push_back(record);
    if (!out.bracketed || !options.mark_refinement) break;
    if (options.refinement.back().refine.empty() && options.refinement.back().coarsen.empty()) {
      std::cout << "cycle " << cycle << ": the error estimate flags no cell (fem.max_cells reached, or a diverged "
                << "iterate): no further cycle\n";
      break;
    }
    if (std::isfinite(previous_fos)) expected_drop = std::abs(previous_fos - out.fos);
    plan = fem::cycle_plan(s.strength_reduction, out.stable, out.failed, expected_drop);
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::vector<bool> jump;
  const json signal = displacement_signal(out.runs, s.fem.jump_factor, jump);
  for (size_t i = 0; i < out.runs.size(); ++i) out.runs[i].details["displacement_jump"] = static_cast<bool>(jump[i]);
  info.resolution = first_scene_info["mesh"];
  info.details = {{"mesh", first_scene_info["mesh"]},
                  {"drucker_prager_srf1", first_scene_info["drucker_prager_srf1"]},
                  {"element", first_scene_info["mesh"]["element"]},
                  {"total_newton_iterations", iterations},
                  {"parallel", first_scene_info["parallel"]},
                  {"displacement_signal", signal}};
  if (workers > 1) info.details["lookahead"] = adaptive ? lookahead : lookahead.front();
  if (s.layered()) info.details["materials"] = materials_record(s);
  if (adaptive) info.details["refinement"] = {{"settings", refinement_settings(s)}, {"cycles", cycles}};
  json j = srm::fos_json(s, info, out, total);
  write_fos_results(dir, j, root);
  if (!out.bracketed) {
    std::cerr << s.file << ": strength_reduction: cannot bracket the FOS"
              << (adaptive ? " in refinement cycle " + std::to_string(cycle) : std::string()) << ": " << out.message
              << "\n";
    return 3;
  }
  std::cout << "FOS = " << out.fos << ", bracket [" << out.stable << ", " << out.failed << "], " << out.runs.size()
            << " SRF runs, " << iterations << " Newton iterations, " << total << " s\n";
  if (signal["bracketed"].get<bool>()) std::cout << "displacement-jump signal: bracket " << signal["bracket"].dump() << "\n";
  return 0;
}

int command_run(const Scene& s, const fs::path& dir, bool timing) {
  fem::SolveOptions options;
  options.timing = timing;
  options.vtu_path = (dir / "solution.vtu").string();
  options.failure_surface = true;
  const double srf = s.strength_reduction.srf;
  // fem.refinement = "adaptive": one solve per cycle at this SRF, each mesh refined from the
  // error estimate of the solve before; the result is the last cycle's.
  const int n_cycles = s.fem.refinement == FemRefinement::adaptive ? 1 + s.fem.refinement_cycles : 1;
  fem::SolveResult r;
  json cycles = json::array();
  for (int cycle = 0; cycle < n_cycles; ++cycle) {
    options.mark_refinement = cycle + 1 < n_cycles;
    std::cout << "SRF " << srf_tag(srf) << ": solving" << (n_cycles > 1 ? " (cycle " + std::to_string(cycle) + ")" : "")
              << "\n";
    r = fem::solve_at_srf(s, srf, options);
    json record = mesh_figures(r);
    record["cycle"] = cycle;
    record["converged"] = r.converged;
    record["wall_time_s"] = r.wall_time;
    if (options.mark_refinement) record["refinement_marks"] = refinement_marks(r);
    cycles.push_back(record);
    if (n_cycles > 1)
      std::cout << "cycle " << cycle << ": " << r.n_cells << " cells, " << r.n_dofs << " dofs ("
                << r.n_hanging_node_dofs << " hanging-node constraints): " << (r.converged ? "converged" : "NOT converged")
                << "\n";
    if (!r.converged || !options.mark_refinement) break;
    options.refinement.push_back(r.next_refinement);
  }
  json j = scene_info(s, r);
  if (n_cycles > 1) {
    j["mesh"]["hanging_node_dofs"] = r.n_hanging_node_dofs;
    j["refinement"] = {{"settings", refinement_settings(s)}, {"cycles", cycles}};
  }
  j["run"] = run_record(r);
  j["run"]["newton_history"] = r.newton_history;
  j["run"]["srf"] = r.srf;
  j["run"]["normalised_displacement"] =
      s.material.youngs_modulus * r.feature_displacement_norm / (unit_weight(s) * s.height() * s.height());
  j["run"]["wall_time_s"] = r.wall_time;
  j["run"]["vtu"] = fs::path(r.vtu_file).filename().string();
  j["run"]["mpi_ranks"] = r.mpi_ranks;
  j["run"]["threads"] = r.threads;
  j["run"]["linear_solver"] = r.linear_solver;
  if (r.column.evaluated)
    j["verification"] = {{"case", "gravity_column"},
                         {"sigma_yy_rel_l2", r.column.sigma_yy_rel_l2},
                         {"sigma_xx_rel_l2", r.column.sigma_xx_rel_l2},
                         {"k0", r.column.k0},
                         {"base_sigma_yy", r.column.base_sigma_yy},
                         {"base_sigma_yy_exact", r.column.base_sigma_yy_exact},
                         {"evaluated_at", "Gauss points, weighted by JxW"}};
  if (fem::MpiSession::rank() == 0) srm::write_json_atomically((dir / "summary.json").string(), j);
  std::cout << "SRF " << srf_tag(srf) << ": " << (r.converged ? "converged" : "NOT converged") << " in "
            << r.iterations << " Newton iterations, |u_feature| = " << r.feature_displacement_norm << " m\n";
  if (r.column.evaluated)
    std::cout << "gravity column: sigma_yy rel L2 = " << r.column.sigma_yy_rel_l2
              << ", sigma_xx rel L2 = " << r.column.sigma_xx_rel_l2 << " (K0 = " << r.column.k0 << ")\n";
  return r.converged ? 0 : 1;
}

}  // namespace

// Discards what is written to it: std::cout and std::cerr of ranks other than 0 under mpirun.
struct NullBuffer : std::streambuf {
  int overflow(int c) override { return c; }
};

int main(int argc, char** argv) {
  // MPI (deal.II's MPI_InitFinalize, fem_solver.h) when started by mpirun/mpiexec. Every rank runs
  // the same program; only rank 0 prints and writes fos.json / summary.json / failure_surface.csv
  // (the solver writes one .vtu per rank). A plain run is the serial program, without MPI.
  fem::MpiSession mpi(argc, argv);
  if (fem::MpiSession::rank() != 0) {
    static NullBuffer* const null_buffer = new NullBuffer;  // never destroyed: the streams flush at exit
    std::cout.rdbuf(null_buffer);
    std::cerr.rdbuf(null_buffer);
  }
  CLI::App app{"slope-fem: deal.II elastoplastic FEM strength-reduction reference"};
  app.require_subcommand(1);
  std::string scene_path, out_dir;
  std::vector<std::string> overrides;
  bool verbose = false;
  unsigned int threads = 0;
  int workers = 0;
  for (const char* name : {"fos", "run"}) {
    CLI::App* sub = app.add_subcommand(name, std::string(name) == "fos"
                                                 ? "factor of safety by strength reduction"
                                                 : "one solve at strength_reduction.srf");
    sub->add_option("scene", scene_path, "scene file (TOML)")->required();
    sub->add_option("--out", out_dir, "output directory")->required();
    sub->add_option("--set", overrides, "override a scene key, e.g. --set 'fem.element_size = 0.5'");
    sub->add_flag("--verbose", verbose, "print the solver's timing sections (deal.II TimerOutput) per solve");
    sub->add_option("--threads", threads, "threads of the assembly (0: all cores; under mpirun 1 per rank)")
        ->check(CLI::Range(0, 1024));
    if (std::string(name) == "fos")
      sub->add_option("--parallel", workers,
                      "SRF runs solved at once (the look-ahead: the serial search's runs and FOS, exactly; "
                      "the assembly threads are shared among them). 0, the default: one per core when --threads "
                      "is not given, else 1; under mpirun 1")
          ->check(CLI::Range(0, 64));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "slope-fem: <usage>: " << one_line(e.what()) << " (see slope-fem --help)\n";
    return 2;
  }
  const bool fos = app.got_subcommand("fos");
  // --parallel 0: the look-ahead on every core of a plain run; an explicit --threads N keeps one
  // solve at a time on N assembly threads.
  if (workers == 0)
    workers = threads == 0 && fem::MpiSession::size() == 1 ? std::max(1u, std::thread::hardware_concurrency()) : 1;
  if (workers > 1 && fem::MpiSession::size() > 1) {
    std::cerr << "slope-fem: <usage>: --parallel " << workers << " runs on one MPI rank only (see slope-fem --help)\n";
    return 2;
  }
  // The look-ahead's solves share the assembly threads: each gets threads / workers (at least 1).
  const unsigned int cores = threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  fem::set_assembly_threads(workers > 1 ? std::max(1u, cores / static_cast<unsigned int>(workers)) : threads);

  Scene scene;
  try {
    scene = read_scene(scene_path, overrides);
    validate_for_fem(scene);
    if (fos) validate_for_fem_fos(scene);
    prepare_output_directory(out_dir);
  } catch (const SceneError& e) {
    std::cerr << one_line(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    // Anything else thrown while checking the input (the mesher) is bad input too.
    std::cerr << scene_path << ": geometry.polygon: " << one_line(e.what()) << "\n";
    return 2;
  }
  try {
    return fos ? command_fos(scene, out_dir, verbose, workers) : command_run(scene, out_dir, verbose);
  } catch (const slope::OutputError& e) {
    std::cerr << "slope-fem: cannot write " << one_line(e.what()) << "\n";
    return slope::kExitOutputError;
  } catch (const std::exception& e) {
    std::cerr << "slope-fem: error: " << one_line(e.what()) << "\n";
    return 1;
  }
}
