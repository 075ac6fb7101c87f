// Tests of the limit-equilibrium cross-check (Bishop simplified + circle search). Every test
// prints the figures it measures; docs/lem.md tabulates them.
#include "bishop.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

constexpr double kPi = 3.14159265358979323846;
double rad(double d) { return d * kPi / 180.0; }

// Writes a scene file into the test's temporary directory and returns its path.
std::string write_scene(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "slope_lem_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / (name + ".toml");
  std::ofstream(path) << text;
  return path.string();
}

// A minimal valid scene: polygon, material, gravity, optional cracks.
std::string scene_text(const std::string& name, const std::string& polygon, double density, double c, double phi,
                       double g, const std::string& extra = "") {
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "[scene]\nname = \"%s\"\n[geometry]\npolygon = %s\n[loading]\ngravity = [0.0, %.6g]\n"
                "[material]\nmodel = \"drucker_prager\"\ndensity = %.6g\nyoungs_modulus = 1.0e8\n"
                "poisson_ratio = 0.3\ncohesion = %.6g\nfriction_angle = %.6g\n[sph]\ndx = 0.04\n%s",
                name.c_str(), polygon.c_str(), -g, density, c, phi, extra.c_str());
  return buf;
}

// Griffiths & Lane (1999) Example 1: H = 10 m, 2:1 face, depth factor 1 (rigid base at toe level),
// c = 10 kPa, phi = 20 deg, gamma = 20 kN/m^3 (c / (gamma H) = 0.05).
const char* kGriffithsLanePolygon = "[[0.0, 0.0], [32.0, 0.0], [12.0, 10.0], [0.0, 10.0]]";

double max_depth_below_surface(const lem::Slope& s, const lem::Evaluation& e) {
  double d = 0;
  for (const lem::Slice& sl : e.slices) d = std::max(d, s.surface(0.5 * (sl.x_left + sl.x_right)) - sl.y_base);
  return d;
}

void print_result(const char* label, const lem::SearchResult& r, double ms) {
  std::printf("%s: FOS = %.4f, centre (%.3f, %.3f), R = %.3f, entry (%.3f, %.3f), exit (%.3f, %.3f), "
              "%d evaluations, %.1f ms\n",
              label, r.fos, r.circle.centre[0], r.circle.centre[1], r.circle.radius, r.critical.entry[0],
              r.critical.entry[1], r.critical.exit[0], r.critical.exit[1], r.evaluations, ms);
}

lem::SearchResult timed_search(const lem::Slope& s, const char* label, const lem::SearchOptions& o = {},
                               double srf = 1.0) {
  const auto t0 = std::chrono::steady_clock::now();
  lem::SearchResult r = lem::search(s, o, srf);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  // Printed, not asserted: a test must not fail because the machine is slow (or instrumented);
  // the search's speed is a benchmark's business.
  print_result(label, r, ms);
  return r;
}

}  // namespace

TEST(LemGeometry, EnvelopesOfPolygon) {
  // G&L Example 1: crest at y = 10 for x in [0, 12], face down to the toe (32, 0); base y = 0.
  const lem::Slope s = lem::make_slope({{0, 0}, {32, 0}, {12, 10}, {0, 10}}, 2e4, 1e4, 20);
  EXPECT_DOUBLE_EQ(s.surface(6.0), 10.0);
  EXPECT_DOUBLE_EQ(s.surface(22.0), 5.0);
  EXPECT_DOUBLE_EQ(s.surface(32.0), 0.0);
  EXPECT_DOUBLE_EQ(s.base(20.0), 0.0);
  // A step (vertical edge at x = 2) and a clockwise polygon: the envelope has a jump.
  const lem::Slope t = lem::make_slope({{0, 0}, {0, 3}, {2, 3}, {2, 1}, {5, 1}, {5, 0}}, 1, 1, 1);
  EXPECT_DOUBLE_EQ(t.surface(1.0), 3.0);
  EXPECT_DOUBLE_EQ(t.surface(3.0), 1.0);
  EXPECT_DOUBLE_EQ(t.surface(2.0, true), 3.0);
  EXPECT_DOUBLE_EQ(t.surface(2.0, false), 1.0);
}

