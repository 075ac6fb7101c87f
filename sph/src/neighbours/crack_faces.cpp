#include "crack_faces.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sph {

namespace {
// Twice the signed area of (a, b, c): > 0 when c lies to the left of a -> b.
double orient(double ax, double ay, double bx, double by, double cx, double cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}
int sign(double v) { return (v > 0.0) - (v < 0.0); }
}  // namespace

CrackFaces::CrackFaces(const std::vector<slope::Crack>& cracks, double reach) {
  for (const slope::Crack& c : cracks) {
    Segment s{c.a[0], c.a[1], c.b[0], c.b[1], 0, 0, 0, 0};
    s.xlo = std::min(s.ax, s.bx) - reach;
    s.xhi = std::max(s.ax, s.bx) + reach;
    s.ylo = std::min(s.ay, s.by) - reach;
    s.yhi = std::max(s.ay, s.by) + reach;
    segments_.push_back(s);
  }
}

bool CrackFaces::near(double x, double y) const {
  for (const Segment& s : segments_)
    if (x >= s.xlo && x <= s.xhi && y >= s.ylo && y <= s.yhi) return true;
  return false;
}

bool CrackFaces::separates(double px, double py, double qx, double qy) const {
  if (std::make_pair(qx, qy) < std::make_pair(px, py)) {
    std::swap(px, qx);
    std::swap(py, qy);
  }
  for (const Segment& s : segments_) {
    // The two segments intersect when each one's ends do not lie strictly on one side of
    // the other (collinear overlap counts as crossing; a pair along the centre line is
    // inside the slot, where no particle is).
    const int p_side = sign(orient(s.ax, s.ay, s.bx, s.by, px, py));
    const int q_side = sign(orient(s.ax, s.ay, s.bx, s.by, qx, qy));
    if (p_side * q_side > 0) continue;
    const int a_side = sign(orient(px, py, qx, qy, s.ax, s.ay));
    const int b_side = sign(orient(px, py, qx, qy, s.bx, s.by));
    if (a_side * b_side > 0) continue;
    if (p_side == 0 && q_side == 0) {  // collinear: overlap of the projections
      const bool vertical = std::abs(s.bx - s.ax) < std::abs(s.by - s.ay);
      const double lo = vertical ? std::min(s.ay, s.by) : std::min(s.ax, s.bx);
      const double hi = vertical ? std::max(s.ay, s.by) : std::max(s.ax, s.bx);
      const double u = vertical ? py : px, v = vertical ? qy : qx;
      if (std::max(u, v) < lo || std::min(u, v) > hi) continue;
    }
    return true;
  }
  return false;
}

}  // namespace sph
