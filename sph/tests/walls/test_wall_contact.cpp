// Wall contact (wall_contact.h): a particle closer to a wall line than the contact distance is
// put back at it and loses its velocity into the wall; its tangential velocity is kept; a
// particle beyond the wall's extent, or deeper than the dummy layers, is left alone.
#include "particles.h"
#include "scene.h"
#include "wall_contact.h"

#include <gtest/gtest.h>

namespace {

constexpr double kDx = 0.01;

slope::Scene floor_scene() {
  slope::Scene s;
  slope::Wall w;
  w.a = {0.0, 0.0};  // material above: on the left of a -> b
  w.b = {1.0, 0.0};
  w.extend_b = 0.5;
  s.walls.push_back(w);
  return s;
}

}  // namespace

TEST(WallContact, HoldsAParticleAtTheContactDistanceAndRemovesItsInwardVelocity) {
  const sph::WallContact contact(floor_scene(), kDx, 3);
  EXPECT_DOUBLE_EQ(contact.contact_distance(), 0.25 * kDx);
  sph::Particles p;
  const size_t a = p.add(sph::Kind::real, 0.3, -0.004, 1.0, 1.0);   // inside the floor
  const size_t b = p.add(sph::Kind::real, 1.3, 0.001, 1.0, 1.0);    // on the run-out
  const size_t c = p.add(sph::Kind::real, 0.5, 0.005, 1.0, 1.0);    // dx / 2: the lattice row
  const size_t d = p.add(sph::Kind::real, 1.7, -0.004, 1.0, 1.0);   // beyond the run-out's end
  const size_t e = p.add(sph::Kind::real, 0.5, -0.05, 1.0, 1.0);    // below the dummy layers
  for (size_t i : {a, b, c, d, e}) {
    p.vx[i] = 2.0;
    p.vy[i] = -3.0;
  }
  p.vy[b] = 0.5;  // already moving away: kept
  double depth = 0.0;
  int n = 0;
  for (size_t i : {a, b, c, d, e}) n += contact.apply(p, i, depth);
  EXPECT_EQ(n, 2);
  EXPECT_DOUBLE_EQ(p.y[a], 0.0025);
  EXPECT_EQ(p.vx[a], 2.0);
  EXPECT_EQ(p.vy[a], 0.0);
  EXPECT_DOUBLE_EQ(p.y[b], 0.0025);
  EXPECT_EQ(p.vy[b], 0.5);
  EXPECT_DOUBLE_EQ(depth, 0.0025 + 0.004);
  for (size_t i : {c, d, e}) EXPECT_EQ(p.vy[i], -3.0);
  EXPECT_EQ(p.y[c], 0.005);
  EXPECT_EQ(p.y[d], -0.004);
  EXPECT_EQ(p.y[e], -0.05);
}
