#include "particle_generator.h"

#include <algorithm>
#include <cmath>

namespace sph {

bool LatticeCover::fits() const {
  return std::abs(cover_x - length_x) <= 1e-9 * length_x && std::abs(cover_y - length_y) <= 1e-9 * length_y;
}

namespace {
// Appends a particle of the material at q (Scene::material_at: a dummy below a wall takes the
// nearest region's), with that material's density and the mass rho0 dx^2 of its lattice cell.
size_t add_particle(const slope::Scene& scene, Kind k, const slope::Vec2& q, double dx, Particles& p) {
  const int mat = scene.material_at(q);
  // A scene built in code may set `material` alone (slope::fill_single_material).
  const double rho0 = scene.materials.empty() ? scene.material.density : scene.materials[mat].density;
  const size_t i = p.add(k, q[0], q[1], rho0 * dx * dx, rho0);
  p.material[i] = static_cast<uint8_t>(mat);
  return i;
}
}  // namespace

LatticeCover lattice_cover(const slope::Scene& scene, double dx) {
  const auto [xmin, xmax, ymin, ymax] = slope::bounding_box(scene.polygon);
  const double lx = xmax - xmin, ly = ymax - ymin;
  const int nx = static_cast<int>(std::round(lx / dx)), ny = static_cast<int>(std::round(ly / dx));
  return {lx, ly, nx, ny, nx * dx, ny * dx};
}

size_t generate_real_particles(const slope::Scene& scene, double dx, Particles& p) {
  const auto [xmin, xmax, ymin, ymax] = slope::bounding_box(scene.polygon);
  const LatticeCover cover = lattice_cover(scene, dx);
  const int ni = cover.n_x, nj = cover.n_y;
  size_t n = 0;
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const slope::Vec2 q{xmin + (i + 0.5) * dx, ymin + (j + 0.5) * dx};
      if (!slope::point_in_material(scene, q)) continue;
      add_particle(scene, Kind::real, q, dx, p);
      ++n;
    }
  return n;
}

int dummy_layers(double h_over_dx) {
  return std::max(kDummyLayers, static_cast<int>(std::ceil(2.0 * h_over_dx - 1e-9)));
}

size_t generate_dummy_particles(const slope::Scene& scene, double dx, Particles& p) {
  const int layers = dummy_layers(scene.sph.h_over_dx);
  std::vector<std::array<double, 2>> placed;
  size_t n = 0;
  for (size_t w = 0; w < scene.walls.size(); ++w) {
    const slope::Wall& wall = scene.walls[w];
    if (wall.type != slope::WallType::fixed) continue;
    const double ex = wall.b[0] - wall.a[0], ey = wall.b[1] - wall.a[1];
    const double len = std::hypot(ex, ey);
    const double tx = ex / len, ty = ey / len;
    const double nx = ty, ny = -tx;  // outward normal (material on the left of a -> b)
    // Other fixed walls meeting this one at an end: extend by the layer depth to fill corners.
    auto corner = [&](const slope::Vec2& end) {
      for (size_t o = 0; o < scene.walls.size(); ++o) {
        if (o == w || scene.walls[o].type != slope::WallType::fixed) continue;
        for (const auto& q : {scene.walls[o].a, scene.walls[o].b})
          if (std::hypot(q[0] - end[0], q[1] - end[1]) < 1e-9 * len) return layers * dx;
      }
      return 0.0;
    };
    const double s0 = -(wall.extend_a + corner(wall.a));
    const double s1 = len + wall.extend_b + corner(wall.b);
    const int k0 = static_cast<int>(std::floor(s0 / dx + 1e-9));
    const int k1 = static_cast<int>(std::ceil(s1 / dx - 1e-9));
    for (int k = k0; k < k1; ++k)
      for (int l = 0; l < layers; ++l) {
        const double s = (k + 0.5) * dx, d = (l + 0.5) * dx;
        const double px = wall.a[0] + s * tx + d * nx, py = wall.a[1] + s * ty + d * ny;
        bool duplicate = false;
        for (const auto& q : placed)
          if (std::abs(q[0] - px) < 0.1 * dx && std::abs(q[1] - py) < 0.1 * dx) duplicate = true;
        if (duplicate) continue;
        placed.push_back({px, py});
        const size_t i = add_particle(scene, Kind::dummy, {px, py}, dx, p);
        p.nx[i] = nx;
        p.ny[i] = ny;
        p.wall[i] = static_cast<int16_t>(w);
        ++n;
      }
  }
  return n;
}

}  // namespace sph
