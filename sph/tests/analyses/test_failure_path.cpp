// Failure-path extraction (failure_path.h): bands are the sets of real particles with
// eps_p >= threshold connected on the initial lattice (8-neighbourhood of the reference
// positions), largest first; a band's centreline follows it; the events are recorded the first
// time they happen. Synthetic plastic-strain fields on the lattices of the shipped slopes.
#include "failure_path.h"
#include "particle_generator.h"
#include "scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

constexpr double kEps = 0.01;  // threshold

struct Slope {
  slope::Scene scene;
  double dx;
  sph::Particles p;
  std::map<std::pair<int, int>, size_t> at;  // lattice cell -> particle
  explicit Slope(const std::string& file)
      : scene(slope::read_scene(std::string(SLOPE_SCENES) + "/" + file)), dx(scene.sph.dx) {
    sph::generate_real_particles(scene, dx, p);
    for (size_t i = 0; i < p.size(); ++i)
      at[{static_cast<int>(std::floor(p.x0[i] / dx)), static_cast<int>(std::floor(p.y0[i] / dx))}] = i;
  }
  size_t cell(int i, int j) const {
    auto it = at.find({i, j});
    EXPECT_NE(it, at.end()) << "no particle in cell " << i << ", " << j;
    return it == at.end() ? 0 : it->second;
  }
  // Sets eps_p on every particle within `half` of the segment a-b (reference positions);
  // returns them.
  std::set<size_t> band(const slope::Vec2& a, const slope::Vec2& b, double half, double eps = 0.05) {
    std::set<size_t> m;
    for (size_t i = 0; i < p.size(); ++i)
      if (slope::distance_to_segment({p.x0[i], p.y0[i]}, a, b) <= half) {
        p.eps_p[i] = eps;
        m.insert(i);
      }
    return m;
  }
  size_t nearest(const slope::Vec2& q) const {
    size_t best = 0;
    for (size_t i = 0; i < p.size(); ++i)
      if (std::hypot(p.x0[i] - q[0], p.y0[i] - q[1]) < std::hypot(p.x0[best] - q[0], p.y0[best] - q[1]))
        best = i;
    return best;
  }
};

std::set<size_t> as_set(const std::vector<size_t>& v) { return {v.begin(), v.end()}; }

bool has(const sph::Band& b, const std::string& f) {
  return std::find(b.touches.begin(), b.touches.end(), f) != b.touches.end();
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "-" : s;
}

}  // namespace

// Four bands on the one-crack slope's lattice (dx = 0.04): a 30 x 2 strip (60), a diagonal chain
// of 10 linked only corner to corner (8-neighbourhood; eps_p exactly at the threshold counts),
// and two particles two cells apart (two bands of one). A particle just below the threshold
// belongs to none. Moving half the strip 1 m away keeps it one band (reference positions).
TEST(FailurePath, BandsAreConnectedOnTheInitialLattice) {
  Slope s("slope_one_crack.toml");
  std::set<size_t> strip, chain;
  for (int i = 5; i < 35; ++i)
    for (int j = 10; j < 12; ++j) {
      const size_t k = s.cell(i, j);
      s.p.eps_p[k] = 0.02;
      strip.insert(k);
      if (i >= 20) {
        s.p.x[k] += 1.0;
        s.p.y[k] -= 0.5;
      }
    }
  for (int k = 0; k < 10; ++k) {
    const size_t q = s.cell(50 + k, 20 + k);
    s.p.eps_p[q] = kEps;
    chain.insert(q);
  }
  const size_t lone_a = s.cell(80, 30), lone_b = s.cell(82, 30), below = s.cell(70, 5);
  s.p.eps_p[lone_a] = s.p.eps_p[lone_b] = 0.5;
  s.p.eps_p[below] = 0.0099;

  const sph::FailureTracker tracker(s.scene, s.dx, kEps);
  const std::vector<sph::Band> bands = tracker.bands(s.p);
  std::printf("bands:");
  for (const sph::Band& b : bands) std::printf(" %zu", b.members.size());
  std::printf(" (expected 60 10 1 1)\n");
  ASSERT_EQ(bands.size(), 4u);
  EXPECT_EQ(as_set(bands[0].members), strip);
  EXPECT_EQ(as_set(bands[1].members), chain);
  EXPECT_EQ(bands[2].members.size(), 1u);
  EXPECT_EQ(bands[3].members.size(), 1u);
  const std::set<size_t> lones = {bands[2].members[0], bands[3].members[0]};
  EXPECT_EQ(lones, (std::set<size_t>{lone_a, lone_b}));
  EXPECT_TRUE(bands[0].touches.empty()) << joined(bands[0].touches);
}

