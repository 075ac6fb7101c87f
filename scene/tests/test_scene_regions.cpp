// Materials by region (docs/scenes.md): the one-table form [material] is one region over the
// domain; [[material]] and [[region]] tables give several, as polygons or bands between
// polylines, which must cover the domain without overlap. Points are classified by hand.
#include "scene.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

const std::string kScene = std::string(SLOPE_SCENES) + "/griffiths_lane_ex1.toml";

// Two materials over the Griffiths & Lane slope (x 0..32, y 0..10): a foundation below y = 4 and
// the slope above it, or the regions `regions` gives.
slope::Scene two_layers(const std::string& regions =
                            "region = [{name = 'slope', material = 'upper', bottom = [[0.0, 4.0], [32.0, 4.0]]}, "
                            "{name = 'foundation', material = 'lower', top = [[0.0, 4.0], [32.0, 4.0]]}]") {
  return slope::read_scene(
      kScene, {"material = [{name = 'upper', model = 'drucker_prager', density = 2000.0, youngs_modulus = 1.0e8, "
               "poisson_ratio = 0.3, cohesion = 1.0e4, friction_angle = 20.0}, {name = 'lower', model = "
               "'elastic', density = 2500.0, youngs_modulus = 2.0e8, poisson_ratio = 0.25}]",
               regions});
}

}  // namespace

TEST(SceneRegions, OneTableIsOneRegionOverTheDomain) {
  const slope::Scene s = slope::read_scene(kScene);
  ASSERT_EQ(s.materials.size(), 1u);
  ASSERT_EQ(s.regions.size(), 1u);
  EXPECT_FALSE(s.layered());
  EXPECT_EQ(s.materials[0].name, "material");
  EXPECT_DOUBLE_EQ(s.materials[0].cohesion, s.material.cohesion);
  EXPECT_EQ(s.material_at({5.0, 5.0}), 0);
  EXPECT_EQ(s.material_at({-100.0, -100.0}), 0);  // outside the domain too
}

TEST(SceneRegions, BandsSplitTheDomainAtTheirPolyline) {
  const slope::Scene s = two_layers();
  ASSERT_TRUE(s.layered());
  EXPECT_EQ(s.material.name, "upper");  // the reference material is the first
  EXPECT_EQ(s.materials[1].model, slope::MaterialModel::elastic);
  EXPECT_DOUBLE_EQ(s.materials[1].density, 2500.0);
  EXPECT_EQ(s.regions[0].name, "slope");
  EXPECT_EQ(s.material_at({5.0, 4.5}), 0);
  EXPECT_EQ(s.material_at({5.0, 3.5}), 1);
  // Half-open bands: a point on the shared polyline belongs to the band above it alone.
  EXPECT_TRUE(s.regions[0].contains({5.0, 4.0}));
  EXPECT_FALSE(s.regions[1].contains({5.0, 4.0}));
  // Below the base (a wall's dummy particle): the foundation's band holds it.
  EXPECT_EQ(s.material_at({5.0, -0.3}), 1);
}

TEST(SceneRegions, PolygonsAndSlopingBands) {
  // A foundation polygon under a sloping interface from (0, 2) to (32, 6).
  const slope::Scene s = two_layers(
      "region = [{material = 'lower', polygon = [[0.0, 0.0], [32.0, 0.0], [24.0, 4.0], [0.0, 2.0]]}, "
      "{material = 'upper', bottom = [[0.0, 2.0], [24.0, 4.0], [32.0, 4.0]]}]");
  EXPECT_EQ(s.material_at({12.0, 2.9}), 1);  // the interface is at y = 3 at x = 12
  EXPECT_EQ(s.material_at({12.0, 3.1}), 0);
  EXPECT_EQ(s.material_at({0.1, 1.0}), 1);
  EXPECT_EQ(s.regions[1].name, "region 2");
  // A point outside every region takes the nearest one's material.
  EXPECT_EQ(s.material_at({12.0, -0.5}), 1);
}

