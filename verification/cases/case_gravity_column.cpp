// Verification: the gravity column of the paper's section 3.2 against its exact solution.
//   sigma_yy = -rho g (H - Y),  sigma_xx = K0 sigma_yy  (K0 = nu/(1-nu) strain, nu stress)
// Figures (issue 2): with the treated boundary sigma_yy_rel_l2 <= 0.02 and
// bottom_rows_max_rel_dev <= 0.05 in plane strain and plane stress; the untreated boundary's
// bottom_rows_max_rel_dev at least 3 times the treated one (Fig. 4); the error falls with dx.
// With the kernel-gradient correction (sph.kernel_correction = "bonet_lok", issue 11): at the
// paper's dx = 0.04 m sigma_yy_rel_l2 <= 0.002 and bottom_rows_max_rel_dev <= 0.01, the error
// falls with dx with its observed order printed, untreated walls still >= 3 times worse.
#include "record.h"
#include "scene.h"
#include "scene_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>
#include <sstream>

namespace {

std::string scene_path(const std::string& name) { return std::string(SLOPE_SCENES) + "/" + name; }

// Runs a column variant once per process and caches its summary.
const nlohmann::json& column(const std::string& file, double dx, const std::string& treatment,
                             const std::string& correction = "none") {
  static std::map<std::string, nlohmann::json> cache;
  std::ostringstream key;
  key << file << " dx=" << dx << " " << treatment << " correction=" << correction;
  auto it = cache.find(key.str());
  if (it != cache.end()) return it->second;
  std::ostringstream set_dx;
  set_dx << "sph.dx = " << dx;
  const slope::Scene scene = slope::read_scene(
      scene_path(file), {set_dx.str(), "sph.boundary_treatment = \"" + treatment + "\"",
                         "sph.kernel_correction = \"" + correction + "\""});
  sph::RunOptions opt;
  opt.quiet = true;
  nlohmann::json s = sph::run_scene(scene, opt);
  std::printf("%s: %ld steps, %zu particles, %.1f s wall, %.0f ns/particle-step\n",
              key.str().c_str(), s["steps"].get<long>(), s["particles"]["real"].get<size_t>(),
              s["wall_time_s"].get<double>(), s["ns_per_particle_step"].get<double>());
  return cache.emplace(key.str(), std::move(s)).first->second;
}

double figure(const nlohmann::json& s, const char* name) { return s["verification"][name].get<double>(); }

std::string resolution(double dx) {
  std::ostringstream r;
  r << "dx = " << dx << " m";
  return r.str();
}

void check_treated(const std::string& file, const std::string& case_name) {
  const double dx = 0.04;
  const nlohmann::json& s = column(file, dx, "treated");
  ASSERT_EQ(s["status"], "completed") << s.value("message", "");
  EXPECT_EQ(s["particles"]["real"].get<size_t>(), 5000u);  // the paper's 100 x 50 particles
  const double wall = s["wall_time_s"].get<double>();
  using verification::Record;
  const std::string exact = "exact: sigma_yy = -rho g (H - y), sigma_xx = K0 sigma_yy";
  verification::expect_record(
      {case_name, "sigma_yy_rel_l2", figure(s, "sigma_yy_rel_l2"), "max", 0, 0.02, exact, resolution(dx), wall});
  verification::expect_record(
      {case_name, "sigma_xx_rel_l2", figure(s, "sigma_xx_rel_l2"), "max", 0, 0.02, exact, resolution(dx), wall});
  verification::expect_record({case_name, "bottom_rows_max_rel_dev",
                                          figure(s, "bottom_rows_max_rel_dev"), "max", 0, 0.05,
                                          exact, resolution(dx), wall});
  // Equilibrium: the column stands still (the static settlement is about 15 mm; a residual
  // speed under 1 micrometre per second is rest for any purpose here).
  verification::expect_record({case_name, "final_max_velocity",
                                          s["final"]["max_velocity"].get<double>(), "max", 0,
                                          1e-6, "equilibrium: v = 0", resolution(dx), wall});
  std::printf("bottom_rows_cv = %.3g\n", figure(s, "bottom_rows_cv"));
}

}  // namespace

TEST(GravityColumn, PlaneStrainTreatedBoundaryMatchesExactSolution) {
  check_treated("gravity_column.toml", "column_plane_strain");
}

TEST(GravityColumn, PlaneStressTreatedBoundaryMatchesExactSolution) {
  check_treated("gravity_column_plane_stress.toml", "column_plane_stress");
}