TEST(LemGeometry, CrackSlotIntersections) {
  // Vertical slot 0.04 m wide around x = 1, from y = 2 down to 1.72.
  const slope::Crack c{{1.0, 2.0}, {1.0, 1.72}, 0.04, "c"};
  EXPECT_NEAR(lem::vertical_length_in_crack(c, 1.01, 0.0, 3.0), 0.28, 1e-12);
  EXPECT_NEAR(lem::vertical_length_in_crack(c, 1.01, 1.8, 3.0), 0.20, 1e-12);
  EXPECT_EQ(lem::vertical_length_in_crack(c, 1.03, 0.0, 3.0), 0.0);
  // A horizontal base chord 1 m long through the slot: the fraction inside is width / length.
  EXPECT_NEAR(lem::segment_fraction_in_crack(c, {0.5, 1.8}, {1.5, 1.8}), 0.04, 1e-12);
  EXPECT_EQ(lem::segment_fraction_in_crack(c, {0.5, 1.6}, {1.5, 1.6}), 0.0);
}

// phi = 0: Bishop reduces to F = c R L_arc / (gamma A d_h), with L_arc = 2 R theta, the
// circular-segment area A = R^2 (theta - sin theta cos theta) and the horizontal lever arm of its
// centroid d_h = [4 R sin^3 theta / (3 (2 theta - sin 2 theta))] sin(beta), where the chord lies in a
// planar ground inclined at beta. The slice sums converge to this as O(1/n^2).
TEST(LemBishop, UndrainedCircularSegmentClosedForm) {
  const double beta = rad(30), gamma = 2e4, c = 3e4;
  const double tb = std::tan(beta);
  // Planar ground y = -x tan(beta) for x in [-50, 50], deep base.
  lem::Slope s = lem::make_slope({{-50, -200}, {50, -200}, {50, -50 * tb}, {-50, 50 * tb}}, gamma, c, 0.0);
  const lem::Vec2 p{-5, 5 * tb}, q{5, -5 * tb};
  lem::Circle circ;
  ASSERT_TRUE(lem::circle_through(p, q, 0.25, &circ));
  const double L = std::hypot(q[0] - p[0], q[1] - p[1]), R = circ.radius;
  const double theta = std::asin(0.5 * L / R);
  const double A = R * R * (theta - std::sin(theta) * std::cos(theta));
  const double d = 4 * R * std::pow(std::sin(theta), 3) / (3 * (2 * theta - std::sin(2 * theta)));
  const double exact = c * R * 2 * R * theta / (gamma * A * d * std::sin(beta));
  double err_prev = 1;
  for (int n : {50, 200, 800}) {
    lem::Options o;
    o.slices = n;
    const lem::Evaluation e = lem::bishop_fos(s, circ, p[0], q[0], o);
    ASSERT_TRUE(e.valid) << e.reason;
    const double err = std::abs(e.fos / exact - 1);
    std::printf("phi = 0 circular segment: exact %.6f, Bishop n = %d: %.6f (rel. error %.2e)\n", exact, n, e.fos, err);
    EXPECT_EQ(e.direction, 1);
    // Measured err * n^2 = 17, 26, 28: the asymptotic constant of the midpoint rule (the steep
    // upper end, alpha = 83 deg, dominates); 40 / n^2 bounds it.
    EXPECT_LT(err, 40.0 / (n * n)) << "midpoint-rule error should fall as 1/n^2";
    if (n > 50) {
      EXPECT_LT(err, err_prev);
    }
    err_prev = err;
  }
}

// Griffiths & Lane (1999) Example 1 against the Bishop & Morgenstern chart value 1.380.
// Tolerance 3%: the chart is read to about +-0.02 and the discretisation error (n = 50 slices) and
// search tolerance are below 0.2% (measured below by n = 200).
TEST(LemBishop, GriffithsLaneExample1) {
  const std::string path = write_scene("gl_ex1", scene_text("gl_ex1", kGriffithsLanePolygon, 2000, 1e4, 20, 10));
  const lem::Slope s = lem::slope_from_scene(slope::read_scene(path));
  EXPECT_DOUBLE_EQ(s.unit_weight, 2e4);
  const lem::SearchResult r = timed_search(s, "Griffiths & Lane Ex. 1 (n = 50)");
  ASSERT_TRUE(r.found);
  std::printf("  vs chart 1.380: %+.2f%%\n", 100 * (r.fos / 1.380 - 1));
  EXPECT_NEAR(r.fos, 1.380, 0.03 * 1.380);
  // Depth factor 1: the circle stays above the base at toe level.
  for (const lem::Vec2& v : r.critical.slip_surface) EXPECT_GE(v[1], -1e-6);
  EXPECT_GT(r.critical.entry[1], r.critical.exit[1]);
  lem::SearchOptions fine;
  fine.evaluation.slices = 200;
  const lem::SearchResult r200 = timed_search(s, "Griffiths & Lane Ex. 1 (n = 200)", fine);
  EXPECT_NEAR(r200.fos, r.fos, 0.002 * r.fos);
}

