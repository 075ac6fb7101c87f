// Verification: the paper's cracked-slope collapses (sections 4.1 and 4.3, Figs. 6 and 9).
//
// The slopes run strength-reduced beyond their factor of safety (the scenes say why); the
// failure path is extracted from the accumulated plastic strain
// (sph/src/analyses/failure_path.h) and its events must come in the paper's order:
//   one crack:    a band links the crack tip and the toe, then the block separates;
//   three cracks: crack 1 links crack 2, crack 3 reaches the top surface, the block separates.
// Quick: dx = 0.08 m, up to the separation. Full: dx = 0.04 m over the whole run, and the
// stability stress test (10 times the collapse duration at dx = 0.16 m, three variants).
#include "record.h"
#include "scene.h"
#include "scene_run.h"
#include "sph_solver.h"

#include <gtest/gtest.h>

#include <sstream>

namespace {

std::string scene_path(const std::string& name) { return std::string(SLOPE_SCENES) + "/" + name; }

nlohmann::json run(const std::string& file, std::vector<std::string> overrides) {
  const slope::Scene scene = slope::read_scene(scene_path(file), overrides);
  sph::RunOptions opt;
  opt.quiet = true;
  nlohmann::json s = sph::run_scene(scene, opt);
  std::printf("%s:", file.c_str());
  for (const auto& o : overrides) std::printf(" [%s]", o.c_str());
  std::printf(" %s, %ld steps, %zu particles, %.1f s wall\n", s["status"].get<std::string>().c_str(),
              s["steps"].get<long>(), s["particles"]["real"].get<size_t>(), s["wall_time_s"].get<double>());
  if (s.contains("failure"))
    for (const auto& [k, v] : s["failure"]["events"].items()) std::printf("  event %-32s t = %.3f s\n", k.c_str(), v.get<double>());
  return s;
}

double event(const nlohmann::json& s, const std::string& name) {
  const auto& e = s["failure"]["events"];
  return e.contains(name) ? e[name].get<double>() : INFINITY;
}

void record_event(const std::string& case_name, const nlohmann::json& s, const std::string& name,
                  double dx) {
  std::ostringstream res;
  res << "dx = " << dx << " m, SRF = " << s["settings"]["srf"].get<double>();
  // The event must happen within the simulated time (an event that never happens is infinite
  // and fails, in the record and in the test).
  verification::expect_record({case_name, name, event(s, name), "max", 0.0,
                              s["simulated_time"].get<double>(),
                              "paper Fig. 6/9 sequence (event happens)", res.str(),
                              s["wall_time_s"].get<double>()});
}

void check_one_crack(double dx, const std::string& end_time, const std::string& case_name) {
  std::ostringstream d;
  d << "sph.dx = " << dx;
  const nlohmann::json s = run("slope_one_crack.toml", {d.str(), "sph.end_time = " + end_time});
  ASSERT_EQ(s["status"], "completed") << s.value("message", "");
  const double link = event(s, "band_links_crack_tip_and_toe");
  const double sep = event(s, "block_separates");
  record_event(case_name, s, "band_links_crack_tip_and_toe", dx);
  record_event(case_name, s, "block_separates", dx);
  EXPECT_LT(link, INFINITY) << "no band linked the crack tip and the toe";
  EXPECT_LE(link, sep) << "the block separated before the band linked tip and toe";
  ASSERT_FALSE(s["failure"]["bands"].empty());
  EXPECT_GE(s["failure"]["bands"][0]["centreline"].size(), 3u);
}

void check_three_cracks(double dx, const std::string& end_time, const std::string& case_name) {
  std::ostringstream d;
  d << "sph.dx = " << dx;
  const nlohmann::json s = run("slope_three_cracks.toml", {d.str(), "sph.end_time = " + end_time});
  ASSERT_EQ(s["status"], "completed") << s.value("message", "");
  const double l12 = event(s, "crack_1_links_crack_2");
  const double top = event(s, "crack_3_reaches_top_surface");
  const double sep = event(s, "block_separates");
  for (const char* e : {"crack_1_links_crack_2", "crack_3_reaches_top_surface", "block_separates"})
    record_event(case_name, s, e, dx);
  EXPECT_LT(sep, INFINITY);
  // The paper's order: crack 1 links crack 2, then crack 3 runs to the top, then separation.
  EXPECT_LE(l12, top);
  EXPECT_LE(top, sep);
}

// The potential energy the slope can release at most, m g H: the weight of its rock (the real
// particles' mass at this resolution) times the slope's height, J per m of thickness.
double potential_energy_bound(const std::string& file, const std::string& dx) {
  const slope::Scene scene = slope::read_scene(scene_path(file), {dx});
  sph::SphSolver solver(scene);
  solver.setup();
  const sph::Particles& p = solver.particles();
  double mass = 0.0;
  for (size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sph::Kind::real) mass += p.mass[i];
  return mass * std::hypot(scene.gravity[0], scene.gravity[1]) * scene.height();
}

}  // namespace