TEST(SceneRegions, OneNamedMaterialNeedsNoRegion) {
  const slope::Scene s = slope::read_scene(
      kScene, {"material = [{name = 'clay', model = 'elastic', density = 2000.0, youngs_modulus = 1.0e8, "
               "poisson_ratio = 0.3}]"});
  EXPECT_FALSE(s.layered());
  EXPECT_EQ(s.material.name, "clay");
  EXPECT_EQ(s.regions.size(), 1u);
}

TEST(SceneRegions, BadRegionsNameTheirKey) {
  auto key = [](const std::string& regions) {
    try {
      two_layers(regions);
    } catch (const slope::SceneError& e) {
      return e.key();
    }
    return std::string("(accepted)");
  };
  // Overlap, gap, unknown material, outside the domain, a band short of the domain's width, a
  // polyline going back, a region with two shapes or none.
  EXPECT_EQ(key("region = [{material = 'upper', bottom = [[0.0, 4.0], [32.0, 4.0]]}, "
                "{material = 'lower', top = [[0.0, 5.0], [32.0, 5.0]]}]"), "region[1]");
  EXPECT_EQ(key("region = [{material = 'upper', bottom = [[0.0, 5.0], [32.0, 5.0]]}, "
                "{material = 'lower', top = [[0.0, 4.0], [32.0, 4.0]]}]"), "region");
  EXPECT_EQ(key("region = [{material = 'upper', bottom = [[0.0, 4.0], [32.0, 4.0]]}, "
                "{material = 'clay', top = [[0.0, 4.0], [32.0, 4.0]]}]"), "region[1].material");
  EXPECT_EQ(key("region = [{material = 'upper', polygon = [[0.0, 4.0], [40.0, 4.0], [0.0, 10.0]]}, "
                "{material = 'lower', top = [[0.0, 4.0], [32.0, 4.0]]}]"), "region[0].polygon");
  EXPECT_EQ(key("region = [{material = 'upper', bottom = [[1.0, 4.0], [32.0, 4.0]]}, "
                "{material = 'lower', top = [[0.0, 4.0], [32.0, 4.0]]}]"), "region[0].bottom");
  EXPECT_EQ(key("region = [{material = 'upper', bottom = [[0.0, 4.0], [20.0, 4.0], [10.0, 4.0], [32.0, 4.0]]}, "
                "{material = 'lower', top = [[0.0, 4.0], [32.0, 4.0]]}]"), "region[0].bottom");
  EXPECT_EQ(key("region = [{material = 'upper', bottom = [[0.0, 4.0], [32.0, 4.0]], "
                "polygon = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]}, {material = 'lower', top = [[0.0, 4.0], [32.0, 4.0]]}]"),
            "region[0].polygon");
  EXPECT_EQ(key("region = [{material = 'upper'}, {material = 'lower', top = [[0.0, 4.0], [32.0, 4.0]]}]"),
            "region[0].polygon");
  EXPECT_EQ(key("region = [{material = 'upper', bottom = [[0.0, 4.0], [32.0, 4.0]], colour = 'red'}, "
                "{material = 'lower', top = [[0.0, 4.0], [32.0, 4.0]]}]"), "region[0].colour");
  // A region covering no part of the domain (a band above its top), and one of zero area.
  EXPECT_EQ(key("region = [{material = 'upper', bottom = [[0.0, 4.0], [32.0, 4.0]]}, "
                "{material = 'lower', top = [[0.0, 4.0], [32.0, 4.0]]}, {material = 'lower', bottom = "
                "[[0.0, 11.0], [32.0, 11.0]]}]"), "region[2]");
  EXPECT_EQ(key("region = [{material = 'upper', bottom = [[0.0, 4.0], [32.0, 4.0]]}, "
                "{material = 'lower', top = [[0.0, 4.0], [32.0, 4.0]]}, {material = 'lower', polygon = "
                "[[0.0, 10.0], [1.0, 10.0], [0.0, 10.0000000001]]}]"), "region[2].polygon");
}
