#include "boundary.h"

#include <cmath>

namespace sph {

DummyWallBoundary::DummyWallBoundary(slope::BoundaryTreatment treatment, const slope::Vec2& g,
                                     double dx, double height)
    : treatment_(treatment), gx_(g[0]), gy_(g[1]), r0_(dx),
      repulsion_D_(std::hypot(g[0], g[1]) * height) {}

FreeSlipGhosts::FreeSlipGhosts(const slope::Scene& scene, double range, double margin)
    : range_(range), margin_(margin) {
  for (size_t w = 0; w < scene.walls.size(); ++w) {
    const slope::Wall& wall = scene.walls[w];
    if (wall.type != slope::WallType::free_slip) continue;
    MirrorLine m;
    m.ax = wall.a[0];
    m.ay = wall.a[1];
    const double ex = wall.b[0] - wall.a[0], ey = wall.b[1] - wall.a[1];
    m.length = std::hypot(ex, ey);
    m.tx = ex / m.length;
    m.ty = ey / m.length;
    m.nx = -m.ty;  // inward: material lies on the left of a -> b
    m.ny = m.tx;
    lines_.push_back(m);
    wall_index_.push_back(static_cast<int16_t>(w));
  }
}

void FreeSlipGhosts::generate(Particles& p, double skin) const {
  p.remove_ghosts();
  if (lines_.empty()) return;
  const size_t n = p.size();
  // First the mirror pairs (source, line), then one resize for all the ghosts.
  std::vector<std::pair<uint32_t, uint16_t>> mirrors;
  for (size_t l = 0; l < lines_.size(); ++l) {
    const MirrorLine& m = lines_[l];
    for (size_t i = 0; i < n; ++i) {
      const double rx = p.x[i] - m.ax, ry = p.y[i] - m.ay;
      const double d = rx * m.nx + ry * m.ny;  // distance into the material
      if (d < -skin || d >= range_ + skin) continue;
      const double s = rx * m.tx + ry * m.ty;
      if (s < -margin_ - skin || s > m.length + margin_ + skin) continue;
      mirrors.emplace_back(static_cast<uint32_t>(i), static_cast<uint16_t>(l));
    }
  }
  p.resize(n + mirrors.size());
  for (size_t k = 0; k < mirrors.size(); ++k) {
    const size_t g = n + k, i = mirrors[k].first;
    p.kind[g] = Kind::ghost;
    p.source[g] = static_cast<int32_t>(i);
    p.wall[g] = static_cast<int16_t>(mirrors[k].second);
    p.id[g] = p.id[i];
    p.x0[g] = p.x0[i];
    p.y0[g] = p.y0[i];
  }
  refresh(p);
}

void FreeSlipGhosts::refresh(Particles& p, const WorkPartition& part) const {
  const size_t n = p.size();
  for_each_block(part, n, [&](size_t first, size_t last) {
    for (size_t g = first; g < last; ++g) {
      if (p.kind[g] != Kind::ghost) continue;
      const size_t i = static_cast<size_t>(p.source[g]);
      const MirrorLine& m = lines_[static_cast<size_t>(p.wall[g])];
      const double rx = p.x[i] - m.ax, ry = p.y[i] - m.ay;
      const double d = rx * m.nx + ry * m.ny;  // distance into the material
      const double s = rx * m.tx + ry * m.ty;
      p.x[g] = p.x[i] - 2.0 * d * m.nx;
      p.y[g] = p.y[i] - 2.0 * d * m.ny;
      const bool in_band = d >= 0.0 && d < range_ && s >= -margin_ && s <= m.length + margin_;
      // Reflection M = I - 2 n n.
      const double mxx = 1.0 - 2.0 * m.nx * m.nx, myy = 1.0 - 2.0 * m.ny * m.ny;
      const double mxy = -2.0 * m.nx * m.ny;
      const double vx = p.vx[i], vy = p.vy[i];
      p.vx[g] = mxx * vx + mxy * vy;
      p.vy[g] = mxy * vx + myy * vy;
      // sigma' = M sigma M (M symmetric).
      const double sxx = p.sxx[i], syy = p.syy[i], sxy = p.sxy[i];
      const double axx = mxx * sxx + mxy * sxy, axy = mxx * sxy + mxy * syy;
      const double ayx = mxy * sxx + myy * sxy, ayy = mxy * sxy + myy * syy;
      p.sxx[g] = axx * mxx + axy * mxy;
      p.sxy[g] = axx * mxy + axy * myy;
      p.syy[g] = ayx * mxy + ayy * myy;
      p.szz[g] = p.szz[i];
      // Kernel-gradient correction C' = M C M (the mirrored support has M_G = M M_i M); C is not
      // symmetric. Zero (unset) without the correction.
      const double cxx = p.cxx[i], cxy = p.cxy[i], cyx = p.cyx[i], cyy = p.cyy[i];
      const double bxx = mxx * cxx + mxy * cyx, bxy = mxx * cxy + mxy * cyy;
      const double byx = mxy * cxx + myy * cyx, byy = mxy * cxy + myy * cyy;
      p.cxx[g] = bxx * mxx + bxy * mxy;
      p.cxy[g] = bxx * mxy + bxy * myy;
      p.cyx[g] = byx * mxx + byy * mxy;
      p.cyy[g] = byx * mxy + byy * myy;
      p.rho[g] = p.rho[i];
      p.mass[g] = in_band ? p.mass[i] : 0.0;
      p.state[g] = p.state[i];
      p.cracked[g] = p.cracked[i];
      p.material[g] = p.material[i];
      p.eps_p[g] = p.eps_p[i];
    }
  });
}

}  // namespace sph