// The centreline of a straight band: a horizontal strip 40 long and 3 high (rows y = 0.42, 0.46,
// 0.50) has its centreline on y = 0.46 exactly, from near one end to the other, in 19 bins of
// about 2 dx; moving the band rigidly moves the centreline, not the initial one. A band at
// 45 degrees (three diagonals) has its centreline on the middle diagonal y = x - 0.8.
TEST(FailurePath, CentrelineOfAStraightBand) {
  {
    Slope s("slope_one_crack.toml");
    for (int i = 5; i < 45; ++i)
      for (int j = 10; j < 13; ++j) {
        const size_t k = s.cell(i, j);
        s.p.eps_p[k] = 0.1;
        s.p.x[k] += 0.3;
        s.p.y[k] -= 0.1;
      }
    const std::vector<sph::Band> bands = sph::FailureTracker(s.scene, s.dx, kEps).bands(s.p);
    ASSERT_EQ(bands.size(), 1u);
    const sph::Band& b = bands[0];
    ASSERT_EQ(b.members.size(), 120u);
    double off = 0, shift = 0, step_min = INFINITY, step_max = 0;
    for (size_t k = 0; k < b.initial_centreline.size(); ++k) {
      off = std::max(off, std::abs(b.initial_centreline[k][1] - 0.46));
      shift = std::max({shift, std::abs(b.centreline[k][0] - b.initial_centreline[k][0] - 0.3),
                        std::abs(b.centreline[k][1] - b.initial_centreline[k][1] + 0.1)});
      if (k > 0) {
        const double st = b.initial_centreline[k][0] - b.initial_centreline[k - 1][0];
        step_min = std::min(step_min, st);
        step_max = std::max(step_max, st);
      }
    }
    const double x_first = b.initial_centreline.front()[0], x_last = b.initial_centreline.back()[0];
    std::printf("horizontal band: %zu centreline points, x from %.3f to %.3f (band 0.22 to 1.78), "
                "steps %.3f .. %.3f m, max |y - 0.46| = %.2g m, rigid shift error %.2g m\n",
                b.initial_centreline.size(), x_first, x_last, step_min, step_max, off, shift);
    EXPECT_EQ(b.initial_centreline.size(), 19u);
    EXPECT_EQ(b.centreline.size(), b.initial_centreline.size());
    EXPECT_LT(off, 1e-12);
    EXPECT_LT(shift, 1e-12);
    EXPECT_GT(std::min(x_first, x_last), 0.22);
    EXPECT_LT(std::min(x_first, x_last), 0.22 + 2 * s.dx);
    EXPECT_GT(std::max(x_first, x_last), 1.78 - 2 * s.dx);
    EXPECT_GT(step_min * (x_last - x_first), 0.0);  // monotonic along the band
  }
  {
    Slope s("slope_one_crack.toml");
    for (int i = 22; i <= 50; ++i)
      for (int e = -1; e <= 1; ++e) s.p.eps_p[s.cell(i, i - 20 + e)] = 0.1;
    const std::vector<sph::Band> bands = sph::FailureTracker(s.scene, s.dx, kEps).bands(s.p);
    ASSERT_EQ(bands.size(), 1u);
    const auto& c = bands[0].centreline;
    double off = 0;
    for (const auto& q : c) off = std::max(off, std::abs(q[0] - q[1] - 0.8) / std::sqrt(2.0));
    const double angle =
        std::atan2(c.back()[1] - c.front()[1], c.back()[0] - c.front()[0]) * 180.0 / M_PI;
    std::printf("45-degree band: %zu members, %zu centreline points, max distance from y = x - 0.8 "
                "%.4f m (%.2f dx), end-to-end direction %.2f degrees\n", bands[0].members.size(),
                c.size(), off, off / s.dx, angle);
    EXPECT_EQ(bands[0].members.size(), 87u);
    EXPECT_GE(c.size(), 10u);
    EXPECT_LT(off, 0.25 * s.dx);
    EXPECT_NEAR(std::abs(angle), std::abs(angle) > 90 ? 135.0 : 45.0, 1.0);
  }
}

