// Bishop's simplified method of slices and the critical-circle search (see bishop.h and
// docs/lem.md for the equations and what is modelled).
#include "bishop.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace lem {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// Interval [lo, hi] of t for which lo_bound <= A + B t <= hi_bound; false if empty.
bool clip_linear(double A, double B, double lo_bound, double hi_bound, double* lo, double* hi) {
  if (std::abs(B) < 1e-300) return A >= lo_bound && A <= hi_bound;
  double t0 = (lo_bound - A) / B, t1 = (hi_bound - A) / B;
  if (t0 > t1) std::swap(t0, t1);
  *lo = std::max(*lo, t0);
  *hi = std::min(*hi, t1);
  return *lo < *hi;
}

// The slot of a crack is {p : 0 <= (p - a).e / |e|^2 <= 1, |(p - a).n| <= w/2}, e = b - a,
// n the unit normal (as slope::point_in_crack). Clips the line p0 + t d to it.
bool clip_to_crack(const slope::Crack& c, const Vec2& p0, const Vec2& d, double* lo, double* hi) {
  const double ex = c.b[0] - c.a[0], ey = c.b[1] - c.a[1];
  const double len2 = ex * ex + ey * ey, len = std::sqrt(len2);
  const double nx = -ey / len, ny = ex / len;
  const double rx = p0[0] - c.a[0], ry = p0[1] - c.a[1];
  if (!clip_linear((rx * ex + ry * ey) / len2, (d[0] * ex + d[1] * ey) / len2, 0.0, 1.0, lo, hi)) return false;
  return clip_linear(rx * nx + ry * ny, d[0] * nx + d[1] * ny, -0.5 * c.width, 0.5 * c.width, lo, hi);
}

// Lower arc of the circle: y = yc - sqrt(R^2 - (x - xc)^2).
double arc_y(const Circle& c, double x) {
  const double dx = x - c.centre[0];
  return c.centre[1] - std::sqrt(std::max(0.0, c.radius * c.radius - dx * dx));
}

// Size of the problem, for tolerances.
double slope_scale(const Slope& s) {
  double ymin = kInf, ymax = -kInf;
  for (const Vec2& p : s.surface.points) ymax = std::max(ymax, p[1]);
  for (const Vec2& p : s.base.points) ymin = std::min(ymin, p[1]);
  return std::max(s.surface.x_max() - s.surface.x_min(), ymax - ymin);
}

// Lowest value of arc - base over [xa, xb] (the arc is convex, the base piecewise linear, so the
// minimum over each base piece is at a piece end or where the arc's slope equals the piece's).
double min_clearance_above_base(const Envelope& base, const Circle& c, double xa, double xb) {
  double m = kInf;
  auto check = [&](double x) {
    if (x >= xa && x <= xb) m = std::min(m, arc_y(c, x) - base(x, false));
  };
  check(xa);
  check(xb);
  const auto& p = base.points;
  for (size_t k = 0; k + 1 < p.size(); ++k) {
    check(p[k][0]);
    const double dx = p[k + 1][0] - p[k][0];
    if (dx <= 0) continue;
    const double slope = (p[k + 1][1] - p[k][1]) / dx;
    // dy/dx of the arc = (x - xc) / sqrt(R^2 - (x - xc)^2) = slope  =>  x = xc + slope R / sqrt(1 + slope^2)
    const double x = c.centre[0] + slope * c.radius / std::sqrt(1.0 + slope * slope);
    if (x >= p[k][0] && x <= p[k + 1][0]) check(x);
  }
  return m;
}

// Crack k is open at the ground surface: one end within the crack width of it. Returns that end.
bool surface_open(const Slope& s, const slope::Crack& c, Vec2* top) {
  const double tol = std::max(c.width, 1e-9 * slope_scale(s));
  for (const Vec2& e : {c.a, c.b}) {
    if (e[0] < s.surface.x_min() || e[0] > s.surface.x_max()) continue;
    if (std::abs(e[1] - s.surface(e[0])) <= tol) {
      *top = e;
      return true;
    }
  }
  return false;
}

