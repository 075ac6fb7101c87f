// Path following of the FEM reference, fem.path = "arc_length" (GoogleTest, slope-fem run as a
// child process; docs/fem_reference.md, section Path following).
//
// - FemPath.ElasticPathReachesFullGravity: Griffiths & Lane Example 1 made elastic, h 2 m,
//   `run` at SRF 1. The path must reach lambda = 1 (signal "converged", lambda_reached 1, no
//   plastic point) and give the crest displacement of the default load steps to 1e-10 relative:
//   the problem is linear, so both end at K^-1 F_ext, each step solved by the same direct solver
//   to round-off (a Newton iteration of a linear problem lands on the solution); what differs is
//   the sum of the increments, a round-off of order cond(K) eps (measured: see the print).
// - FemPath.TrescaLimitPoint: the Tresca vertical cut (phi = 0) at its scene's h 1 m: the FOS of
//   the arc-length search agrees with the default search's to within strength_reduction.tolerance,
//   and every failed run of the arc-length search failed by a limit point (the path turned back
//   or went flat below lambda = 1), not by the iteration ceiling; lambda_max of each run printed.
// - FemPath.GriffithsLaneBothPaths: Example 1 at h 2 m by both paths: both bracket, the FOS
//   printed; every failed arc-length run names its limit point.
#include "fem_cli.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace fem_cli;

namespace {

const std::string kArc = "fem.path = \"arc_length\"";

RunOutcome slope_fem(const std::string& command, const std::string& scene, std::vector<std::string> sets,
                     const fs::path& out) {
  std::vector<std::string> args{command, (kScenes / scene).string(), "--threads", "1"};
  for (const std::string& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  return run_fem(args, out);
}

json fos(const std::string& scene, const std::vector<std::string>& sets, const std::string& tag) {
  const fs::path out = kWork / "path" / tag;
  const RunOutcome r = slope_fem("fos", scene, sets, out);
  EXPECT_EQ(r.exit_code, 0) << trimmed(r.err);
  if (r.exit_code != 0) return json();
  const json j = read_json(out / "fos.json");
  std::printf("%s: FOS %s, bracket %s, %zu SRF runs, %d Newton iterations, %.1f s wall\n", tag.c_str(),
              j.at("fos").dump().c_str(), j.at("bracket").dump().c_str(), j.at("srf_runs").get<size_t>(),
              j.at("details").at("total_newton_iterations").get<int>(), r.wall_s);
  for (const json& run : j.at("runs")) {
    std::printf("  SRF %.4f: %s, %d it", run.at("srf").get<double>(), run.at("verdict").get<std::string>().c_str(),
                run.at("iterations").get<int>());
    if (run.contains("path"))
      std::printf(", signal %s%s, lambda_max %.4f, %d path steps", run["path"]["signal"].get<std::string>().c_str(),
                  run["path"]["limit"].is_null() ? "" : (" (" + run["path"]["limit"].get<std::string>() + ")").c_str(),
                  run["path"]["lambda_max"].get<double>(), run["path"]["path_steps"].get<int>());
    std::printf("\n");
  }
  return j;
}

// Every run of an arc-length search: its signal agrees with its verdict, a failed run names a
// limit point below lambda = 1, a stable run reached lambda = 1 (or a converged point beyond).
void expect_limit_points(const json& j) {
  for (const json& run : j.at("runs")) {
    ASSERT_TRUE(run.contains("path")) << run.at("srf");
    const json& p = run.at("path");
    const std::string signal = p.at("signal").get<std::string>();
    if (run.at("failed").get<bool>()) {
      EXPECT_EQ(signal, "limit_point") << run.at("srf") << ": " << run.at("reason");
      EXPECT_LT(p.at("lambda_max").get<double>(), 1.0) << run.at("srf");
      EXPECT_EQ(run.at("reason").get<std::string>().rfind("limit point at lambda = ", 0), 0u) << run.at("reason");
    } else {
      EXPECT_EQ(signal, "converged") << run.at("srf");
      EXPECT_GE(p.at("lambda_reached").get<double>(), 1.0) << run.at("srf");
    }
  }
}

}  // namespace

TEST(FemPath, ElasticPathReachesFullGravity) {
  const std::vector<std::string> sets{"material.model = \"elastic\"", "fem.element_size = 2.0"};
  const fs::path base = kWork / "path" / "elastic_load_steps", arc = kWork / "path" / "elastic_arc_length";
  const RunOutcome a = slope_fem("run", "griffiths_lane_ex1.toml", sets, base);
  ASSERT_EQ(a.exit_code, 0) << trimmed(a.err);
  std::vector<std::string> arc_sets = sets;
  arc_sets.push_back(kArc);
  const RunOutcome b = slope_fem("run", "griffiths_lane_ex1.toml", arc_sets, arc);
  ASSERT_EQ(b.exit_code, 0) << trimmed(b.err);
  const json ja = read_json(base / "summary.json")["run"], jb = read_json(arc / "summary.json")["run"];
  ASSERT_TRUE(jb.contains("path"));
  EXPECT_EQ(jb["path"]["signal"], "converged");
  EXPECT_EQ(jb["path"]["lambda_reached"].get<double>(), 1.0);
  EXPECT_EQ(jb["plastic_gauss_points"].get<int>(), 0);
  const double ux = ja["feature_displacement"][0].get<double>(), uy = ja["feature_displacement"][1].get<double>();
  const double vx = jb["feature_displacement"][0].get<double>(), vy = jb["feature_displacement"][1].get<double>();
  const double rel = std::hypot(vx - ux, vy - uy) / std::hypot(ux, uy);
  std::printf("crest displacement: load steps (%.12e, %.12e), arc length (%.12e, %.12e), relative difference %.2e "
              "(bound 1e-10); arc length: %d path steps, %d Newton iterations\n",
              ux, uy, vx, vy, rel, jb["path"]["path_steps"].get<int>(), jb["iterations"].get<int>());
  EXPECT_LE(rel, 1e-10);
}

TEST(FemPath, TrescaLimitPoint) {
  // the structured mesh of h 1 (the scene ships adaptive refinement)
  const std::string uniform = "fem.refinement = \"uniform\"";
  const json d = fos("tresca_vertical_cut.toml", {uniform}, "tresca_load_steps");
  const json a = fos("tresca_vertical_cut.toml", {uniform, kArc}, "tresca_arc_length");
  ASSERT_FALSE(d.is_null());
  ASSERT_FALSE(a.is_null());
  ASSERT_TRUE(d.at("bracketed").get<bool>());
  ASSERT_TRUE(a.at("bracketed").get<bool>());
  const double tol = a.at("plan").at("tolerance").get<double>();
  EXPECT_LE(std::abs(a.at("fos").get<double>() - d.at("fos").get<double>()), tol + 1e-12);
  expect_limit_points(a);
}

TEST(FemPath, GriffithsLaneBothPaths) {
  const json d = fos("griffiths_lane_ex1.toml", {"fem.element_size = 2.0"}, "gl_h2_load_steps");
  const json a = fos("griffiths_lane_ex1.toml", {"fem.element_size = 2.0", kArc}, "gl_h2_arc_length");
  ASSERT_FALSE(d.is_null());
  ASSERT_FALSE(a.is_null());
  ASSERT_TRUE(d.at("bracketed").get<bool>());
  ASSERT_TRUE(a.at("bracketed").get<bool>());
  std::printf("Griffiths & Lane Example 1, h 2 m: FOS %.5f (load steps), %.5f (arc length)\n",
              d.at("fos").get<double>(), a.at("fos").get<double>());
  expect_limit_points(a);
}
