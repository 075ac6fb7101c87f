// Scene module: the shipped scenes parse, and every kind of bad input is rejected with a
// SceneError naming the key.
#include "scene.h"
#include "strength.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace {

std::string scenes(const std::string& f) { return std::string(SLOPE_SCENES) + "/" + f; }

// Expects read_scene to fail with a message naming `key`.
void expect_rejected(const std::vector<std::string>& overrides, const std::string& key,
                     const std::string& file = "gravity_column.toml") {
  try {
    slope::read_scene(scenes(file), overrides);
    ADD_FAILURE() << "accepted: " << (overrides.empty() ? "" : overrides.front());
  } catch (const slope::SceneError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
}

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace

TEST(Scene, GravityColumnParses) {
  const slope::Scene s = slope::read_scene(scenes("gravity_column.toml"));
  EXPECT_EQ(s.name, "gravity_column");
  EXPECT_EQ(s.polygon.size(), 4u);
  EXPECT_EQ(s.walls.size(), 3u);
  EXPECT_DOUBLE_EQ(s.material.density, 1850.0);
  EXPECT_DOUBLE_EQ(s.sph.dx, 0.04);
  EXPECT_DOUBLE_EQ(s.height(), 2.0);
  EXPECT_EQ(s.verification, slope::VerificationCase::gravity_column);
  const slope::Scene o = slope::read_scene(scenes("gravity_column.toml"), {"sph.dx = 0.08"});
  EXPECT_DOUBLE_EQ(o.sph.dx, 0.08);
}

TEST(Scene, RodColumnIsAGranularCollapse) {
  const slope::Scene s = slope::read_scene(std::string(SLOPE_SCENES) + "/../validation/scenes/rod_column_a05.toml");
  EXPECT_EQ(s.verification, slope::VerificationCase::granular_collapse);
  EXPECT_EQ(s.walls.size(), 2u);
  EXPECT_EQ(s.walls[1].type, slope::WallType::free_slip);
  EXPECT_DOUBLE_EQ(s.material.friction_angle, 19.8);
  EXPECT_DOUBLE_EQ(s.height(), 0.1);
}

// The FEM element a scene gets when it names none: Q9/P1 in plane strain with degree 2 and full
// integration, Q8 with the Gauss-point dilatation otherwise, and Q8 with reduced integration in
// plane strain when a material dilates (psi > 0); a named key overrides only itself, and a
// dilatant scene that names any of the three keys keeps the others' non-dilatant defaults.
TEST(Scene, FemDefaultElement) {
  using slope::FemIntegration;
  using slope::FemQuadratic;
  using slope::FemVolumetricStrain;
  struct Case {
    const char* file;
    std::vector<std::string> overrides;
    FemQuadratic quadratic;
    FemVolumetricStrain volumetric;
    FemIntegration integration;
  };
  const auto full = FemIntegration::full, reduced = FemIntegration::reduced;
  const std::vector<Case> cases = {
      {"gravity_column.toml", {}, FemQuadratic::lagrange, FemVolumetricStrain::cell_linear, full},
      {"gravity_column_plane_stress.toml", {}, FemQuadratic::serendipity, FemVolumetricStrain::gauss_point, full},
      {"gravity_column.toml", {"fem.integration = \"reduced\""}, FemQuadratic::serendipity,
       FemVolumetricStrain::gauss_point, reduced},
      {"gravity_column.toml", {"fem.degree = 1"}, FemQuadratic::serendipity, FemVolumetricStrain::gauss_point, full},
      {"gravity_column.toml", {"fem.quadratic = \"serendipity\""}, FemQuadratic::serendipity,
       FemVolumetricStrain::cell_linear, full},
      {"gravity_column.toml", {"fem.volumetric_strain = \"gauss_point\""}, FemQuadratic::lagrange,
       FemVolumetricStrain::gauss_point, full},
      {"associated_vertical_cut_phi30.toml", {}, FemQuadratic::serendipity, FemVolumetricStrain::gauss_point,
       reduced},
      {"associated_vertical_cut_phi30.toml", {"fem.integration = \"full\""}, FemQuadratic::lagrange,
       FemVolumetricStrain::cell_linear, full},
      {"associated_vertical_cut_phi30.toml", {"fem.quadratic = \"lagrange\""}, FemQuadratic::lagrange,
       FemVolumetricStrain::cell_linear, full},
      {"associated_vertical_cut_phi30.toml", {"material.dilatancy_angle = 0.0"}, FemQuadratic::lagrange,
       FemVolumetricStrain::cell_linear, full}};
  for (const Case& c : cases) {
    const slope::FemSettings f = slope::read_scene(scenes(c.file), c.overrides).fem;
    const std::string what = std::string(c.file) + (c.overrides.empty() ? "" : " " + c.overrides.front());
    EXPECT_EQ(f.quadratic, c.quadratic) << what;
    EXPECT_EQ(f.volumetric_strain, c.volumetric) << what;
    EXPECT_EQ(f.integration, c.integration) << what;
  }
}

TEST(Scene, RejectsEachKindOfBadInput) {
  expect_rejected({"material.youngs_modulus = -5.0"}, "material.youngs_modulus");
  expect_rejected({"material.poisson_ratio = 0.5"}, "material.poisson_ratio");
  expect_rejected({"material.density = 0"}, "material.density");
  expect_rejected({"material.stiffness = 3.0"}, "material.stiffness");
  expect_rejected({"sph.kernel = \"gaussian\""}, "sph.kernel");
  expect_rejected({"sph.dx = \"fine\""}, "sph.dx");
  expect_rejected({"sph.dx = 3.0"}, "sph.dx");
  expect_rejected({"sph.cfl = 2.0"}, "sph.cfl");
  expect_rejected({"solver = 1"}, "solver");
  expect_rejected({"crack = [{from = [1.0, 1.0], to = [1.0, 2.5], width = 0.04}]"}, "crack[0]");
  expect_rejected({"crack = [{from = [1.0, 1.0], to = [1.0, 1.5], width = 0.0}]"}, "crack[0].width");
  expect_rejected({"wall = [{type = \"fixed\", from = [1.0, 1.0], to = [2.0, 1.0]}]"}, "wall[0]");
  expect_rejected({"strength_reduction = {min = 2.0, max = 1.0}"}, "strength_reduction.max");
  expect_rejected({"strength_reduction = {srf = -1.0}"}, "strength_reduction.srf");
  expect_rejected({"geometry.feature_point = [10.0, 10.0]"}, "geometry.feature_point");
  expect_rejected({"material.dilatancy_angle = 40.0"}, "material.dilatancy_angle");
}

TEST(Scene, RejectsMissingKeysAndMalformedFiles) {
  const std::string missing = write_temp("slope_missing.toml",
                                         "[scene]\nname = \"x\"\n[geometry]\n"
                                         "polygon = [[0,0],[1,0],[1,1]]\n[material]\n"
                                         "density = 1.0\npoisson_ratio = 0.2\n[sph]\ndx = 0.1\n");
  try {
    slope::read_scene(missing);
    ADD_FAILURE();
  } catch (const slope::SceneError& e) {
    EXPECT_EQ(e.key(), "material.youngs_modulus");
  }
  const std::string malformed = write_temp("slope_malformed.toml", "[scene\nname = 1\n");
  EXPECT_THROW(slope::read_scene(malformed), slope::SceneError);
}

TEST(Scene, PointInMaterialExcludesCracks) {
  slope::Scene s = slope::read_scene(
      scenes("gravity_column.toml"),
      {"crack = [{from = [2.0, 2.0], to = [2.0, 1.72], width = 0.04}]"});
  EXPECT_FALSE(slope::point_in_material(s, {2.0, 1.9}));
  EXPECT_TRUE(slope::point_in_material(s, {2.03, 1.9}));
  EXPECT_TRUE(slope::point_in_material(s, {2.0, 1.70}));
  EXPECT_FALSE(slope::point_in_material(s, {4.1, 1.0}));
}

TEST(Strength, FitsAndReduction) {
  slope::Material m;
  m.cohesion = 20e3;
  m.friction_angle = 25.0;
  const double t = std::tan(25.0 * M_PI / 180.0), d = std::sqrt(9 + 12 * t * t);
  const auto k = slope::drucker_prager_constants(m);
  EXPECT_NEAR(k.alpha_phi, t / d, 1e-15);
  EXPECT_NEAR(k.k_c, 3 * 20e3 / d, 1e-9);
  const auto r = slope::drucker_prager_constants(m, 2.0);
  const double t2 = t / 2, d2 = std::sqrt(9 + 12 * t2 * t2);
  EXPECT_NEAR(r.alpha_phi, t2 / d2, 1e-15);
  EXPECT_NEAR(r.k_c, 3 * 10e3 / d2, 1e-9);
  m.fit = slope::MohrCoulombFit::plane_strain_psi0;
  const auto p = slope::drucker_prager_constants(m);
  EXPECT_NEAR(p.alpha_phi, std::sin(25.0 * M_PI / 180.0) / 3.0, 1e-15);
  EXPECT_NEAR(p.k_c, 20e3 * std::cos(25.0 * M_PI / 180.0), 1e-9);
}
