// End-to-end checks of the slope-fem command line (GoogleTest): the program is run as a child
// process on the verification scenes and its exit code, stderr and result files are checked.
// Every measured figure is printed with its tolerance.
//
// - FemGravityColumn: the elastic gravity column (verification/scenes/gravity_column*.toml) on
//   the scene's own mesh. Exact: sigma_yy = -rho g (H - y), sigma_xx = K0 sigma_yy, K0 =
//   nu/(1-nu) (plane strain) or nu (plane stress). Quadratic elements reproduce this linear
//   stress field exactly in theory, so the relative L2 errors at the Gauss points are round-off;
//   the tolerance 0.5% is the acceptance bound, far above round-off and far below what a wrong K0
//   (> 40%), a wrong sign or a wrong weight (100%) or a missing roller (sigma_xx would differ by
//   tens of %) would give.
// - FemBadInput: a bad scene (a value out of range, an unknown key, a plan that makes no sense,
//   a domain the mesher cannot handle, a missing file) is rejected before any work: exit code 2,
//   exactly one line on stderr that names the offending key (or <file>), and no output directory
//   written. A plan that cannot bracket the FOS exits 3, names the key on stderr and still
//   writes fos.json with the run it made.
#include "fem_cli.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::json;
using namespace fem_cli;