// One slip mass: between the circle and the ground for x in [xa, xb]. `crack_end` is -1 (both
// ends on the ground), or the index of a tension crack at xa (crack_side = -1) or xb (+1).
Evaluation evaluate_mass(const Slope& s, const Circle& c, double xa, double xb, int crack_end, int crack_side,
                         const Vec2& crack_top, const Options& o, double srf) {
  Evaluation ev;
  const double scale = slope_scale(s), tol = 1e-7 * scale;
  const double xc = c.centre[0], R = c.radius;
  auto fail = [&](const char* why) {
    ev.valid = false;
    ev.reason = why;
    return ev;
  };
  if (!(xb > xa) || !(R > 0)) return fail("empty slip mass");
  if (xa < xc - R - tol || xb > xc + R + tol) return fail("slip mass wider than the circle");
  if (xa < s.base.x_min() - tol || xb > s.base.x_max() + tol) return fail("slip mass outside the domain");
  // Ends on the ground: the arc may not be below the surface there (that would be a vertical
  // cut), except at a tension crack or at a domain end declared free.
  for (int side : {-1, 1}) {
    const double x = side < 0 ? xa : xb;
    if (crack_end >= 0 && side == crack_side) continue;
    const bool domain_end = side < 0 ? x <= s.surface.x_min() + tol : x >= s.surface.x_max() - tol;
    if (domain_end && (side < 0 ? o.free_left_end : o.free_right_end)) continue;
    if (arc_y(c, x) < s.surface(x, false) - tol)
      return fail(domain_end ? "slip mass leaves through the side of the domain" : "arc end below the ground");
  }
  // Rigid base: reject circles below it (Bishop's moment equilibrium needs a circle; see bishop.h).
  if (min_clearance_above_base(s.base, c, xa, xb) < -tol) return fail("circle cuts the rigid base");

  const int n = std::max(1, o.slices);
  const double b = (xb - xa) / n;
  const double tan_phi = std::tan(s.friction_angle * kPi / 180.0) / srf;
  const double coh = s.cohesion / srf;
  ev.slices.resize(n);
  double driving = 0.0;  // sum W (xc - x) / R  =  direction * sum W sin(alpha)
  for (int i = 0; i < n; ++i) {
    Slice& sl = ev.slices[i];
    sl.x_left = xa + i * b;
    sl.x_right = (i == n - 1) ? xb : xa + (i + 1) * b;
    const double xm = 0.5 * (sl.x_left + sl.x_right);
    sl.y_base = arc_y(c, xm);
    sl.y_top = s.surface(xm);
    // The arc must stay below the ground between the ends: otherwise the "mass" is several pieces
    // joined through the air (e.g. a chord across a concave toe corner).
    if (!(sl.y_top - sl.y_base > 0)) return fail("arc rises above the ground: slip mass in pieces");
    double height = sl.y_top - sl.y_base;
    double f = 0.0;
    {
      const Vec2 p{sl.x_left, arc_y(c, sl.x_left)}, q{sl.x_right, arc_y(c, sl.x_right)};
      for (const slope::Crack& k : s.cracks) {
        height -= vertical_length_in_crack(k, xm, sl.y_base, sl.y_top);
        f += segment_fraction_in_crack(k, p, q);
      }
      height = std::max(0.0, height);
      f = std::min(1.0, f);
    }
    sl.crack_fraction = f;
    if (!s.layers) {
      sl.weight = s.unit_weight * b * height;
      sl.cohesion = coh;
      sl.tan_phi = tan_phi;
    } else {
      const slope::Scene& layers = *s.layers;
      const slope::Material& base = layers.materials[layers.material_at({xm, sl.y_base})];
      if (base.model != slope::MaterialModel::drucker_prager)
        return fail("slip surface through an elastic material");
      sl.cohesion = base.cohesion / srf;
      sl.tan_phi = std::tan(base.friction_angle * kPi / 180.0) / srf;
      // gamma over the column by the midpoint rule, scaled to the height left by the cracks.
      const double column = sl.y_top - sl.y_base;
      double gamma = 0.0;
      for (int k = 0; k < kColumnSamples; ++k) {
        const double y = sl.y_base + (k + 0.5) * column / kColumnSamples;
        gamma += layers.materials[layers.material_at({xm, y})].density;
      }
      gamma *= std::hypot(layers.gravity[0], layers.gravity[1]) / kColumnSamples;
      sl.weight = gamma * b * height;
    }
    driving += sl.weight * (xc - xm) / R;
  }
  const double total_weight = [&] {
    double w = 0;
    for (const Slice& sl : ev.slices) w += sl.weight;
    return w;
  }();
  if (!(total_weight > 0)) return fail("no material above the circle");
  if (std::abs(driving) <= 1e-12 * total_weight) return fail("no driving moment");
  ev.direction = driving > 0 ? 1 : -1;
  if (crack_end >= 0 && ev.direction != -crack_side)
    return fail("the mass would slide into the crack, not away from it");
  for (Slice& sl : ev.slices) {
    const double xm = 0.5 * (sl.x_left + sl.x_right);
    const double sin_a = ev.direction * (xc - xm) / R;
    sl.alpha = std::asin(std::clamp(sin_a, -1.0, 1.0));
  }
  const double D = std::abs(driving);  // sum W sin(alpha) > 0

  // Initial value: the ordinary (Fellenius) method, F0 = sum[c l + W cos(alpha) tan(phi)] / sum W sin(alpha).
  double F = 0.0;
  for (const Slice& sl : ev.slices) {
    const double g = 1.0 - sl.crack_fraction;
    F += (sl.cohesion * g * b / std::cos(sl.alpha) + sl.weight * std::cos(sl.alpha) * sl.tan_phi * g);
  }
  F = F / D;
  if (!(F > 1e-6)) F = 1.0;
  // Fixed point F <- sum[(c_i b + W tan(phi_i)) / m_alpha] / sum W sin(alpha),
  // m_alpha = cos(alpha) + sin(alpha) tan(phi_i) / F.
  bool converged = false;
  for (int it = 1; it <= o.max_iterations; ++it) {
    double num = 0.0;
    for (const Slice& sl : ev.slices) {
      const double g = 1.0 - sl.crack_fraction;
      const double m = std::cos(sl.alpha) + std::sin(sl.alpha) * sl.tan_phi * g / F;
      if (!(m > 1e-9)) return fail("m_alpha <= 0");
      num += (sl.cohesion * g * b + sl.weight * sl.tan_phi * g) / m;
    }
    const double Fn = num / D;
    ev.iterations = it;
    if (!(Fn > 0) || !std::isfinite(Fn)) return fail("iteration diverged");
    const bool done = std::abs(Fn - F) <= o.tolerance * Fn;
    F = Fn;
    if (done) {
      converged = true;
      break;
    }
  }
  if (!converged) return fail("iteration did not converge");
  for (Slice& sl : ev.slices) {
    sl.m_alpha = std::cos(sl.alpha) + std::sin(sl.alpha) * sl.tan_phi * (1.0 - sl.crack_fraction) / F;
    // Where the base rises in the slide direction (alpha < 0, near the toe) a small m_alpha makes
    // the base normal force, and F, unreliable (Whitman & Bailey 1967): reject such circles.
    if (sl.alpha < 0 && sl.weight > 0 && sl.m_alpha < o.min_m_alpha) return fail("m_alpha below the limit at the toe");
  }
  ev.fos = F;
  ev.valid = true;
  ev.tension_crack = crack_end;

  // Slip surface, entry (back, upper end) -> exit (front).
  std::vector<Vec2> arc;
  for (int i = 0; i <= n; ++i) {
    const double x = i < n ? ev.slices[i].x_left : xb;
    arc.push_back({x, arc_y(c, x)});
  }
  if (ev.direction < 0) std::reverse(arc.begin(), arc.end());
  if (crack_end >= 0) arc.insert(arc.begin(), crack_top);
  ev.slip_surface = arc;
  ev.entry = arc.front();
  ev.exit = arc.back();
  return ev;
}