#ifdef LEM_SCENE_DIR
TEST(LemBishop, GriffithsLaneSceneFile) {
  const std::string path = std::string(LEM_SCENE_DIR) + "/griffiths_lane_ex1.toml";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "griffiths_lane_ex1.toml not written yet";
  const lem::SearchResult r = timed_search(lem::slope_from_scene(slope::read_scene(path)), "griffiths_lane_ex1.toml");
  EXPECT_NEAR(r.fos, 1.380, 0.03 * 1.380);
}
#endif

// A circle that goes below the polygon's bottom is rejected, not clipped.
TEST(LemBishop, CircleBelowRigidBaseIsRejected) {
  const lem::Slope s = lem::make_slope({{0, 0}, {32, 0}, {12, 10}, {0, 10}}, 2e4, 1e4, 20);
  lem::Circle c;
  // Through the toe, sag 0.2: the centre (x = 23.2) is left of the toe, so the arc's lowest point
  // lies below y = 0. With sag 0.05 the centre is at x = 42.7 and the arc rises all the way.
  ASSERT_TRUE(lem::circle_through({4, 10}, {32, 0}, 0.2, &c));
  const lem::Evaluation e = lem::bishop_fos(s, c, 4, 32);
  EXPECT_FALSE(e.valid);
  EXPECT_EQ(e.reason, "circle cuts the rigid base");
  ASSERT_TRUE(lem::circle_through({4, 10}, {32, 0}, 0.05, &c));
  EXPECT_GT(c.centre[0], 32.0);
  EXPECT_TRUE(lem::bishop_fos(s, c, 4, 32).valid);
}

// Infinite slope: FS = c / (gamma z cos^2 b tan b) + tan(phi) / tan(b), z the vertical depth to a
// rigid base parallel to the surface. A 400 m long layer, z = 4 m, and circles of radius R tangent
// to the base at mid-length, ending on the layer's cut ends (both declared free: in the infinite
// slope the interslice forces there are equal and opposite, so leaving them out changes nothing).
// Error argument: over the half-length l = 200 / cos b the arc rises above the base by
// (s^2 / 2R) at distance s from the tangent point, so the mean depth is short by l^2 / (6R)
// (perpendicular), and alpha departs from b by at most l / R. To first order the FS error is
// that of the closed form at the mean depth, z_eff = z - l^2 / (6 R cos b); the test checks the
// measured error against that prediction (within 10%) and that it vanishes as 1/R: at R = 1e6 m
// the predicted error is 3e-4, so the tolerance on FS is 0.1%. The same circle with walls at
// the ends (the default) is refused.
TEST(LemBishop, InfiniteSlopeClosedForm) {
  const double b = rad(25), z = 4.0, gamma = 1.9e4, c = 8e3, phi = 30, Lx = 400;
  const double tb = std::tan(b), cb = std::cos(b);
  const double top0 = Lx * tb;  // surface y = top0 - x tan b, base y = top0 - z - x tan b
  lem::Slope s = lem::make_slope({{0, top0 - z}, {Lx, -z}, {Lx, 0}, {0, top0}}, gamma, c, phi);
  auto closed = [&](double depth) { return c / (gamma * depth * cb * cb * tb) + std::tan(rad(phi)) / tb; };
  const double exact = closed(z);
  const double l = 0.5 * Lx / cb;
  lem::Options o;
  o.free_left_end = o.free_right_end = true;
  o.slices = 400;
  double err_1e6 = 1;
  for (double R : {1e4, 1e5, 1e6}) {
    // Centre on the normal to the base through its mid-point, R above it.
    const double xm = 0.5 * Lx, ym = top0 - z - xm * tb;
    const lem::Circle circ{{xm + R * std::sin(b), ym + R * cb}, R};
    const lem::Evaluation e = lem::bishop_fos(s, circ, 0.0, Lx, o);
    ASSERT_TRUE(e.valid) << e.reason;
    const double err = e.fos / exact - 1;
    const double predicted = closed(z - l * l / (6 * R * cb)) / exact - 1;
    std::printf("infinite slope: closed form %.5f, Bishop (R = %.0e m) %.5f, rel. error %+.3e "
                "(predicted from the mean depth %+.3e)\n",
                exact, R, e.fos, err, predicted);
    EXPECT_NEAR(err, predicted, 0.1 * predicted);
    if (R == 1e6) err_1e6 = err;
  }
  EXPECT_LT(std::abs(err_1e6), 1e-3);
  lem::Options walls = o;
  walls.free_left_end = walls.free_right_end = false;
  const lem::Circle circ{{0.5 * Lx + 1e6 * std::sin(b), top0 - z - 0.5 * Lx * tb + 1e6 * cb}, 1e6};
  const lem::Evaluation r = lem::bishop_fos(s, circ, 0.0, Lx, walls);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.reason, "slip mass leaves through the side of the domain");
}