// The events of the one-crack slope, each at the first time it happens: a band from the toe to
// the crack's buried tip links them and, the crack being open to the top surface, runs from
// the toe to the top; the block separates when the crest particle has moved more than 2 dx;
// motion stops, after separation, when the kinetic energy falls below 1 % of its peak.
TEST(FailurePath, EventsOfTheOneCrackSlope) {
  Slope s("slope_one_crack.toml");
  sph::FailureTracker tracker(s.scene, s.dx, kEps);
  const size_t crest = s.nearest(s.scene.feature_point);
  tracker.check(s.p, 0.5, crest, 50.0);
  EXPECT_TRUE(tracker.events().empty());

  const std::set<size_t> band = s.band({4.0, 0.0}, s.scene.cracks[0].b, s.dx);
  ASSERT_EQ(s.scene.cracks[0].b[1], 1.72);  // the buried tip
  const std::vector<sph::Band> bands = tracker.bands(s.p);
  ASSERT_EQ(bands.size(), 1u);
  EXPECT_EQ(as_set(bands[0].members), band);
  std::printf("toe-to-tip band: %zu particles, touches: %s\n", band.size(),
              joined(bands[0].touches).c_str());
  EXPECT_TRUE(has(bands[0], "toe"));
  EXPECT_TRUE(has(bands[0], "crack 1"));
  EXPECT_TRUE(has(bands[0], "crack 1 tip"));
  EXPECT_FALSE(has(bands[0], "top surface"));

  tracker.check(s.p, 1.0, crest, 100.0);
  s.p.x[crest] += 1.5 * s.dx;  // not yet separated
  tracker.check(s.p, 2.0, crest, 200.0);
  s.p.x[crest] += 1.0 * s.dx;  // 2.5 dx: separated
  tracker.check(s.p, 3.0, crest, 1.0);  // below 1 % of the peak, but at the separation itself
  tracker.check(s.p, 4.0, crest, 1.5);
  tracker.check(s.p, 5.0, crest, 0.1);  // later times change nothing
  const std::map<std::string, double> expected = {{"band_links_crack_tip_and_toe", 1.0},
                                                  {"band_links_toe_and_top", 1.0},
                                                  {"block_separates", 3.0},
                                                  {"motion_stops", 4.0}};
  std::printf("events:");
  for (const auto& [k, v] : tracker.events()) std::printf(" %s = %g", k.c_str(), v);
  std::printf("\n");
  EXPECT_EQ(tracker.events(), expected);

  const nlohmann::json r = tracker.report(s.p);
  EXPECT_EQ(r["peak_kinetic_energy"].get<double>(), 200.0);
  EXPECT_EQ(r["eps_p_threshold"].get<double>(), kEps);
  EXPECT_EQ(r["events"]["motion_stops"].get<double>(), 4.0);
  ASSERT_EQ(r["bands"].size(), 1u);
  EXPECT_EQ(r["bands"][0]["particles"].get<size_t>(), band.size());
}

// The three-crack slope: a band between cracks 1 and 2 links them, one from crack 3 to the top
// surface reaches it, one from the toe to crack 1's buried (lower) tip links them; none runs
// from the toe to the top (the cracks are buried), so that event does not happen.
TEST(FailurePath, EventsOfTheThreeCrackSlope) {
  Slope s("slope_three_cracks.toml");
  const auto& k = s.scene.cracks;
  ASSERT_EQ(k.size(), 3u);
  sph::FailureTracker tracker(s.scene, s.dx, kEps);
  const size_t crest = s.nearest(s.scene.feature_point);
  s.band(k[0].b, k[1].a, s.dx);
  tracker.check(s.p, 1.0, crest, 1.0);
  s.band(k[2].b, {2.80, 2.0}, s.dx);
  tracker.check(s.p, 2.0, crest, 1.0);
  s.band({4.0, 0.0}, k[0].a, s.dx);
  tracker.check(s.p, 3.0, crest, 1.0);
  const std::vector<sph::Band> bands = tracker.bands(s.p);
  std::printf("three-crack bands:");
  for (const sph::Band& b : bands) std::printf(" [%zu: %s]", b.members.size(), joined(b.touches).c_str());
  std::printf("\nevents:");
  for (const auto& [key, v] : tracker.events()) std::printf(" %s = %g", key.c_str(), v);
  std::printf("\n");
  EXPECT_EQ(bands.size(), 3u);
  const std::map<std::string, double> expected = {{"crack_1_links_crack_2", 1.0},
                                                  {"crack_3_reaches_top_surface", 2.0},
                                                  {"band_links_crack_tip_and_toe", 3.0}};
  EXPECT_EQ(tracker.events(), expected);
}