// Ground surface as a polyline parameterised by arc length (jumps are vertical segments).
struct SurfacePath {
  std::vector<Vec2> p;
  std::vector<double> s;  // cumulative length
  // With free end faces, the domain's vertical ends below the ground are part of the path, so a
  // slip surface may end on them.
  SurfacePath(const Slope& sl, const Options& o) : p(sl.surface.points) {
    const double x0 = sl.surface.x_min(), x1 = sl.surface.x_max();
    const double b0 = sl.base(x0, false), b1 = sl.base(x1, false);
    if (o.free_left_end && b0 < p.front()[1]) p.insert(p.begin(), Vec2{x0, b0});
    if (o.free_right_end && b1 < p.back()[1]) p.push_back(Vec2{x1, b1});
    s.push_back(0.0);
    for (size_t k = 1; k < p.size(); ++k)
      s.push_back(s.back() + std::hypot(p[k][0] - p[k - 1][0], p[k][1] - p[k - 1][1]));
  }
  double length() const { return s.back(); }
  Vec2 at(double u) const {
    const double t = std::clamp(u, 0.0, 1.0) * length();
    size_t k = std::upper_bound(s.begin(), s.end(), t) - s.begin();
    if (k >= s.size()) return p.back();
    if (k == 0) return p.front();
    const double seg = s[k] - s[k - 1];
    const double w = seg > 0 ? (t - s[k - 1]) / seg : 0.0;
    return {p[k - 1][0] + w * (p[k][0] - p[k - 1][0]), p[k - 1][1] + w * (p[k][1] - p[k - 1][1])};
  }
};