// Dry cohesionless slope: the critical circle becomes shallow and FS -> tan(phi) / tan(b) (the
// infinite-slope value at any depth). H = 10 m, 2:1 face (b = 26.57 deg), phi = 35 deg:
// tan(phi)/tan(b) = 1.4004. Shallow circles approach it from above (curvature puts part of the base
// at other inclinations), so the search minimum must lie within [1, 1.01] times it, and the
// critical circle must be shallow (max depth < 2% of H).
TEST(LemBishop, DryCohesionlessSlopeGoesShallow) {
  const lem::Slope s = lem::make_slope({{0, 0}, {50, 0}, {50, 2}, {30, 2}, {10, 12}, {0, 12}}, 2e4, 0.0, 35);
  const double limit = std::tan(rad(35)) / 0.5;
  const lem::SearchResult r = timed_search(s, "dry sand 2:1");
  ASSERT_TRUE(r.found);
  const double depth = max_depth_below_surface(s, r.critical);
  std::printf("  tan(phi)/tan(b) = %.5f, FOS / limit - 1 = %+.2e, max depth %.4f m (H = 10)\n", limit,
              r.fos / limit - 1, depth);
  EXPECT_GE(r.fos, limit * (1 - 1e-6));
  EXPECT_LE(r.fos, limit * 1.01);
  EXPECT_LT(depth, 0.2);
}

// Strength reduction: FOS(c/F, tan(phi)/F) = 1 at F = FOS. Bishop's equation is homogeneous in
// (c, tan(phi), F), so for one circle it holds to round-off; for the search, the bisection on the
// searched minimum must land within its bracket tolerance of the direct FOS.
TEST(LemBishop, StrengthReductionConsistency) {
  const lem::Slope s = lem::make_slope({{0, 0}, {32, 0}, {12, 10}, {0, 10}}, 2e4, 1e4, 20);
  lem::SearchOptions o;
  o.surface_points = 21;  // coarser grid: the bisection runs the search about 15 times
  const lem::SearchResult r = lem::search(s, o);
  ASSERT_TRUE(r.found);
  const lem::Evaluation at_fos =
      lem::bishop_fos(s, r.circle, r.critical.slip_surface.front()[0], r.critical.slip_surface.back()[0], o.evaluation,
                      r.fos);
  ASSERT_TRUE(at_fos.valid);
  EXPECT_NEAR(at_fos.fos, 1.0, 1e-8);
  const double tol = 1e-3;
  const double srf = lem::strength_reduction_factor(s, o, 0.5, 3.0, tol);
  std::printf("strength reduction: direct FOS %.5f, FOS of the critical circle at srf = FOS: %.9f, "
              "bisected srf %.5f (|diff| %.1e, tolerance %.0e)\n",
              r.fos, at_fos.fos, srf, std::abs(srf - r.fos), tol);
  EXPECT_LE(std::abs(srf - r.fos), tol);
  // Reducing only c is not the same: the result must differ (guards against a missing tan(phi)/F).
  lem::Slope c_only = s;
  c_only.cohesion /= r.fos;
  EXPECT_GT(lem::search(c_only, o).fos, 1.05);
}