TEST(GravityColumn, UntreatedBoundaryShowsStressStratification) {
  const nlohmann::json& treated = column("gravity_column.toml", 0.04, "treated");
  const nlohmann::json& untreated = column("gravity_column.toml", 0.04, "untreated");
  ASSERT_EQ(untreated["status"], "completed");
  const double ratio =
      figure(untreated, "bottom_rows_max_rel_dev") / figure(treated, "bottom_rows_max_rel_dev");
  std::printf("bottom_rows_max_rel_dev: treated %.4f, untreated %.4f\n",
              figure(treated, "bottom_rows_max_rel_dev"), figure(untreated, "bottom_rows_max_rel_dev"));
  verification::expect_record({"column_boundary_contrast", "untreated_over_treated",
                                          ratio, "min", 3.0, 0, "paper Fig. 4A vs 4B",
                                          resolution(0.04), untreated["wall_time_s"].get<double>()});
}

TEST(GravityColumn, ErrorFallsWithResolution) {
  const double e8 = figure(column("gravity_column.toml", 0.08, "treated"), "sigma_yy_rel_l2");
  const double e4 = figure(column("gravity_column.toml", 0.04, "treated"), "sigma_yy_rel_l2");
  std::printf("sigma_yy_rel_l2: dx 0.08 -> %.5f, dx 0.04 -> %.5f, order %.2f\n", e8, e4,
              std::log2(e8 / e4));
  EXPECT_LT(e4, e8);
}

TEST(GravityColumnFull, ErrorFallsWithResolution) {
  const double e8 = figure(column("gravity_column.toml", 0.08, "treated"), "sigma_yy_rel_l2");
  const double e4 = figure(column("gravity_column.toml", 0.04, "treated"), "sigma_yy_rel_l2");
  const double e2 = figure(column("gravity_column.toml", 0.02, "treated"), "sigma_yy_rel_l2");
  std::printf("sigma_yy_rel_l2: dx 0.08 -> %.5f, 0.04 -> %.5f, 0.02 -> %.5f; orders %.2f, %.2f\n",
              e8, e4, e2, std::log2(e8 / e4), std::log2(e4 / e2));
  EXPECT_LT(e4, e8);
  EXPECT_LT(e2, e4);
  verification::expect_record({"column_resolution", "sigma_yy_rel_l2_dx0.02", e2, "max",
                                          0, 0.02, "exact", resolution(0.02), 0.0});
}

// The corrected scheme: the lattice gradient moment is exact, so the interior offset of the
// uncorrected scheme (-0.9908 instead of -1) is gone; with the wall density following the
// material (boundary.h) the row oscillation at the base is gone too.
void check_corrected(const std::vector<double>& dxs) {
  std::vector<double> e;
  for (double dx : dxs) e.push_back(figure(column("gravity_column.toml", dx, "treated", "bonet_lok"), "sigma_yy_rel_l2"));
  for (size_t k = 0; k < dxs.size(); ++k) {
    std::printf("bonet_lok sigma_yy_rel_l2: dx %.2f -> %.5f", dxs[k], e[k]);
    if (k > 0) {
      std::printf(" (observed order %.2f)", std::log(e[k - 1] / e[k]) / std::log(dxs[k - 1] / dxs[k]));
      EXPECT_LT(e[k], e[k - 1]);
    }
    std::printf("\n");
  }
}

TEST(GravityColumn, CorrectedKernelMeetsTheAccuracyGoal) {
  const double dx = 0.04;
  const nlohmann::json& s = column("gravity_column.toml", dx, "treated", "bonet_lok");
  ASSERT_EQ(s["status"], "completed") << s.value("message", "");
  const double wall = s["wall_time_s"].get<double>();
  const std::string exact = "exact: sigma_yy = -rho g (H - y), sigma_xx = K0 sigma_yy";
  verification::expect_record({"column_bonet_lok", "sigma_yy_rel_l2", figure(s, "sigma_yy_rel_l2"), "max", 0,
                               0.002, exact, resolution(dx), wall});
  verification::expect_record({"column_bonet_lok", "bottom_rows_max_rel_dev", figure(s, "bottom_rows_max_rel_dev"),
                               "max", 0, 0.01, exact, resolution(dx), wall});
  verification::expect_record({"column_bonet_lok", "final_max_velocity", s["final"]["max_velocity"].get<double>(),
                               "max", 0, 1e-6, "equilibrium: v = 0", resolution(dx), wall});
  const nlohmann::json& untreated = column("gravity_column.toml", dx, "untreated", "bonet_lok");
  ASSERT_EQ(untreated["status"], "completed");
  verification::expect_record({"column_bonet_lok_boundary_contrast", "untreated_over_treated",
                               figure(untreated, "bottom_rows_max_rel_dev") / figure(s, "bottom_rows_max_rel_dev"),
                               "min", 3.0, 0, "paper Fig. 4A vs 4B", resolution(dx),
                               untreated["wall_time_s"].get<double>()});
  check_corrected({0.08, 0.04});
}

TEST(GravityColumnFull, CorrectedKernelErrorFallsWithResolution) { check_corrected({0.08, 0.04, 0.02}); }