struct Candidate {
  double fos = kInf;
  double ua = 0, ub = 0, sag = 0;
};

}  // namespace

double Envelope::operator()(double x, bool upper) const {
  const auto& p = points;
  if (x <= p.front()[0]) return p.front()[1];
  if (x >= p.back()[0]) return p.back()[1];
  const size_t k = std::upper_bound(p.begin(), p.end(), x, [](double v, const Vec2& q) { return v < q[0]; }) -
                   p.begin();  // p[k].x > x >= p[k-1].x
  const Vec2& a = p[k - 1];
  const Vec2& b = p[k];
  double y = a[1] + (x - a[0]) * (b[1] - a[1]) / (b[0] - a[0]);
  if (a[0] == x && k >= 2 && p[k - 2][0] == x) y = upper ? std::max(y, p[k - 2][1]) : std::min(y, p[k - 2][1]);
  return y;
}

Envelope polygon_envelope(const std::vector<Vec2>& poly, bool upper) {
  if (poly.size() < 3) throw std::invalid_argument("polygon_envelope: fewer than 3 vertices");
  std::vector<double> xs;
  for (const Vec2& v : poly) xs.push_back(v[0]);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  Envelope env;
  auto push = [&](const Vec2& q) {
    if (!env.points.empty()) {
      const Vec2& last = env.points.back();
      if (last[0] == q[0] && std::abs(last[1] - q[1]) <= 1e-12 * (1 + std::abs(q[1]))) return;
    }
    env.points.push_back(q);
  };
  for (size_t i = 0; i + 1 < xs.size(); ++i) {
    const double x0 = xs[i], x1 = xs[i + 1], xm = 0.5 * (x0 + x1);
    // Between consecutive vertex abscissae the edges of a simple polygon do not cross, so one
    // edge is the envelope over the whole interval: pick it at the midpoint.
    double best = upper ? -kInf : kInf;
    size_t best_e = poly.size();
    for (size_t e = 0; e < poly.size(); ++e) {
      const Vec2& a = poly[e];
      const Vec2& b = poly[(e + 1) % poly.size()];
      if (std::min(a[0], b[0]) > xm || std::max(a[0], b[0]) < xm || a[0] == b[0]) continue;
      const double y = a[1] + (xm - a[0]) * (b[1] - a[1]) / (b[0] - a[0]);
      if (upper ? y > best : y < best) {
        best = y;
        best_e = e;
      }
    }
    const Vec2& a = poly[best_e];
    const Vec2& b = poly[(best_e + 1) % poly.size()];
    auto at = [&](double x) { return a[1] + (x - a[0]) * (b[1] - a[1]) / (b[0] - a[0]); };
    push({x0, at(x0)});
    push({x1, at(x1)});
  }
  return env;
}