namespace {

// ---- gravity column -----------------------------------------------------------------------------

// Runs the column (with `overrides` as --set arguments) and returns the relative L2 errors
// {sigma_xx, sigma_yy}; when `tolerance` > 0 each must be within it.
std::array<double, 2> check_gravity_column(const std::string& scene,
                                           const std::vector<std::string>& overrides = {},
                                           const std::string& tag = "", double tolerance = 5e-3) {
  const fs::path path = kScenes / scene;
  if (!fs::exists(path)) {
    ADD_FAILURE() << path << " is missing";
    return {1.0, 1.0};
  }
  const fs::path out = kWork / "column" / (fs::path(scene).stem().string() + tag);
  std::vector<std::string> args{"run", path.string()};
  for (const std::string& o : overrides) {
    args.push_back("--set");
    args.push_back(o);
  }
  const RunOutcome r = run_fem(args, out);
  std::printf("%s%s: exit code %d\n", scene.c_str(), tag.c_str(), r.exit_code);
  EXPECT_EQ(r.exit_code, 0) << "stderr: " << trimmed(r.err);
  if (r.exit_code != 0) return {1.0, 1.0};

  const json s = read_json(out / "summary.json");
  const json& v = s.at("verification");
  std::printf("%s: mesh %d cells, h = %g m, %d dofs, K0 = %.6f, %d Newton iterations, %.2f s\n", scene.c_str(),
              s.at("mesh").at("cells").get<int>(), s.at("mesh").at("element_size").get<double>(),
              s.at("mesh").at("dofs").get<int>(), v.at("k0").get<double>(), s.at("run").at("iterations").get<int>(),
              r.wall_s);
  const std::array<double, 2> errors{v.at("sigma_xx_rel_l2").get<double>(), v.at("sigma_yy_rel_l2").get<double>()};
  for (int k = 0; k < 2; ++k) {
    const char* key = k == 0 ? "sigma_xx_rel_l2" : "sigma_yy_rel_l2";
    std::printf("%s%s: %-16s measured %.3e", scene.c_str(), tag.c_str(), key, errors[k]);
    if (tolerance > 0) {
      std::printf("  tol %.1e", tolerance);
      EXPECT_LE(errors[k], tolerance) << key;
    }
    std::printf("\n");
  }
  const fs::path vtu = out / "solution.vtu";
  const auto vtu_size = fs::exists(vtu) ? fs::file_size(vtu) : 0;
  std::printf("%s: solution.vtu %ju bytes\n", scene.c_str(), static_cast<uintmax_t>(vtu_size));
  EXPECT_GT(vtu_size, 0u) << "solution.vtu written";
  return errors;
}

// The default element in plane strain (Q9/P1) and the standard Q8 displacement element.
TEST(FemGravityColumn, PlaneStrain) {
  check_gravity_column("gravity_column.toml");
  check_gravity_column("gravity_column.toml", {"fem.quadratic = 'serendipity'", "fem.volumetric_strain = 'gauss_point'"},
                       "_q8");
}

TEST(FemGravityColumn, PlaneStress) {
  if (!fs::exists(kScenes / "gravity_column_plane_stress.toml")) GTEST_SKIP() << "scene missing (optional)";
  check_gravity_column("gravity_column_plane_stress.toml");
}

// The B-bar element with the dilatation projected onto linear functions per cell keeps the
// column's linear dilatation, so it is exact like the standard element (same tolerance).
TEST(FemGravityColumn, PlaneStrainCellLinear) {
  check_gravity_column("gravity_column.toml", {"fem.quadratic = 'serendipity'", "fem.volumetric_strain = 'cell_linear'"},
                       "_cell_linear");
}

// The 9-node Lagrange element with the dilatation projected onto linear functions (the Q9/P1
// pair) is exact too. That alone does not show the centre nodes are free (Q8 is exact as well):
// against a Q8 run of the same mesh it must have exactly two fewer
// constrained dofs per cell (the two components of each centre node), and name the element.
TEST(FemGravityColumn, PlaneStrainLagrangeCellLinear) {
  check_gravity_column("gravity_column.toml", {"fem.quadratic = 'serendipity'", "fem.volumetric_strain = 'cell_linear'"},
                       "_q8_cell_linear");
  check_gravity_column("gravity_column.toml", {}, "_q9_cell_linear");  // the default element
  const json q8 = read_json(kWork / "column" / "gravity_column_q8_cell_linear" / "summary.json").at("mesh");
  const json q9 = read_json(kWork / "column" / "gravity_column_q9_cell_linear" / "summary.json").at("mesh");
  const int cells = q9.at("cells").get<int>();
  const int c8 = q8.at("constrained_dofs").get<int>(), c9 = q9.at("constrained_dofs").get<int>();
  std::printf("element: %s; constrained dofs %d (Q8: %d), %d cells\n", q9.at("element").get<std::string>().c_str(), c9,
              c8, cells);
  EXPECT_EQ(c8 - c9, 2 * cells);
  EXPECT_NE(q9.at("element").get<std::string>().find("9-node"), std::string::npos);
}

// With the cell mean the pressure is constant per cell: sigma_yy stays exact (equilibrium of the
// column fixes it), sigma_xx carries an O(h) error. Measured 0.0542 at h 0.1 and 0.0271 at
// h 0.05: first order to four digits. Asserted: sigma_yy within the column's tolerance, the
// observed order of the sigma_xx error between 0.9 and 1.1, and that error at most 0.1 at h 0.1
// (an element that ignored the key would give round-off and order 0/0; a projection of the
// wrong sign or weight a different error and order).
TEST(FemGravityColumn, PlaneStrainCellMeanFirstOrder) {
  std::array<double, 2> e[2];
  const double h[2] = {0.1, 0.05};
  for (int k = 0; k < 2; ++k) {
    e[k] = check_gravity_column("gravity_column.toml",
                                {"fem.quadratic = 'serendipity'", "fem.volumetric_strain = 'cell_mean'",
                                 "fem.element_size = " + std::to_string(h[k])},
                                "_cell_mean_h" + std::to_string(k), 0.0);
    EXPECT_LE(e[k][1], 5e-3) << "sigma_yy at h " << h[k];
  }
  const double order = std::log(e[0][0] / e[1][0]) / std::log(h[0] / h[1]);
  std::printf("cell_mean: sigma_xx error %.4e (h %g), %.4e (h %g): observed order %.3f, expected [0.9, 1.1]\n",
              e[0][0], h[0], e[1][0], h[1], order);
  EXPECT_LE(e[0][0], 0.1);
  EXPECT_GE(order, 0.9);
  EXPECT_LE(order, 1.1);
}

// ---- load-step cuts ------------------------------------------------------------------------------

// fem.load_step_cuts: an increment that does not converge is restarted at half its size. Griffiths
// & Lane at h 2 with the standard Q8 element and SRF 1.38 (below its FOS at this mesh, 1.4344) in one load
// step of at most 8 Newton iterations: without cuts the step does not converge (measured: |R|/|F|
// 6.5e-3 after 6, not converged after 8, exit 1); with up to 4 cuts it must converge to the full
// weight, having cut at least once (measured: 2 cuts, 3 increments, 36 iterations). A solver that
// ignored the key fails the second half.
TEST(FemLoadStepCuts, ARestartedIncrementConverges) {
  const fs::path scene = kScenes / "griffiths_lane_ex1.toml";
  const std::vector<std::string> common{"run", scene.string(), "--set", "fem.element_size = 2.0",
                                        "--set", "strength_reduction.srf = 1.38", "--set", "fem.load_steps = 1",
                                        "--set", "fem.max_iterations = 8", "--set", "fem.quadratic = 'serendipity'",
                                        "--set", "fem.volumetric_strain = 'gauss_point'"};
  const RunOutcome without = run_fem(common, kWork / "cuts" / "none");
  std::printf("no cuts: exit code %d (expected 1, not converged)\n", without.exit_code);
  EXPECT_EQ(without.exit_code, 1);
  std::vector<std::string> args = common;
  args.insert(args.end(), {"--set", "fem.load_step_cuts = 4"});
  const RunOutcome with = run_fem(args, kWork / "cuts" / "four");
  ASSERT_EQ(with.exit_code, 0) << trimmed(with.err);
  const json run = read_json(kWork / "cuts" / "four" / "summary.json").at("run");
  std::printf("4 cuts allowed: converged %d, %d cut(s), %d increments, %d Newton iterations, |R|/|F| %.2e\n",
              run.at("converged").get<bool>(), run.at("load_step_cuts").get<int>(),
              run.at("load_steps_converged").get<int>(), run.at("iterations").get<int>(),
              run.at("final_relative_residual").get<double>());
  EXPECT_TRUE(run.at("converged").get<bool>());
  EXPECT_GE(run.at("load_step_cuts").get<int>(), 1);
  EXPECT_GE(run.at("load_steps_converged").get<int>(), 2);
  EXPECT_LE(run.at("final_relative_residual").get<double>(), 1e-6);
  EXPECT_EQ(run.at("lambda_converged").get<double>(), 1.0);
}

// ---- bad input ----------------------------------------------------------------------------------

struct BadInput {
  const char* name;     // test name
  const char* command;  // fos or run
  const char* scene;    // file in SLOPE_FEM_SCENES, or in SLOPE_FEM_WORK when missing
  std::vector<std::string> overrides;
  const char* key;      // what the one line on stderr must name
};

const std::vector<BadInput> kBadInputs = {
    {"NegativeYoungsModulus", "run", "gravity_column.toml", {"material.youngs_modulus = -1.0"}, "material.youngs_modulus"},
    {"ZeroMaxIterations", "fos", "griffiths_lane_ex1.toml", {"fem.max_iterations = 0"}, "fem.max_iterations"},
    {"UnknownKey", "fos", "griffiths_lane_ex1.toml", {"fem.no_such_key = 1"}, "fem.no_such_key"},
    {"PlanMaxBelowOne", "fos", "griffiths_lane_ex1.toml", {"strength_reduction.max = 0.5"}, "strength_reduction.max"},
    {"ElementSizeTooLarge", "run", "griffiths_lane_ex1.toml", {"fem.element_size = 50.0"}, "fem.element_size"},
    {"PlaneStressPlastic", "fos", "griffiths_lane_ex1.toml", {"loading.plane = 'stress'"}, "loading.plane"},
    {"VolumetricStrainUnknown", "run", "gravity_column.toml", {"fem.volumetric_strain = 'average'"},
     "fem.volumetric_strain"},
    {"VolumetricStrainPlaneStress", "run", "gravity_column.toml",
     {"loading.plane = 'stress'", "fem.volumetric_strain = 'cell_linear'"}, "fem.volumetric_strain"},
    {"QuadraticUnknown", "run", "gravity_column.toml", {"fem.quadratic = 'cubic'"}, "fem.quadratic"},
    {"LagrangeNeedsDegreeTwo", "run", "gravity_column.toml", {"fem.degree = 1", "fem.quadratic = 'lagrange'"},
     "fem.quadratic"},
    {"LagrangeReducedIntegration", "run", "gravity_column.toml",
     {"fem.quadratic = 'lagrange'", "fem.integration = 'reduced'"}, "fem.integration"},
    {"NegativeLoadStepCuts", "run", "gravity_column.toml", {"fem.load_step_cuts = -1"}, "fem.load_step_cuts"},
    {"RefinementUnknown", "fos", "griffiths_lane_ex1.toml", {"fem.refinement = 'fine'"}, "fem.refinement"},
    {"RefinementCyclesZero", "fos", "griffiths_lane_ex1.toml", {"fem.refinement_cycles = 0"},
     "fem.refinement_cycles"},
    {"RefinementCyclesNotInteger", "fos", "griffiths_lane_ex1.toml", {"fem.refinement_cycles = 2.5"},
     "fem.refinement_cycles"},
    {"RefinementRuleUnknown", "fos", "griffiths_lane_ex1.toml", {"fem.refinement_rule = 'bulk'"},
     "fem.refinement_rule"},
    {"RefineFractionZero", "fos", "griffiths_lane_ex1.toml", {"fem.refine_fraction = 0.0"}, "fem.refine_fraction"},
    {"RefineFractionAboveOne", "fos", "griffiths_lane_ex1.toml", {"fem.refine_fraction = 1.5"},
     "fem.refine_fraction"},
    {"CoarsenFractionNegative", "fos", "griffiths_lane_ex1.toml", {"fem.coarsen_fraction = -0.1"},
     "fem.coarsen_fraction"},
    {"FractionsAboveOne", "fos", "griffiths_lane_ex1.toml", {"fem.refine_fraction = 0.7", "fem.coarsen_fraction = 0.5"},
     "fem.coarsen_fraction"},
    {"RefinementIndicatorUnknown", "fos", "griffiths_lane_ex1.toml", {"fem.refinement_indicator = 'stress'"},
     "fem.refinement_indicator"},
    {"AdaptivePaperPlan", "fos", "griffiths_lane_ex1.toml",
     {"fem.refinement = 'adaptive'", "strength_reduction.plan = 'paper'"}, "fem.refinement"},
    {"MissingSceneFile", "run", nullptr, {}, "<file>"},
};

// How GoogleTest prints a case (instead of its bytes).
void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class FemBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(FemBadInput, ExitTwoOneLineNothingWritten) {
  const BadInput& c = GetParam();
  const fs::path scene = c.scene ? kScenes / c.scene : kWork / "bad_input" / "no_such_scene.toml";
  std::vector<std::string> args{c.command, scene.string()};
  for (const std::string& s : c.overrides) {
    args.push_back("--set");
    args.push_back(s);
  }
  const fs::path out = kWork / "bad_input" / c.name;
  const RunOutcome r = run_fem(args, out);
  const std::vector<std::string> lines = non_empty_lines(r.err);
  std::printf("%s %s: exit code %d (expected 2), %zu stderr line(s): %s\n", c.command,
              c.overrides.empty() ? scene.filename().c_str() : c.overrides.front().c_str(), r.exit_code,
              lines.size(), trimmed(r.err).c_str());
  EXPECT_EQ(r.exit_code, 2);
  ASSERT_EQ(lines.size(), 1u) << "stderr = " << r.err;
  EXPECT_NE(lines[0].find(c.key), std::string::npos) << "stderr line does not name " << c.key << ": " << lines[0];
  EXPECT_FALSE(fs::exists(out)) << out << " was written";
}

INSTANTIATE_TEST_SUITE_P(Scene, FemBadInput, ::testing::ValuesIn(kBadInputs),
                         [](const ::testing::TestParamInfo<BadInput>& p) { return std::string(p.param.name); });

// A plan that cannot bracket (every SRF from the plan's minimum up fails): exit 3, a message on
// stderr naming strength_reduction.min, and fos.json holding the one run made.
TEST(FemBadInputPlan, CannotBracketExitThree) {
  const fs::path out = kWork / "bad_input" / "no_bracket";
  const RunOutcome r = run_fem({"fos", (kScenes / "griffiths_lane_ex1.toml").string(), "--set",
                                "strength_reduction.min = 1.6", "--set", "strength_reduction.max = 2.0"},
                               out);
  std::printf("plan min = 1.6: exit code %d (expected 3), stderr: %s\n", r.exit_code, trimmed(r.err).c_str());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("strength_reduction.min"), std::string::npos) << "stderr = " << r.err;

  const fs::path fos_json = out / "fos.json";
  ASSERT_TRUE(fs::exists(fos_json)) << fos_json << " not written";
  const json runs = read_json(fos_json).value("runs", json::array());
  std::printf("plan min = 1.6: fos.json holds %zu run(s) (expected 1, not converged)\n", runs.size());
  ASSERT_EQ(runs.size(), 1u);
  // The run record says "converged": false (or, in the shared fos.json schema, "verdict": "failed").
  const json& run = runs[0];
  const bool failed = run.contains("converged") ? !run["converged"].get<bool>() : run.value("verdict", "") == "failed";
  EXPECT_TRUE(failed) << run.dump();
}

}  // namespace
