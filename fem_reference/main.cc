// slope-fem: command line of the deal.II elastoplastic FEM strength-reduction reference.
//
//   slope-fem fos SCENE --out DIR [--set key=value ...]   factor of safety by strength reduction
//   slope-fem run SCENE --out DIR [--set key=value ...]   one solve at strength_reduction.srf
//
// This file owns the command line, the exit codes (0 ok, 1 internal error, 2 bad scene,
// 3 plan cannot bracket) and the result files (fos.json, summary.json, failure_surface.csv);
// it does not include deal.II.
#include "fem_solver.h"
#include "mesh.h"
#include "strength.h"
#include "strength_reduction.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;
using nlohmann::json;
using namespace slope;

namespace {

// Checks what the FEM reference needs beyond the scene module's validation; throws SceneError.
void validate_for_fem(const Scene& s) {
  if (s.plane == PlaneMode::stress && s.material.model != MaterialModel::elastic)
    throw SceneError(s.file, "loading.plane", "the FEM reference supports plane stress for elastic material only");
  for (size_t w = 0; w < s.walls.size(); ++w) {
    const Wall& wall = s.walls[w];
    const bool axis = std::abs(wall.a[0] - wall.b[0]) <= 1e-12 * s.height() ||
                      std::abs(wall.a[1] - wall.b[1]) <= 1e-12 * s.height();
    if (wall.type == WallType::free_slip && !axis)
      throw SceneError(s.file, "wall[" + std::to_string(w) + "].type",
                       "the FEM reference supports free_slip on horizontal or vertical walls only");
  }
  if (!s.has_feature_point) throw SceneError(s.file, "geometry.feature_point", "missing (the FEM reference needs it)");
  fem::build_quad_mesh(s);  // throws when the polygon cannot be meshed
}

std::string srf_tag(double srf) {
  std::ostringstream t;
  t << std::fixed << std::setprecision(4) << srf;
  return t.str();
}

double unit_weight(const Scene& s) { return s.material.density * std::hypot(s.gravity[0], s.gravity[1]); }

json run_record(const Scene& s, const fem::SolveResult& r) {
  const double gamma = unit_weight(s), H = s.height();
  return {{"srf", r.srf},
          {"converged", r.converged},
          {"iterations", r.iterations},
          {"load_steps_converged", r.load_steps_done},
          {"final_relative_residual", r.final_residual},
          {"feature_displacement", {r.feature_displacement[0], r.feature_displacement[1]}},
          {"feature_displacement_norm", r.feature_displacement_norm},
          {"normalised_displacement", s.material.youngs_modulus * r.feature_displacement_norm / (gamma * H * H)},
          {"max_plastic_strain", r.max_plastic_strain},
          {"plastic_gauss_points", r.plastic_points},
          {"wall_time_s", r.wall_time}};
}

json scene_info(const Scene& s, const fem::SolveResult& r) {
  const auto dp = drucker_prager_constants(s.material, 1.0);
  return {{"scene", s.name},
          {"file", s.file},
          {"plane", to_string(s.plane)},
          {"material", to_string(s.material.model)},
          {"mc_fit", to_string(s.material.fit)},
          {"drucker_prager_srf1", {{"alpha_phi", dp.alpha_phi}, {"k_c", dp.k_c}, {"alpha_psi", dp.alpha_psi}}},
          {"mesh",
           {{"element", s.fem.degree == 2 ? "8-node serendipity quadrilateral (FE_Q(2), centre node constrained)"
                                          : "4-node bilinear quadrilateral"},
            {"integration", s.fem.integration == FemIntegration::full
                                ? (s.fem.degree == 2 ? "full, 3x3 Gauss" : "full, 2x2 Gauss")
                                : "reduced, 2x2 Gauss"},
            {"element_size", r.element_size},
            {"cells", r.n_cells},
            {"dofs", r.n_dofs}}},
          {"fem",
           {{"max_iterations", s.fem.max_iterations},
            {"tolerance", s.fem.tolerance},
            {"load_steps", s.fem.load_steps}}}};
}

void write_json(const fs::path& p, const json& j) {
  std::ofstream out(p);
  out << std::setw(2) << j << "\n";
}

int command_fos(const Scene& s, const fs::path& dir) {
  const auto t0 = std::chrono::steady_clock::now();
  fem::SolveOptions options;
  options.failure_surface = true;
  auto solve = [&](double srf) {
    std::cout << "SRF " << srf_tag(srf) << ": solving\n" << std::flush;
    options.vtu_path = (dir / ("solution_" + srf_tag(srf) + ".vtu")).string();
    fem::SolveResult r = fem::solve_at_srf(s, srf, options);
    std::cout << "SRF " << srf_tag(srf) << ": " << (r.converged ? "stable (converged)" : "FAILED (no convergence)")
              << ", " << r.iterations << " Newton iterations, |u_feature| = " << r.feature_displacement_norm
              << " m, " << std::setprecision(3) << r.wall_time << " s" << std::setprecision(6) << std::endl;
    return r;
  };
  const fem::PlanOutcome out = fem::run_plan(s.strength_reduction, s.fem.jump_factor, solve);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  json j = scene_info(s, out.runs.front());
  const StrengthReduction& sr = s.strength_reduction;
  j["plan"] = {{"plan", sr.plan == SrfPlan::bisect ? "bisect" : "paper"},
               {"min", sr.min}, {"max", sr.max}, {"step", sr.step}, {"tolerance", sr.tolerance}};
  j["criterion"] =
      "failure = Newton's method does not reach |R| <= fem.tolerance * |F_ext| within fem.max_iterations "
      "iterations in a load step (gravity in fem.load_steps increments, strength c/SRF, tan(phi)/SRF); "
      "FOS = midpoint of [largest stable SRF, smallest failed SRF]. Second signal: feature-point "
      "displacement above fem.jump_factor times that of the smallest converged SRF.";
  j["bracketed"] = out.bracketed;
  j["fos"] = out.bracketed ? json(out.fos) : json(nullptr);
  j["bracket"] = out.bracketed ? json({out.stable, out.failed}) : json(nullptr);
  if (!out.bracketed) j["error"] = out.message;
  int iterations = 0;
  json runs = json::array();
  for (size_t i = 0; i < out.runs.size(); ++i) {
    json r = run_record(s, out.runs[i]);
    r["displacement_jump"] = out.jump[i];
    r["vtu"] = "solution_" + srf_tag(out.runs[i].srf) + ".vtu";
    runs.push_back(r);
    iterations += out.runs[i].iterations;
  }
  j["runs"] = runs;
  j["n_runs"] = out.runs.size();
  j["total_newton_iterations"] = iterations;
  j["total_wall_time_s"] = total;
  j["displacement_signal"] = {{"jump_factor", out.jump_factor},
                              {"reference_displacement", out.reference_displacement},
                              {"bracketed", out.jump_bracketed},
                              {"bracket", out.jump_bracketed ? json({out.jump_stable, out.jump_failed}) : json(nullptr)}};
  if (out.bracketed) {
    for (const fem::SolveResult& r : out.runs)
      if (r.srf == out.failed) {
        json pts = json::array();
        std::ofstream csv(dir / "failure_surface.csv");
        csv << "x,y\n";
        for (const Vec2& p : r.failure_surface) {
          pts.push_back({p[0], p[1]});
          csv << p[0] << "," << p[1] << "\n";
        }
        j["failure_surface"] = {{"srf", r.srf},
                                {"method", "centre line of the equivalent-plastic-strain band at the smallest "
                                           "failed SRF (eps_p-weighted, per element-wide x bin)"},
                                {"points", pts},
                                {"csv", "failure_surface.csv"}};
      }
  }
  write_json(dir / "fos.json", j);
  if (!out.bracketed) {
    std::cerr << s.file << ": strength_reduction: " << out.message << "\n";
    return 3;
  }
  std::cout << "FOS = " << out.fos << ", bracket [" << out.stable << ", " << out.failed << "], " << out.runs.size()
            << " SRF runs, " << iterations << " Newton iterations, " << total << " s\n";
  if (out.jump_bracketed)
    std::cout << "displacement-jump signal: bracket [" << out.jump_stable << ", " << out.jump_failed << "]\n";
  return 0;
}

int command_run(const Scene& s, const fs::path& dir) {
  fem::SolveOptions options;
  options.vtu_path = (dir / "solution.vtu").string();
  options.failure_surface = true;
  const double srf = s.strength_reduction.srf;
  std::cout << "SRF " << srf_tag(srf) << ": solving\n";
  const fem::SolveResult r = fem::solve_at_srf(s, srf, options);
  json j = scene_info(s, r);
  j["run"] = run_record(s, r);
  j["run"]["vtu"] = "solution.vtu";
  if (r.column.evaluated)
    j["verification"] = {{"case", "gravity_column"},
                         {"sigma_yy_rel_l2", r.column.sigma_yy_rel_l2},
                         {"sigma_xx_rel_l2", r.column.sigma_xx_rel_l2},
                         {"k0", r.column.k0},
                         {"evaluated_at", "Gauss points, weighted by JxW"}};
  write_json(dir / "summary.json", j);
  std::cout << "SRF " << srf_tag(srf) << ": " << (r.converged ? "converged" : "NOT converged") << " in "
            << r.iterations << " Newton iterations, |u_feature| = " << r.feature_displacement_norm << " m\n";
  if (r.column.evaluated)
    std::cout << "gravity column: sigma_yy rel L2 = " << r.column.sigma_yy_rel_l2
              << ", sigma_xx rel L2 = " << r.column.sigma_xx_rel_l2 << " (K0 = " << r.column.k0 << ")\n";
  return r.converged ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"slope-fem: deal.II elastoplastic FEM strength-reduction reference"};
  app.require_subcommand(1);
  std::string scene_path, out_dir;
  std::vector<std::string> overrides;
  for (const char* name : {"fos", "run"}) {
    CLI::App* sub = app.add_subcommand(name, std::string(name) == "fos"
                                                 ? "factor of safety by strength reduction"
                                                 : "one solve at strength_reduction.srf");
    sub->add_option("scene", scene_path, "scene file (TOML)")->required();
    sub->add_option("--out", out_dir, "output directory")->required();
    sub->add_option("--set", overrides, "override a scene key, e.g. --set 'fem.element_size = 0.5'");
  }
  CLI11_PARSE(app, argc, argv);
  const bool fos = app.got_subcommand("fos");

  Scene scene;
  try {
    scene = read_scene(scene_path, overrides);
    validate_for_fem(scene);
  } catch (const SceneError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  try {
    fs::create_directories(out_dir);
    return fos ? command_fos(scene, out_dir) : command_run(scene, out_dir);
  } catch (const std::exception& e) {
    std::string what = e.what();
    for (char& c : what)
      if (c == '\n') c = ' ';
    std::cerr << "slope-fem: error: " << what << "\n";
    return 1;
  }
}