Slope make_slope(const std::vector<Vec2>& polygon, double unit_weight, double cohesion, double friction_angle_deg) {
  Slope s;
  s.surface = polygon_envelope(polygon, true);
  s.base = polygon_envelope(polygon, false);
  s.unit_weight = unit_weight;
  s.cohesion = cohesion;
  s.friction_angle = friction_angle_deg;
  return s;
}

Slope slope_from_scene(const slope::Scene& scene) {
  const double g = std::hypot(scene.gravity[0], scene.gravity[1]);
  Slope s = make_slope(scene.polygon, scene.material.density * g, scene.material.cohesion,
                       scene.material.friction_angle);
  s.cracks = scene.cracks;
  if (scene.layered()) s.layers = std::make_shared<const slope::Scene>(scene);
  return s;
}

double segment_fraction_in_crack(const slope::Crack& crack, const Vec2& p, const Vec2& q) {
  double lo = 0.0, hi = 1.0;
  if (!clip_to_crack(crack, p, {q[0] - p[0], q[1] - p[1]}, &lo, &hi)) return 0.0;
  return hi - lo;
}

double vertical_length_in_crack(const slope::Crack& crack, double x, double y0, double y1) {
  double lo = y0, hi = y1;
  if (!(y1 > y0) || !clip_to_crack(crack, {x, 0.0}, {0.0, 1.0}, &lo, &hi)) return 0.0;
  return hi - lo;
}

bool circle_through(const Vec2& p, const Vec2& q, double sag_ratio, Circle* out) {
  Vec2 a = p, b = q;
  if (a[0] > b[0]) std::swap(a, b);
  const double dx = b[0] - a[0], dy = b[1] - a[1], L = std::hypot(dx, dy);
  if (!(L > 0) || !(sag_ratio > 0)) return false;
  const double h = sag_ratio * L;
  const double R = (0.25 * L * L + h * h) / (2.0 * h);
  // Unit normal of the chord pointing up (the arc bulges below the chord): (-dy, dx) / L.
  const double nx = -dy / L, ny = dx / L;
  out->radius = R;
  out->centre = {0.5 * (a[0] + b[0]) + (R - h) * nx, 0.5 * (a[1] + b[1]) + (R - h) * ny};
  return true;
}

Evaluation bishop_fos(const Slope& s, const Circle& c, double x_from, double x_to, const Options& o, double srf) {
  if (x_from > x_to) std::swap(x_from, x_to);
  Evaluation best = evaluate_mass(s, c, x_from, x_to, -1, 0, {}, o, srf);
  if (!o.tension_cracks) return best;
  for (size_t k = 0; k < s.cracks.size(); ++k) {
    const slope::Crack& cr = s.cracks[k];
    Vec2 top;
    if (!surface_open(s, cr, &top)) continue;
    // Circle / crack centreline: |a + t (b - a) - centre|^2 = R^2.
    const double ex = cr.b[0] - cr.a[0], ey = cr.b[1] - cr.a[1];
    const double fx = cr.a[0] - c.centre[0], fy = cr.a[1] - c.centre[1];
    const double A = ex * ex + ey * ey, B = 2 * (fx * ex + fy * ey), C = fx * fx + fy * fy - c.radius * c.radius;
    const double disc = B * B - 4 * A * C;
    if (disc < 0) continue;
    for (double t : {(-B - std::sqrt(disc)) / (2 * A), (-B + std::sqrt(disc)) / (2 * A)}) {
      if (t < 0 || t > 1) continue;
      const Vec2 P{cr.a[0] + t * ex, cr.a[1] + t * ey};
      if (P[1] > c.centre[1] || P[0] <= x_from || P[0] >= x_to || P[1] >= s.surface(P[0])) continue;
      // Keep the mass on either side of the crack; it must slide away from the crack.
      for (int side : {-1, 1}) {
        Evaluation e = side < 0 ? evaluate_mass(s, c, P[0], x_to, int(k), -1, top, o, srf)
                                : evaluate_mass(s, c, x_from, P[0], int(k), 1, top, o, srf);
        if (e.valid && (!best.valid || e.fos < best.fos)) best = std::move(e);
      }
    }
  }
  return best;
}