// The paper's slope (docs/collapse.md, section Reconstruction): 4 m x 2 m, rho = 1850,
// c = 20 kPa, phi = 25 deg. An independent Bishop estimate expects about 3.4 (face (3,2)-(4,0))
// and about 3.7 (face (2,2)-(4,1)) (docs/verification.md, section Published reference values);
// 5% band.
TEST(LemBishop, PaperSlopeBothFaces) {
  const std::string a = write_scene(
      "paper_a", scene_text("paper_a", "[[0.0, 0.0], [4.0, 0.0], [3.0, 2.0], [0.0, 2.0]]", 1850, 2e4, 25, 9.81));
  const std::string b = write_scene(
      "paper_b",
      scene_text("paper_b", "[[0.0, 0.0], [4.0, 0.0], [4.0, 1.0], [2.0, 2.0], [0.0, 2.0]]", 1850, 2e4, 25, 9.81));
  const lem::SearchResult ra = timed_search(lem::slope_from_scene(slope::read_scene(a)), "paper, face (3,2)-(4,0)");
  const lem::SearchResult rb = timed_search(lem::slope_from_scene(slope::read_scene(b)), "paper, face (2,2)-(4,1)");
  ASSERT_TRUE(ra.found && rb.found);
  EXPECT_NEAR(ra.fos, 3.4, 0.05 * 3.4);
  // Face (2,2)-(4,1) is 1 m high with the domain's right end (x = 4, y in [0, 1]) below the toe.
  // With a wall there (the default) circles must come up to the toe; if that end is a free face
  // the slope is effectively 2 m high. The estimated 3.7 (docs/verification.md) is the free-face
  // case.
  lem::SearchOptions free;
  free.evaluation.free_right_end = true;
  const lem::SearchResult rf =
      timed_search(lem::slope_from_scene(slope::read_scene(b)), "paper, face (2,2)-(4,1), free right end", free);
  ASSERT_TRUE(rf.found);
  EXPECT_GT(rb.fos, 1.5 * rf.fos);
  EXPECT_NEAR(rf.fos, 3.7, 0.05 * 3.7);
}

// Pre-cracks. (1) The paper's one-crack slope: a 28 cm x 4 cm vertical slot open at the top,
// 0.2 m behind the crest: reported. (2) A 1.2 m deep tension crack behind the crest must lower the
// FOS (the slip surface can leave through it, losing the strength of the arc behind it) and the
// critical slip surface must start at the crack's top.
TEST(LemBishop, TensionCracks) {
  const char* poly = "[[0.0, 0.0], [4.0, 0.0], [3.0, 2.0], [0.0, 2.0]]";
  const lem::SearchResult intact =
      lem::search(lem::slope_from_scene(slope::read_scene(write_scene("pa", scene_text("pa", poly, 1850, 2e4, 25, 9.81)))));
  auto cracked = [&](const char* name, double x, double depth) {
    char crack[256];
    std::snprintf(crack, sizeof crack, "[[crack]]\nfrom = [%.3f, 2.0]\nto = [%.3f, %.3f]\nwidth = 0.04\n", x, x,
                  2.0 - depth);
    return lem::slope_from_scene(
        slope::read_scene(write_scene(name, scene_text(name, poly, 1850, 2e4, 25, 9.81, crack))));
  };
  const lem::SearchResult r28 = timed_search(cracked("pc28", 2.8, 0.28), "paper, 28 cm crack at x = 2.8");
  const lem::SearchResult r120 = timed_search(cracked("pc120", 2.8, 1.2), "paper, 1.2 m crack at x = 2.8");
  std::printf("  intact %.4f, 28 cm crack %.4f (crack exit: %s), 1.2 m crack %.4f (crack exit: %s)\n", intact.fos,
              r28.fos, r28.critical.tension_crack >= 0 ? "yes" : "no", r120.fos,
              r120.critical.tension_crack >= 0 ? "yes" : "no");
  ASSERT_TRUE(r28.found && r120.found);
  EXPECT_LT(r120.fos, 0.97 * intact.fos);
  EXPECT_EQ(r120.critical.tension_crack, 0);
  EXPECT_NEAR(r120.critical.slip_surface.front()[0], 2.8, 1e-12);
  EXPECT_NEAR(r120.critical.slip_surface.front()[1], 2.0, 1e-12);
  // Without tension-crack exits the same scene gives a higher minimum.
  lem::SearchOptions no_exit;
  no_exit.evaluation.tension_cracks = false;
  EXPECT_GT(lem::search(cracked("pc120b", 2.8, 1.2), no_exit).fos, r120.fos);
}
