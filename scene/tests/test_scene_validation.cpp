// Scene validation rules of docs/input_validation.md: finite numbers, ranges checked before an
// integer is narrowed, simple polygons, the particle ceiling and the no-particle check. Each bad
// value is rejected with a SceneError naming the key; valid neighbours of each rule still pass.
#include "scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace {

const std::string kScene = std::string(SLOPE_SCENES) + "/griffiths_lane_ex1.toml";

std::string rejected_key(const std::vector<std::string>& overrides, const std::string& path = kScene) {
  try {
    slope::read_scene(path, overrides);
  } catch (const slope::SceneError& e) {
    return e.key();
  }
  return "(accepted)";
}

}  // namespace

TEST(SceneValidation, NonFiniteNumbersAreRejected) {
  EXPECT_EQ(rejected_key({"sph.end_time = inf"}), "sph.end_time");
  EXPECT_EQ(rejected_key({"sph.geostatic_time = inf"}), "sph.geostatic_time");
  EXPECT_EQ(rejected_key({"material.youngs_modulus = inf"}), "material.youngs_modulus");
  EXPECT_EQ(rejected_key({"loading.gravity = [nan, -10.0]"}), "loading.gravity");
  EXPECT_EQ(rejected_key({"strength_reduction.srf = inf"}), "strength_reduction.srf");
  EXPECT_EQ(rejected_key({"geometry.polygon = [[0.0, 0.0], [32.0, 0.0], [12.0, nan], [0.0, 10.0]]"}),
            "geometry.polygon");
}

TEST(SceneValidation, IntegersAreRangeCheckedBeforeNarrowing) {
  EXPECT_EQ(rejected_key({"sph.progress_every = 4294967297"}), "sph.progress_every");
  EXPECT_EQ(rejected_key({"fem.degree = 4294967298"}), "fem.degree");
  EXPECT_EQ(rejected_key({"fem.load_steps = 0"}), "fem.load_steps");
  EXPECT_EQ(slope::read_scene(kScene, {"sph.progress_every = 2147483647"}).sph.progress_every, 2147483647);
}

TEST(SceneValidation, PolygonMustBeSimple) {
  EXPECT_EQ(rejected_key({"geometry.polygon = [[0.0, 0.0], [32.0, 0.0], [0.0, 10.0], [12.0, 10.0]]"}),
            "geometry.polygon");  // a bow tie
  EXPECT_EQ(rejected_key({"geometry.polygon = [[0.0, 0.0], [32.0, 0.0], [12.0, 10.0], [0.0, 10.0], [0.0, 0.0]]"}),
            "geometry.polygon");  // closed by repeating the first vertex
  EXPECT_EQ(rejected_key({"geometry.polygon = [[0.0, 0.0], [32.0, 0.0], [16.0, 0.0], [12.0, 10.0], [0.0, 10.0]]"}),
            "geometry.polygon");  // folds back along the base
  // Valid neighbours: a vertex in the middle of an edge (collinear), a concave L shape.
  EXPECT_EQ(slope::read_scene(kScene, {"wall = []", "geometry.polygon = [[0.0, 0.0], [16.0, 0.0], [32.0, 0.0], [12.0, 10.0], "
                                       "[0.0, 10.0]]"})
                .polygon.size(),
            5u);
  EXPECT_EQ(slope::read_scene(kScene, {"wall = []", "geometry.feature_point = [2.0, 10.0]",
                                       "geometry.polygon = [[0.0, 0.0], [32.0, 0.0], [32.0, 4.0], [2.0, 4.0], "
                                       "[2.0, 10.0], [0.0, 10.0]]"})
                .polygon.size(),
            6u);
}

TEST(SceneValidation, ParticleCeilingAndEmptyLattice) {
  EXPECT_EQ(rejected_key({"sph.dx = 1e-5"}), "sph.dx");
  // dx = 0.01 (about 2.2e6 particles) passes by default and is refused below a lowered ceiling.
  EXPECT_EQ(rejected_key({"sph.dx = 0.01", "sph.max_particles = 1e3"}), "sph.dx");
  EXPECT_NO_THROW(slope::read_scene(kScene, {"sph.dx = 0.01"}));
  // A sliver thinner than dx holds no particle.
  EXPECT_EQ(rejected_key({"wall = []", "geometry.polygon = [[0.0, 0.0], [32.0, 10.0], [31.95, 10.0]]",
                          "geometry.feature_point = [32.0, 10.0]"}),
            "sph.dx");
}

TEST(SceneValidation, SceneFileMustBeARegularFile) {
  EXPECT_EQ(rejected_key({}, std::filesystem::temp_directory_path().string()), "<file>");
  EXPECT_EQ(rejected_key({}, "/dev/zero"), "<file>");
}