TEST(SlopeScenes, OneCrackSlopeHasThePapersParticleCount) {
  const slope::Scene scene = slope::read_scene(scene_path("slope_one_crack.toml"));
  sph::SphSolver solver(scene);
  solver.setup();
  std::printf("one crack at dx = 0.04: %zu real particles (paper: 4368), %zu dummy\n",
              solver.real_count(), solver.dummy_count());
  EXPECT_EQ(solver.real_count(), 4368u);
  const slope::Scene three = slope::read_scene(scene_path("slope_three_cracks.toml"));
  sph::SphSolver s3(three);
  s3.setup();
  std::printf("three cracks at dx = 0.04: %zu real particles\n", s3.real_count());
  EXPECT_LT(s3.real_count(), 4375u);  // the cracks remove particles
}

TEST(SlopeCollapse, OneCrackFailurePathAtCoarseResolution) {
  check_one_crack(0.08, "1.2", "one_crack_dx0.08");
}

TEST(SlopeCollapse, ThreeCrackSequenceAtCoarseResolution) {
  check_three_cracks(0.08, "1.2", "three_cracks_dx0.08");
}

TEST(SlopeCollapseFull, OneCrackAtPaperResolution) { check_one_crack(0.04, "6.0", "one_crack_dx0.04"); }

TEST(SlopeCollapseFull, ThreeCracksAtPaperResolution) {
  check_three_cracks(0.04, "6.0", "three_cracks_dx0.04");
}

// Stability stress test: 10 times the collapse duration (the scenes' 6 s) at dx = 0.16 m,
// with the defaults, without the plastic factor and with the Wendland kernel. The run must
// complete (no NaN, no particle leaving the domain), the kinetic energy never exceed the
// potential energy the slope can release, and the run end at rest.
TEST(SlopeCollapseFull, StabilityStressTest) {
  for (const std::string variant : {"sph.plastic_factor = true", "sph.plastic_factor = false",
                                    "sph.kernel = \"wendland_c2\""}) {
    for (const std::string file : {"slope_one_crack.toml", "slope_three_cracks.toml"}) {
      const nlohmann::json s =
          run(file, {"sph.dx = 0.16", "sph.end_time = 60.0", "sph.output_interval = 0.0", variant});
      EXPECT_EQ(s["status"], "completed") << file << " " << variant << ": " << s.value("message", "");
      const double bound = potential_energy_bound(file, "sph.dx = 0.16");
      const double peak = s["failure"]["peak_kinetic_energy"].get<double>();
      const double final_e = s["final"]["kinetic_energy"].get<double>();
      verification::expect_record({"stability " + file + " " + variant, "peak_kinetic_energy", peak,
                                  "max", 0, bound, "m g H of the slope", "dx = 0.16 m", s["wall_time_s"].get<double>()});
      verification::expect_record({"stability " + file + " " + variant,
                                              "final_over_peak_kinetic_energy", final_e / std::max(peak, 1e-30),
                                              "max", 0, 0.01, "at rest", "dx = 0.16 m", 0.0});
    }
  }
}