SearchResult search(const Slope& s, const SearchOptions& so, double srf) {
  SearchResult res;
  const SurfacePath path(s, so.evaluation);
  const double xtol = 1e-9 * slope_scale(s);
  auto evaluate = [&](double ua, double ub, double sag, Evaluation* out) -> double {
    ++res.evaluations;
    if (ua > ub) std::swap(ua, ub);
    const Vec2 p = path.at(ua), q = path.at(ub);
    if (q[0] - p[0] <= xtol) return kInf;
    Circle c;
    if (!circle_through(p, q, sag, &c)) return kInf;
    // Both ends on the lower half of the circle, so the slip surface is a function y(x).
    if (c.centre[1] < std::max(p[1], q[1])) return kInf;
    Evaluation e = bishop_fos(s, c, p[0], q[0], so.evaluation, srf);
    if (!e.valid) return kInf;
    if (out) *out = std::move(e);
    return out ? out->fos : e.fos;
  };

  // Coarse grid: uniform in arc length plus the surface's breakpoints (crest, toe).
  std::vector<double> us;
  const int N = std::max(3, so.surface_points);
  for (int i = 0; i < N; ++i) us.push_back(double(i) / (N - 1));
  for (size_t k = 0; k < path.s.size(); ++k) us.push_back(path.s[k] / path.length());
  std::sort(us.begin(), us.end());
  us.erase(std::unique(us.begin(), us.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }), us.end());
  std::vector<Candidate> cands;
  for (size_t i = 0; i < us.size(); ++i)
    for (size_t j = i + 1; j < us.size(); ++j)
      for (double sag : so.sag_ratios) {
        const double f = evaluate(us[i], us[j], sag, nullptr);
        if (std::isfinite(f)) cands.push_back({f, us[i], us[j], sag});
      }
  if (cands.empty()) return res;
  std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) { return a.fos < b.fos; });
  std::vector<Candidate> starts;
  const double du0 = 1.0 / (N - 1);
  for (const Candidate& c : cands) {
    bool distinct = true;
    for (const Candidate& t : starts)
      if (std::abs(c.ua - t.ua) <= 2 * du0 && std::abs(c.ub - t.ub) <= 2 * du0 && std::abs(c.sag - t.sag) <= 0.1)
        distinct = false;
    if (distinct) starts.push_back(c);
    if (int(starts.size()) >= std::max(1, so.starts)) break;
  }

  // Compass (pattern) search in (ua, ub, sag); steps halve when no move improves.
  Candidate best;
  const double sag_max = 0.5;
  for (Candidate x : starts) {
    double step[3] = {du0, du0, 0.05};
    while (std::max({step[0], step[1], step[2]}) > so.step_tolerance) {
      bool moved = false;
      for (int d = 0; d < 3 && !moved; ++d)
        for (int sign : {1, -1}) {
          Candidate y = x;
          double* v = d == 0 ? &y.ua : d == 1 ? &y.ub : &y.sag;
          *v += sign * step[d];
          if (d < 2) *v = std::clamp(*v, 0.0, 1.0);
          else *v = std::clamp(*v, so.min_sag_ratio, sag_max);
          if (y.ua >= y.ub) continue;
          y.fos = evaluate(y.ua, y.ub, y.sag, nullptr);
          if (y.fos < x.fos) {
            x = y;
            moved = true;
            break;
          }
        }
      if (!moved)
        for (double& st : step) st *= 0.5;
    }
    if (x.fos < best.fos) best = x;
  }
  Evaluation e;
  evaluate(best.ua, best.ub, best.sag, &e);
  Vec2 p = path.at(best.ua), q = path.at(best.ub);
  circle_through(p, q, best.sag, &res.circle);
  res.found = e.valid;
  res.fos = e.fos;
  res.critical = std::move(e);
  return res;
}

double strength_reduction_factor(const Slope& s, const SearchOptions& o, double lo, double hi, double tol) {
  auto g = [&](double srf) { return search(s, o, srf).fos - 1.0; };
  double glo = g(lo), ghi = g(hi);
  if (!(glo > 0 && ghi < 0)) throw std::runtime_error("strength_reduction_factor: [lo, hi] does not bracket FOS = 1");
  while (hi - lo > tol) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace lem
