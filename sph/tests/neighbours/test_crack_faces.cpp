// The faces of a pre-crack (crack_faces.h): the segment test by hand, and on the one-crack
// slope that no neighbour pair crosses the crack's centre line, that pairs passing below its
// tip remain, and that the cut exists where the lattice has no particle inside the slot.
#include "crack_faces.h"
#include "scene.h"
#include "sph_solver.h"

#include <gtest/gtest.h>

#include <string>

namespace {

slope::Crack vertical_crack() {  // the one-crack slope's: x = 2.70, y from 2.0 down to 1.72
  slope::Crack c;
  c.a = {2.70, 2.0};
  c.b = {2.70, 1.72};
  c.width = 0.04;
  return c;
}

// Pairs of the solver's list whose reference segment crosses the crack, and pairs that pass
// within one spacing below its tip (they must remain).
struct Census {
  size_t entries = 0, crossing = 0, below_tip = 0;
};
Census census(const sph::SphSolver& s, const sph::CrackFaces& faces) {
  const sph::Particles& p = s.particles();
  const sph::VerletList& list = s.neighbour_list();
  Census c;
  for (size_t i = 0; i < p.size(); ++i)
    for (uint32_t k = list.begin(i); k < list.end(i); ++k) {
      const uint32_t j = list.neighbours()[k];
      ++c.entries;
      if (faces.separates(p.x0[i], p.y0[i], p.x0[j], p.y0[j])) ++c.crossing;
      const bool straddle = (p.x0[i] - 2.70) * (p.x0[j] - 2.70) < 0;
      const double ymid = 0.5 * (p.y0[i] + p.y0[j]);
      if (straddle && ymid < 1.72 && ymid > 1.72 - s.scene().sph.dx) ++c.below_tip;
    }
  return c;
}

}  // namespace

TEST(CrackFaces, SegmentTestByHand) {
  const sph::CrackFaces f({vertical_crack()}, 0.1);
  EXPECT_TRUE(f.separates(2.66, 1.9, 2.74, 1.9));    // straight across
  EXPECT_TRUE(f.separates(2.74, 1.9, 2.66, 1.9));    // either order
  EXPECT_TRUE(f.separates(2.66, 1.80, 2.74, 1.70));  // across, ending below the tip
  EXPECT_TRUE(f.separates(2.66, 1.72, 2.74, 1.72));  // through the tip itself
  EXPECT_FALSE(f.separates(2.66, 1.71, 2.74, 1.71)); // below the tip
  EXPECT_FALSE(f.separates(2.60, 1.9, 2.68, 1.9));   // on one side
  EXPECT_TRUE(f.separates(2.70, 1.95, 2.70, 1.60));  // along the line, overlapping
  EXPECT_FALSE(f.separates(2.70, 1.70, 2.70, 1.60)); // along the line, beyond the tip
  EXPECT_TRUE(f.near(2.75, 1.65));
  EXPECT_FALSE(f.near(2.85, 1.65));
  EXPECT_FALSE(f.near(2.70, 1.60));
}

TEST(CrackFaces, NoNeighbourPairCrossesTheCrackAtAnyResolution) {
  const sph::CrackFaces faces({vertical_crack()}, 0.0);
  // dx 0.08: no lattice point lies inside the 4 cm slot, so without the cut the slope has no
  // crack at all; dx 0.04: one column removed, whose faces 2 dx apart are within 2h = 2.4 dx.
  for (const char* dx : {"0.08", "0.04"}) {
    for (const char* model : {"kernel", "cut"}) {
      slope::Scene scene = slope::read_scene(std::string(SLOPE_SCENES) + "/slope_one_crack.toml",
                                             {std::string("sph.dx = ") + dx,
                                              std::string("sph.crack_faces = \"") + model + "\""});
      sph::SphSolver solver(scene);
      solver.setup();
      const Census c = census(solver, faces);
      const size_t cut = solver.neighbour_list().cut_entries();
      std::printf("dx %s, crack_faces %s: %zu entries, %zu crossing the crack, %zu below its tip, %zu cut\n", dx,
                  model, c.entries, c.crossing, c.below_tip, cut);
      EXPECT_GT(c.below_tip, 0u);  // the material below the tip stays whole
      if (std::string(model) == "cut") {
        EXPECT_EQ(c.crossing, 0u);
        EXPECT_GT(cut, 0u);
      } else {
        EXPECT_GT(c.crossing, 0u);  // the bridge the cut removes
        EXPECT_EQ(cut, 0u);
      }
    }
  }
}

TEST(CrackFaces, CutListIsSymmetric) {
  // Every real-real pair of the list appears in both rows (the mirrored half copies its
  // gradient from the partner entry, so a one-sided cut would read a wrong partner).
  slope::Scene scene = slope::read_scene(std::string(SLOPE_SCENES) + "/slope_one_crack.toml",
                                         {"sph.dx = 0.08", "sph.crack_faces = \"cut\""});
  sph::SphSolver solver(scene);
  solver.setup();
  const sph::Particles& p = solver.particles();
  const sph::VerletList& list = solver.neighbour_list();
  size_t checked = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != sph::Kind::real) continue;
    for (uint32_t k = list.mirror_begin(i); k < list.end(i); ++k) {
      const uint32_t j = list.neighbours()[k], q = list.partners()[k];
      ASSERT_GE(q, list.begin(j));
      ASSERT_LT(q, list.end(j));
      ASSERT_EQ(list.neighbours()[q], i);
      ++checked;
    }
  }
  EXPECT_GT(checked, p.size());
}
