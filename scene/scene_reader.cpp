// Parses and validates scene files (TOML) into slope::Scene.
//
// Strict by design: an unknown key, a value of the wrong type or an impossible value is a
// SceneError naming the file and the dotted key. Overrides ("sph.dx = 0.08") are merged into
// the parsed table before validation, so they obey the same rules.
#include "scene.h"
#include "toml_precheck.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace slope {

SceneError::SceneError(const std::string& file, const std::string& key, const std::string& message)
    : std::runtime_error(file + ": " + key + ": " + message), file_(file), key_(key) {}

namespace {

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// A view of one TOML table that records which keys were read, so that unknown keys are caught.
class TableReader {
public:
  TableReader(const std::string& file, const std::string& prefix, const toml::table* table)
      : file_(file), prefix_(prefix), table_(table) {}

  std::string key(const std::string& k) const { return prefix_.empty() ? k : prefix_ + "." + k; }
  [[noreturn]] void fail(const std::string& k, const std::string& msg) const {
    throw SceneError(file_, key(k), msg);
  }
  bool has(const std::string& k) {
    used_.insert(k);
    return table_ && table_->contains(k);
  }
  const toml::node* node(const std::string& k) {
    used_.insert(k);
    return table_ ? table_->get(k) : nullptr;
  }

  double number(const std::string& k, double fallback, bool required = false) {
    const toml::node* n = node(k);
    if (!n) {
      if (required) fail(k, "missing (required)");
      return fallback;
    }
    double v = 0.0;
    if (auto d = n->value_exact<double>()) v = *d;
    else if (auto i = n->value_exact<int64_t>()) v = static_cast<double>(*i);
    else fail(k, "expected a number");
    if (!std::isfinite(v)) fail(k, "must be a finite number (got " + format_number(v) + ")");
    return v;
  }
  // An integer in [lo, hi]: read as 64 bits and range-checked before narrowing to int.
  int integer(const std::string& k, int fallback, int64_t lo, int64_t hi) {
    const toml::node* n = node(k);
    if (!n) return fallback;
    auto v = n->value_exact<int64_t>();
    if (!v) fail(k, "expected an integer");
    if (*v < lo || *v > hi)
      fail(k, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " +
                  std::to_string(*v) + ")");
    return static_cast<int>(*v);
  }
  bool boolean(const std::string& k, bool fallback) {
    const toml::node* n = node(k);
    if (!n) return fallback;
    if (auto v = n->value_exact<bool>()) return *v;
    fail(k, "expected true or false");
  }
  std::string string(const std::string& k, const std::string& fallback, bool required = false) {
    const toml::node* n = node(k);
    if (!n) {
      if (required) fail(k, "missing (required)");
      return fallback;
    }
    if (auto v = n->value_exact<std::string>()) return *v;
    fail(k, "expected a string");
  }
  template <typename Enum>
  Enum choice(const std::string& k, Enum fallback,
              const std::vector<std::pair<std::string, Enum>>& options) {
    const toml::node* n = node(k);
    if (!n) return fallback;
    auto v = n->value_exact<std::string>();
    std::string allowed;
    for (const auto& [name, value] : options) {
      if (v && *v == name) return value;
      allowed += (allowed.empty() ? "" : ", ") + name;
    }
    fail(k, (v ? "unknown value '" + *v + "'" : std::string("expected a string")) +
                " (allowed: " + allowed + ")");
  }
  Vec2 point(const std::string& k, const Vec2& fallback, bool required = false) {
    const toml::node* n = node(k);
    if (!n) {
      if (required) fail(k, "missing (required)");
      return fallback;
    }
    return to_point(n, k);
  }
  // `what` names the point in messages ("vertex 3"); empty for a single point.
  Vec2 to_point(const toml::node* n, const std::string& k, const std::string& what = "") const {
    const toml::array* a = n->as_array();
    if (!a || a->size() != 2) fail(k, "expected a point [x, y]");
    Vec2 p{};
    for (int d = 0; d < 2; ++d) {
      const toml::node& e = *a->get(d);
      if (auto v = e.value_exact<double>()) p[d] = *v;
      else if (auto w = e.value_exact<int64_t>()) p[d] = static_cast<double>(*w);
      else fail(k, "expected a point [x, y] of numbers");
    }
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
      fail(k, (what.empty() ? std::string("point") : what) + " (" + format_number(p[0]) + ", " +
                  format_number(p[1]) + ") is not finite");
    return p;
  }
  std::vector<Vec2> points(const std::string& k, bool required) {
    const toml::node* n = node(k);
    if (!n) {
      if (required) fail(k, "missing (required)");
      return {};
    }
    const toml::array* a = n->as_array();
    if (!a) fail(k, "expected an array of points [[x, y], ...]");
    std::vector<Vec2> pts;
    for (const toml::node& e : *a) pts.push_back(to_point(&e, k, "vertex " + std::to_string(pts.size())));
    return pts;
  }

  // Every key of the table must have been read.
  void finish() const {
    if (!table_) return;
    for (const auto& [k, v] : *table_) {
      std::string name(k.str());
      if (!used_.count(name)) fail(name, "unknown key");
    }
  }

private:
  std::string file_, prefix_;
  const toml::table* table_;
  std::set<std::string> used_;
};

// Merges `src` into `dst`: tables merge recursively, other values replace.
void merge_tables(toml::table& dst, const toml::table& src) {
  for (const auto& [k, v] : src) {
    toml::node* existing = dst.get(k);
    if (existing && existing->is_table() && v.is_table()) {
      merge_tables(*existing->as_table(), *v.as_table());
    } else {
      dst.insert_or_assign(k, v);
    }
  }
}

// Upper limits beyond which a run cannot be made (docs/input_validation.md).
constexpr double kMaxSimulatedTime = 1e4;  // s, sph.end_time and sph.geostatic_time each
constexpr double kMaxSnapshots = 1e5;      // (end_time + geostatic_time) / output_interval
constexpr double kMaxSrf = 1e3;            // strength_reduction.srf and .max
constexpr double kMaxGravity = 1e7;        // m/s^2, each component of loading.gravity
constexpr double kMaxInitialVelocity = 1e4;  // m/s, each component of loading.initial_velocity
constexpr double kMaxSteps = 1e9;            // SPH steps a scene may ask for (sph.cfl, sph.end_time)
constexpr uintmax_t kMaxSceneFileBytes = 16u << 20;

double signed_area(const std::vector<Vec2>& poly) {
  double a = 0.0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % poly.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

double distance_to_polygon(const std::vector<Vec2>& poly, const Vec2& p) {
  double d = INFINITY;
  for (size_t i = 0; i < poly.size(); ++i)
    d = std::min(d, distance_to_segment(p, poly[i], poly[(i + 1) % poly.size()]));
  return d;
}

// Sign of the turn a -> b -> c: +1 left, -1 right, 0 collinear (within `eps`, an area).
int orientation(const Vec2& a, const Vec2& b, const Vec2& c, double eps) {
  const double o = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  return o > eps ? 1 : (o < -eps ? -1 : 0);
}

// Whether c, collinear with a-b, lies within the segment's bounding box.
bool on_segment(const Vec2& a, const Vec2& b, const Vec2& c, double tol) {
  return c[0] >= std::min(a[0], b[0]) - tol && c[0] <= std::max(a[0], b[0]) + tol &&
         c[1] >= std::min(a[1], b[1]) - tol && c[1] <= std::max(a[1], b[1]) + tol;
}

// Whether the closed segments p1-p2 and q1-q2 share a point (touching counts).
bool segments_meet(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2, double eps, double tol) {
  const int o1 = orientation(p1, p2, q1, eps), o2 = orientation(p1, p2, q2, eps);
  const int o3 = orientation(q1, q2, p1, eps), o4 = orientation(q1, q2, p2, eps);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && on_segment(p1, p2, q1, tol)) || (o2 == 0 && on_segment(p1, p2, q2, tol)) ||
         (o3 == 0 && on_segment(q1, q2, p1, tol)) || (o4 == 0 && on_segment(q1, q2, p2, tol));
}

constexpr size_t kMaxPolygonVertices = 10000;
constexpr size_t kMaxMaterials = 255;  // SPH stores a particle's material in one byte

// geometry.polygon must be a simple polygon: finite vertices (checked when read), no vertex
// repeated, no two edges meeting except neighbours at their shared vertex, positive area.
void check_simple_polygon(TableReader& r, const std::vector<Vec2>& poly) {
  const size_t n = poly.size();
  if (n < 3) r.fail("polygon", "needs at least 3 vertices (got " + std::to_string(n) + ")");
  if (n > kMaxPolygonVertices)
    r.fail("polygon", "has " + std::to_string(n) + " vertices, more than " + std::to_string(kMaxPolygonVertices));
  const BoundingBox b = bounding_box(poly);
  const double extent = std::max(b.xmax - b.xmin, b.ymax - b.ymin);
  const double tol = 1e-9 * extent, eps = 1e-12 * extent * extent;
  auto vertex = [&](size_t i) {
    return "vertex " + std::to_string(i) + " (" + format_number(poly[i][0]) + ", " + format_number(poly[i][1]) + ")";
  };
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if (std::abs(poly[i][0] - poly[j][0]) <= tol && std::abs(poly[i][1] - poly[j][1]) <= tol)
        r.fail("polygon", vertex(j) + " repeats vertex " + std::to_string(i) +
                              " (list each vertex once; the polygon closes itself)");
  if (!(std::abs(signed_area(poly)) > 1e-12 * extent * extent)) r.fail("polygon", "has zero area");
  for (size_t i = 0; i < n; ++i) {
    const Vec2 &a = poly[i], &b2 = poly[(i + 1) % n], &c = poly[(i + 2) % n];
    // Neighbouring edges may only share their vertex: no fold back along the same line.
    if (orientation(a, b2, c, eps) == 0 &&
        (c[0] - b2[0]) * (b2[0] - a[0]) + (c[1] - b2[1]) * (b2[1] - a[1]) < 0)
      r.fail("polygon", "self-intersects: the edge from " + vertex((i + 1) % n) + " folds back along the edge before it");
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      if (segments_meet(a, b2, poly[j], poly[(j + 1) % n], eps, tol))
        r.fail("polygon", "self-intersects: edge " + std::to_string(i) + " (from " + vertex(i) + ") meets edge " +
                              std::to_string(j) + " (from " + vertex(j) + "); it must be a simple polygon");
    }
  }
}

void read_geometry(TableReader& r, Scene& s) {
  s.polygon = r.points("polygon", true);
  check_simple_polygon(r, s.polygon);
  const double area = signed_area(s.polygon);
  if (area < 0) std::reverse(s.polygon.begin(), s.polygon.end());  // keep it counter-clockwise
  if (r.has("feature_point")) {
    s.feature_point = r.point("feature_point", {});
    s.has_feature_point = true;
  }
  r.finish();
}

// `named`: a [[material]] table, whose `name` is required; the one-table form [material] has none.
void read_material(TableReader& r, Material& m, bool named) {
  if (named) {
    m.name = r.string("name", "", true);
    if (m.name.empty()) r.fail("name", "must not be empty");
  }
  m.model = r.choice<MaterialModel>("model", MaterialModel::elastic,
                                    {{"elastic", MaterialModel::elastic},
                                     {"drucker_prager", MaterialModel::drucker_prager}});
  m.density = r.number("density", 0.0, true);
  m.youngs_modulus = r.number("youngs_modulus", 0.0, true);
  m.poisson_ratio = r.number("poisson_ratio", 0.0, true);
  const bool plastic = m.model == MaterialModel::drucker_prager;
  m.cohesion = r.number("cohesion", 0.0, plastic);
  m.friction_angle = r.number("friction_angle", 0.0, plastic);
  m.dilatancy_angle = r.number("dilatancy_angle", 0.0);
  m.fit = r.choice<MohrCoulombFit>("mc_fit", MohrCoulombFit::eq14,
                                   {{"eq14", MohrCoulombFit::eq14},
                                    {"plane_strain_psi0", MohrCoulombFit::plane_strain_psi0}});
  if (!(m.density > 0 && m.density <= 1e5))
    r.fail("density", "must be in (0, 1e5] kg/m^3 (got " + format_number(m.density) + ")");
  if (!(m.youngs_modulus > 0 && m.youngs_modulus <= 1e13))
    r.fail("youngs_modulus", "must be in (0, 1e13] Pa (got " + format_number(m.youngs_modulus) + ")");
  if (!(m.poisson_ratio >= 0 && m.poisson_ratio < 0.5))
    r.fail("poisson_ratio", "must be in [0, 0.5) (got " + format_number(m.poisson_ratio) + ")");
  if (!(m.cohesion >= 0 && m.cohesion <= 1e12))
    r.fail("cohesion", "must be in [0, 1e12] Pa (got " + format_number(m.cohesion) + ")");
  if (!(m.friction_angle >= 0 && m.friction_angle < 90))
    r.fail("friction_angle", "must be in [0, 90) degrees (got " + format_number(m.friction_angle) + ")");
  if (!(m.dilatancy_angle >= 0 && m.dilatancy_angle <= m.friction_angle))
    r.fail("dilatancy_angle",
           "must be in [0, friction_angle] degrees (got " + format_number(m.dilatancy_angle) + ")");
  if (m.fit == MohrCoulombFit::plane_strain_psi0 && m.dilatancy_angle != 0.0)
    r.fail("mc_fit", "plane_strain_psi0 requires dilatancy_angle = 0");
  r.finish();
}

// A band's limit: at least two vertices, x strictly increasing.
std::vector<Vec2> read_polyline(TableReader& r, const std::string& k) {
  std::vector<Vec2> line = r.points(k, false);
  if (line.empty()) return line;
  if (line.size() < 2) r.fail(k, "a polyline needs at least 2 vertices (got " + std::to_string(line.size()) + ")");
  if (line.size() > kMaxPolygonVertices)
    r.fail(k, "has " + std::to_string(line.size()) + " vertices, more than " + std::to_string(kMaxPolygonVertices));
  for (size_t i = 1; i < line.size(); ++i)
    if (!(line[i][0] > line[i - 1][0]))
      r.fail(k, "vertex " + std::to_string(i) + " (" + format_number(line[i][0]) + ", " + format_number(line[i][1]) +
                    "): x must increase along the polyline");
  return line;
}

// One [[region]] table: the material it names (an index into `materials`) and its shape.
Region read_region(TableReader& r, const std::vector<Material>& materials, size_t index) {
  Region g;
  g.name = r.string("name", "region " + std::to_string(index + 1));
  const std::string name = r.string("material", "", true);
  auto it = std::find_if(materials.begin(), materials.end(), [&](const Material& m) { return m.name == name; });
  if (it == materials.end()) {
    std::string known;
    for (const Material& m : materials) known += (known.empty() ? "" : ", ") + m.name;
    r.fail("material", "unknown material '" + name + "' (the [[material]] names: " + known + ")");
  }
  g.material = static_cast<int>(it - materials.begin());
  if (r.has("polygon")) {
    if (r.has("top") || r.has("bottom"))
      r.fail("polygon", "give a region either a polygon or a band (top and/or bottom), not both");
    g.polygon = r.points("polygon", true);
    check_simple_polygon(r, g.polygon);
    if (signed_area(g.polygon) < 0) std::reverse(g.polygon.begin(), g.polygon.end());
  } else {
    g.top = read_polyline(r, "top");
    g.bottom = read_polyline(r, "bottom");
    if (g.top.empty() && g.bottom.empty())
      r.fail("polygon", "missing: a region is a polygon, or a band below `top` and/or above `bottom`");
  }
  r.finish();
  return g;
}

// The regions must lie in the domain, cover it and not overlap. A polygon's vertices must lie in
// the domain and a band's polylines span its width; cover and overlap are checked at the points
// of a lattice, 400 across the domain's larger side (a sliver thinner than that may escape; a
// solver gives a point on no region the nearest region's material, Scene::material_at).
void validate_regions(const std::string& file, const Scene& s) {
  if (s.regions.size() == 1 && s.regions[0].polygon.empty() && s.regions[0].top.empty() &&
      s.regions[0].bottom.empty())
    return;  // the whole domain
  const auto [xmin, xmax, ymin, ymax] = bounding_box(s.polygon);
  const double extent = std::max(xmax - xmin, ymax - ymin), tol = 1e-9 * extent;
  auto key = [](size_t i, const std::string& k) { return "region[" + std::to_string(i) + "]." + k; };
  auto where = [](const Vec2& p) { return "(" + format_number(p[0]) + ", " + format_number(p[1]) + ")"; };
  for (size_t i = 0; i < s.regions.size(); ++i) {
    const Region& g = s.regions[i];
    for (size_t v = 0; v < g.polygon.size(); ++v)
      if (!point_in_polygon(s.polygon, g.polygon[v]) && distance_to_polygon(s.polygon, g.polygon[v]) > tol)
        throw SceneError(file, key(i, "polygon"), "vertex " + std::to_string(v) + " " + where(g.polygon[v]) +
                                                      " lies outside the domain (geometry.polygon)");
    for (const auto& [k, line] : {std::pair<std::string, const std::vector<Vec2>&>{"top", g.top}, {"bottom", g.bottom}})
      if (!line.empty() && (line.front()[0] > xmin + tol || line.back()[0] < xmax - tol))
        throw SceneError(file, key(i, k), "runs over x in [" + format_number(line.front()[0]) + ", " +
                                              format_number(line.back()[0]) + "]; it must span the domain's [" +
                                              format_number(xmin) + ", " + format_number(xmax) + "]");
  }
  const double step = extent / 400.0;
  // Offsets away from the lattice's half-cells, so that a sample rarely lands on an interface
  // drawn on round coordinates.
  const double off = 0.5 + 1.0 / (10.0 * M_PI);
  const long ni = std::max(1L, std::lround((xmax - xmin) / step)), nj = std::max(1L, std::lround((ymax - ymin) / step));
  std::vector<long> hits(s.regions.size(), 0);
  for (long j = 0; j < nj; ++j)
    for (long i = 0; i < ni; ++i) {
      const Vec2 p{xmin + (i + off) * (xmax - xmin) / ni, ymin + (j + off) * (ymax - ymin) / nj};
      if (!point_in_polygon(s.polygon, p)) continue;
      long first = -1;
      for (size_t r = 0; r < s.regions.size(); ++r) {
        if (!s.regions[r].contains(p)) continue;
        if (first >= 0)
          throw SceneError(file, "region[" + std::to_string(r) + "]",
                           "overlaps region[" + std::to_string(first) + "] ('" + s.regions[first].name + "') at " +
                               where(p));
        first = static_cast<long>(r);
        ++hits[r];
      }
      if (first < 0)
        throw SceneError(file, "region", "no region covers the point " + where(p) + " of the domain");
    }
  for (size_t r = 0; r < s.regions.size(); ++r)
    if (hits[r] == 0)
      throw SceneError(file, "region[" + std::to_string(r) + "]",
                       "('" + s.regions[r].name + "') covers no part of the domain");
}

void read_sph(TableReader& r, SphSettings& s) {
  s.dx = r.number("dx", 0.0, true);
  s.h_over_dx = r.number("h_over_dx", s.h_over_dx);
  s.kernel = r.choice<KernelType>("kernel", s.kernel,
                                  {{"cubic_spline", KernelType::cubic_spline},
                                   {"wendland_c2", KernelType::wendland_c2}});
  s.kernel_correction = r.choice<KernelCorrection>("kernel_correction", s.kernel_correction,
                                                   {{"none", KernelCorrection::none},
                                                    {"bonet_lok", KernelCorrection::bonet_lok}});
  s.cfl = r.number("cfl", s.cfl);
  s.viscosity_alpha = r.number("viscosity_alpha", s.viscosity_alpha);
  s.viscosity_beta = r.number("viscosity_beta", s.viscosity_beta);
  s.wall_viscosity_alpha = r.number("wall_viscosity_alpha", s.wall_viscosity_alpha);
  s.artificial_stress = r.number("artificial_stress", s.artificial_stress);
  s.plastic_factor = r.boolean("plastic_factor", s.plastic_factor);
  s.plastic_factor_strain = r.number("plastic_factor_strain", s.plastic_factor_strain);
  if (!(s.plastic_factor_strain >= 0)) r.fail("plastic_factor_strain", "must be >= 0");
  s.boundary = r.choice<BoundaryTreatment>("boundary_treatment", s.boundary,
                                           {{"treated", BoundaryTreatment::treated},
                                            {"untreated", BoundaryTreatment::untreated}});
  s.crack_faces = r.choice<CrackFaceModel>("crack_faces", s.crack_faces,
                                           {{"kernel", CrackFaceModel::kernel}, {"cut", CrackFaceModel::cut}});
  s.ghost_range = r.number("ghost_range", s.ghost_range);
  s.end_time = r.number("end_time", s.end_time);
  s.geostatic_time = r.number("geostatic_time", s.geostatic_time);
  s.damping = r.number("damping", s.damping);
  s.output_interval = r.number("output_interval", s.output_interval);
  s.progress_every = r.integer("progress_every", s.progress_every, 0, INT32_MAX);
  s.checkpoint_interval = r.number("checkpoint_interval", s.checkpoint_interval);
  if (!(s.checkpoint_interval >= 0 && s.checkpoint_interval <= 1e6))
    r.fail("checkpoint_interval", "must be in [0, 1e6] s of wall time (got " + format_number(s.checkpoint_interval) + ")");
  s.max_particles = r.number("max_particles", s.max_particles);
  if (!(s.dx > 0)) r.fail("dx", "must be > 0 (got " + format_number(s.dx) + ")");
  if (!(s.h_over_dx >= 1.0 && s.h_over_dx <= 3.0))
    r.fail("h_over_dx", "must be in [1, 3] (got " + format_number(s.h_over_dx) + ")");
  if (!(s.cfl > 0 && s.cfl <= 1.0)) r.fail("cfl", "must be in (0, 1] (got " + format_number(s.cfl) + ")");
  if (!(s.viscosity_alpha >= 0)) r.fail("viscosity_alpha", "must be >= 0");
  if (!(s.viscosity_beta >= 0)) r.fail("viscosity_beta", "must be >= 0");
  if (!(s.wall_viscosity_alpha >= 0)) r.fail("wall_viscosity_alpha", "must be >= 0");
  if (!(s.artificial_stress >= 0 && s.artificial_stress < 1)) r.fail("artificial_stress", "must be in [0, 1)");
  if (!(s.ghost_range >= 1.0 && s.ghost_range <= 3.0)) r.fail("ghost_range", "must be in [1, 3] (in h)");
  if (!(s.end_time >= 0 && s.end_time <= kMaxSimulatedTime))
    r.fail("end_time", "must be in [0, 1e4] s (got " + format_number(s.end_time) + ")");
  if (!(s.geostatic_time >= 0 && s.geostatic_time <= kMaxSimulatedTime))
    r.fail("geostatic_time", "must be in [0, 1e4] s (got " + format_number(s.geostatic_time) + ")");
  if (!(s.end_time + s.geostatic_time > 0)) r.fail("end_time", "the run has zero duration");
  if (!(s.output_interval >= 0)) r.fail("output_interval", "must be >= 0");
  if (s.output_interval > 0 && (s.end_time + s.geostatic_time) / s.output_interval > kMaxSnapshots)
    r.fail("output_interval", "would write more than 1e5 snapshots (got " + format_number(s.output_interval) +
                                  " s for a run of " + format_number(s.end_time + s.geostatic_time) + " s)");
  if (!(s.max_particles >= 1 && s.max_particles <= 1e10))
    r.fail("max_particles", "must be in [1, 1e10] (got " + format_number(s.max_particles) + ")");
  r.finish();
}

// The [fem] table. The element a scene gets when it names none: in plane strain, with degree 2
// and full integration, the 9-node element with its dilatation projected on the linear functions
// of the cell (Q9/P1: quadratic = "lagrange", volumetric_strain = "cell_linear"), the element
// that locks least and lands nearest the exact factors of safety of non-dilatant materials
// (docs/fem_reference.md, Volumetric locking); otherwise the struct's Q8 displacement element
// (plane stress has no volumetric constraint to relax, and reduced integration of the 9-node
// element leaves zero-energy modes). A dilatant material changes that choice once the
// materials are read (read_scene: Q8 with reduced integration).
void read_fem(TableReader& r, FemSettings& f, PlaneMode plane) {
  const bool quadratic_given = r.has("quadratic"), volumetric_given = r.has("volumetric_strain");
  f.element_size = r.number("element_size", f.element_size);
  f.degree = r.integer("degree", f.degree, 1, 2);
  f.max_iterations = r.integer("max_iterations", f.max_iterations, 1, 1000000);
  f.tolerance = r.number("tolerance", f.tolerance);
  f.load_steps = r.integer("load_steps", f.load_steps, 1, 100000);
  f.load_step_cuts = r.integer("load_step_cuts", f.load_step_cuts, 0, 20);
  f.path = r.choice<FemPath>("path", f.path, {{"load_steps", FemPath::load_steps}, {"arc_length", FemPath::arc_length}});
  f.max_cells = r.number("max_cells", f.max_cells);
  f.jump_factor = r.number("jump_factor", f.jump_factor);
  f.integration = r.choice<FemIntegration>("integration", f.integration,
                                           {{"full", FemIntegration::full}, {"reduced", FemIntegration::reduced}});
  f.volumetric_strain = r.choice<FemVolumetricStrain>(
      "volumetric_strain", f.volumetric_strain,
      {{"gauss_point", FemVolumetricStrain::gauss_point}, {"cell_mean", FemVolumetricStrain::cell_mean},
       {"cell_linear", FemVolumetricStrain::cell_linear}});
  f.quadratic = r.choice<FemQuadratic>("quadratic", f.quadratic,
                                       {{"serendipity", FemQuadratic::serendipity}, {"lagrange", FemQuadratic::lagrange}});
  if (f.degree == 2 && f.integration == FemIntegration::full && plane == PlaneMode::strain) {
    if (!quadratic_given) f.quadratic = FemQuadratic::lagrange;
    if (!volumetric_given) f.volumetric_strain = FemVolumetricStrain::cell_linear;
  }
  f.refinement = r.choice<FemRefinement>("refinement", f.refinement,
                                         {{"uniform", FemRefinement::uniform}, {"adaptive", FemRefinement::adaptive}});
  f.refinement_cycles = r.integer("refinement_cycles", f.refinement_cycles, 1, 20);
  f.refinement_rule = r.choice<FemRefinementRule>(
      "refinement_rule", f.refinement_rule,
      {{"fixed_fraction", FemRefinementRule::fixed_fraction}, {"fixed_number", FemRefinementRule::fixed_number}});
  f.refine_fraction = r.number("refine_fraction", f.refine_fraction);
  f.coarsen_fraction = r.number("coarsen_fraction", f.coarsen_fraction);
  f.refinement_indicator = r.choice<FemRefinementIndicator>(
      "refinement_indicator", f.refinement_indicator,
      {{"displacement", FemRefinementIndicator::displacement},
       {"load_increment", FemRefinementIndicator::load_increment},
       {"mechanism", FemRefinementIndicator::mechanism}});
  if (!(f.refine_fraction > 0 && f.refine_fraction <= 1))
    r.fail("refine_fraction", "must be in (0, 1] (got " + format_number(f.refine_fraction) + ")");
  if (!(f.coarsen_fraction >= 0 && f.coarsen_fraction < 1))
    r.fail("coarsen_fraction", "must be in [0, 1) (got " + format_number(f.coarsen_fraction) + ")");
  if (!(f.refine_fraction + f.coarsen_fraction <= 1))
    r.fail("coarsen_fraction", "refine_fraction + coarsen_fraction must be at most 1 (got " +
                                   format_number(f.refine_fraction + f.coarsen_fraction) + ")");
  if (!(f.element_size >= 0)) r.fail("element_size", "must be >= 0");
  if (!(f.tolerance > 0 && f.tolerance < 1)) r.fail("tolerance", "must be in (0, 1)");
  if (!(f.max_cells >= 1 && f.max_cells <= 1e9))
    r.fail("max_cells", "must be in [1, 1e9] (got " + format_number(f.max_cells) + ")");
  if (!(f.jump_factor > 1)) r.fail("jump_factor", "must be > 1 (got " + format_number(f.jump_factor) + ")");
  if (f.integration == FemIntegration::reduced && f.degree < 2)
    r.fail("integration", "reduced integration needs degree = 2 (one Gauss point would leave hourglass modes)");
  if (f.quadratic == FemQuadratic::lagrange && f.integration == FemIntegration::reduced)
    r.fail("integration", "reduced integration of the 9-node element (quadratic = \"lagrange\") leaves zero-energy modes "
                          "(12 strain samples for 15 deformation modes); use full");
  if (f.quadratic == FemQuadratic::lagrange && f.degree != 2)
    r.fail("quadratic", "chooses the quadratic element and needs degree = 2 (got degree " + std::to_string(f.degree) + ")");
  r.finish();
}

void read_strength_reduction(TableReader& r, StrengthReduction& s) {
  s.srf = r.number("srf", s.srf);
  s.plan = r.choice<SrfPlan>("plan", s.plan, {{"bisect", SrfPlan::bisect}, {"paper", SrfPlan::paper}});
  s.min = r.number("min", s.min);
  s.max = r.number("max", s.max);
  s.step = r.number("step", s.step);
  s.tolerance = r.number("tolerance", s.tolerance);
  if (!(s.srf > 0 && s.srf <= kMaxSrf)) r.fail("srf", "must be in (0, 1000] (got " + format_number(s.srf) + ")");
  if (!(s.min > 0)) r.fail("min", "must be > 0");
  if (!(s.max > s.min)) r.fail("max", "must be > min (cannot bracket an empty range)");
  if (!(s.max <= kMaxSrf)) r.fail("max", "must be <= 1000 (got " + format_number(s.max) + ")");
  if (!(s.step > 0 && s.step <= s.max - s.min)) r.fail("step", "must be in (0, max - min]");
  if (!(s.tolerance > 0 && s.tolerance < s.max - s.min)) r.fail("tolerance", "must be in (0, max - min)");
  r.finish();
}

void validate_geometry(const std::string& file, Scene& s) {
  const auto [xmin, xmax, ymin, ymax] = bounding_box(s.polygon);
  const double tol = 1e-9 * std::max(xmax - xmin, ymax - ymin);
  if (s.sph.dx * 2 > std::min(xmax - xmin, ymax - ymin))
    throw SceneError(file, "sph.dx", "larger than half the domain (" + format_number(s.sph.dx) + " m)");

  for (size_t i = 0; i < s.cracks.size(); ++i) {
    const Crack& c = s.cracks[i];
    const std::string key = "crack[" + std::to_string(i) + "]";
    for (const Vec2& p : {c.a, c.b})
      if (!point_in_polygon(s.polygon, p) && distance_to_polygon(s.polygon, p) > tol)
        throw SceneError(file, key, "end point (" + format_number(p[0]) + ", " + format_number(p[1]) +
                                        ") lies outside the domain");
  }
  for (size_t i = 0; i < s.walls.size(); ++i) {
    Wall& w = s.walls[i];
    const std::string key = "wall[" + std::to_string(i) + "]";
    // The wall must lie on one polygon edge; orient it along that edge (counter-clockwise).
    bool found = false;
    for (size_t e = 0; e < s.polygon.size() && !found; ++e) {
      const Vec2& a = s.polygon[e];
      const Vec2& b = s.polygon[(e + 1) % s.polygon.size()];
      double ta, tb;
      if (distance_to_segment(w.a, a, b, &ta) <= tol && distance_to_segment(w.b, a, b, &tb) <= tol &&
          std::abs(ta - tb) > 1e-12) {
        if (ta > tb) {
          std::swap(w.a, w.b);
          std::swap(w.extend_a, w.extend_b);
        }
        found = true;
      }
    }
    if (!found) throw SceneError(file, key, "does not lie on an edge of geometry.polygon");
  }
  if (s.has_feature_point && !point_in_polygon(s.polygon, s.feature_point) &&
      distance_to_polygon(s.polygon, s.feature_point) > s.sph.dx)
    throw SceneError(file, "geometry.feature_point", "lies outside the domain");

  // SPH particle count: about area / dx^2 real particles, on a lattice that spans the polygon's
  // bounding box (sph/src/walls/particle_generator.cpp); refused above sph.max_particles.
  const double dx = s.sph.dx;
  const double estimate = std::abs(signed_area(s.polygon)) / (dx * dx);
  if (estimate > s.sph.max_particles)
    throw SceneError(file, "sph.dx",
                     "would generate about " + format_number(estimate) + " particles at dx = " + format_number(dx) +
                         " m, more than sph.max_particles = " + format_number(s.sph.max_particles) +
                         " (raise sph.max_particles to run it anyway)");
  const double lattice = std::ceil((xmax - xmin) / dx + 1) * std::ceil((ymax - ymin) / dx + 1);
  if (lattice > 10.0 * s.sph.max_particles)
    throw SceneError(file, "sph.dx",
                     "the particle lattice over the bounding box of geometry.polygon has " + format_number(lattice) +
                         " points at dx = " + format_number(dx) + " m, more than 10 * sph.max_particles");
  // SPH step count: the run stage and the geostatic stage at the first step's CFL limit,
  // dt = cfl h / (c_p + |v0|) (sph/src/stepping/sph_solver.cpp), c_p the P-wave speed; a run beyond
  // kMaxSteps would not finish (sph.cfl = 1e-300 stepped until it was killed).
  {
    double cp = 0.0;  // the fastest material's
    for (const Material& m : s.materials) {
      const double M = s.plane == PlaneMode::strain
                           ? m.youngs_modulus * (1 - m.poisson_ratio) /
                                 ((1 + m.poisson_ratio) * (1 - 2 * m.poisson_ratio))
                           : m.youngs_modulus / (1 - m.poisson_ratio * m.poisson_ratio);
      cp = std::max(cp, std::sqrt(M / m.density));
    }
    const double dt = s.sph.cfl * s.sph.h_over_dx * dx / (cp + std::hypot(s.initial_velocity[0], s.initial_velocity[1]));
    const double steps = (s.sph.geostatic_time + s.sph.end_time) / dt;
    if (!(steps <= kMaxSteps))
      throw SceneError(file, s.sph.cfl < SphSettings{}.cfl ? "sph.cfl" : "sph.end_time",
                       "the run would take about " + format_number(steps) + " steps (time " +
                           format_number(s.sph.geostatic_time + s.sph.end_time) + " s at dt = cfl h / c_p = " +
                           format_number(dt) + " s), more than 1e9: raise sph.cfl or shorten sph.end_time");
  }
  // At least one lattice point (the generator's: cell centres from the box's corner) must lie in
  // the material, or SPH has no particle: a sliver thinner than dx, or cracks covering it all.
  const long ni = std::lround((xmax - xmin) / dx), nj = std::lround((ymax - ymin) / dx);
  bool any = false;
  for (long j = 0; j < nj && !any; ++j)
    for (long i = 0; i < ni && !any; ++i)
      any = point_in_material(s, {xmin + (i + 0.5) * dx, ymin + (j + 0.5) * dx});
  if (!any)
    throw SceneError(file, "sph.dx",
                     "no particle at dx = " + format_number(dx) +
                         " m lies in the material (geometry.polygon less the cracks): the domain is thinner "
                         "than dx or covered by cracks");
}

}  // namespace

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b, double* t_out) {
  const double ex = b[0] - a[0], ey = b[1] - a[1];
  const double len2 = ex * ex + ey * ey;
  double t = len2 > 0 ? ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  if (t_out) *t_out = t;
  const double dx = a[0] + t * ex - p[0], dy = a[1] + t * ey - p[1];
  return std::sqrt(dx * dx + dy * dy);
}

BoundingBox bounding_box(const std::vector<Vec2>& polygon) {
  BoundingBox b{INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (const Vec2& p : polygon) {
    b.xmin = std::min(b.xmin, p[0]);
    b.xmax = std::max(b.xmax, p[0]);
    b.ymin = std::min(b.ymin, p[1]);
    b.ymax = std::max(b.ymax, p[1]);
  }
  return b;
}

double Scene::height() const {
  const BoundingBox b = bounding_box(polygon);
  return b.ymax - b.ymin;
}

Scene read_scene(const std::string& path, const std::vector<std::string>& overrides) {
  {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (!fs::exists(st)) throw SceneError(path, "<file>", "does not exist (cannot be opened for reading)");
    if (fs::is_directory(st)) throw SceneError(path, "<file>", "is a directory, not a scene file");
    if (!fs::is_regular_file(st)) throw SceneError(path, "<file>", "is not a regular file");
    const auto size = fs::file_size(path, ec);
    if (!ec && size > kMaxSceneFileBytes)
      throw SceneError(path, "<file>", "is larger than 16 MiB (" + std::to_string(size) + " bytes), not a scene file");
    if (!std::ifstream(path).good()) throw SceneError(path, "<file>", "cannot be opened for reading");
  }
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (!in.good() && !in.eof()) throw SceneError(path, "<file>", "cannot be read");
    text = buffer.str();
  }
  return read_scene_text(text, path, overrides);
}

Scene read_scene_text(const std::string& text, const std::string& path, const std::vector<std::string>& overrides) {
  toml::table root;
  check_toml_text(text, path, "<syntax>");
  for (const std::string& o : overrides) check_toml_text(o, path, "--set '" + o + "'");
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << e.description() << " (line " << e.source().begin.line << ")";
    throw SceneError(path, "<syntax>", msg.str());
  }
  for (const std::string& o : overrides) {
    try {
      merge_tables(root, toml::parse(o));
    } catch (const toml::parse_error& e) {
      throw SceneError(path, "--set '" + o + "'", std::string(e.description()));
    }
  }

  Scene s;
  s.file = path;
  TableReader top(path, "", &root);
  auto section = [&](const std::string& name) -> const toml::table* {
    const toml::node* n = top.node(name);
    if (n && !n->is_table()) top.fail(name, "expected a table [" + name + "]");
    return n ? n->as_table() : nullptr;
  };

  {
    TableReader r(path, "scene", section("scene"));
    s.name = r.string("name", "", true);
    s.description = r.string("description", "");
    s.verification = r.choice<VerificationCase>(
        "verification", VerificationCase::none,
        {{"none", VerificationCase::none},
         {"gravity_column", VerificationCase::gravity_column},
         {"granular_collapse", VerificationCase::granular_collapse}});
    r.finish();
  }
  {
    const toml::table* t = section("geometry");
    if (!t) top.fail("geometry", "missing (required)");
    TableReader r(path, "geometry", t);
    read_geometry(r, s);
  }
  {
    TableReader r(path, "loading", section("loading"));
    s.gravity = r.point("gravity", s.gravity);
    if (!(std::abs(s.gravity[0]) <= kMaxGravity && std::abs(s.gravity[1]) <= kMaxGravity))
      r.fail("gravity", "components must be within +/-1e7 m/s^2 (got [" + format_number(s.gravity[0]) + ", " +
                            format_number(s.gravity[1]) + "])");
    s.initial_velocity = r.point("initial_velocity", s.initial_velocity);
    if (!(std::abs(s.initial_velocity[0]) <= kMaxInitialVelocity &&
          std::abs(s.initial_velocity[1]) <= kMaxInitialVelocity))
      r.fail("initial_velocity", "components must be within +/-1e4 m/s (got [" +
                                     format_number(s.initial_velocity[0]) + ", " +
                                     format_number(s.initial_velocity[1]) + "])");
    s.plane = r.choice<PlaneMode>("plane", s.plane,
                                  {{"strain", PlaneMode::strain}, {"stress", PlaneMode::stress}});
    r.finish();
  }
  {
    const toml::table* t = section("sph");
    if (!t) top.fail("sph", "missing (required)");
    TableReader r(path, "sph", t);
    read_sph(r, s.sph);
  }
  {
    TableReader r(path, "fem", section("fem"));
    read_fem(r, s.fem, s.plane);
    if (s.fem.volumetric_strain != FemVolumetricStrain::gauss_point && s.plane == PlaneMode::stress)
      r.fail("volumetric_strain", "cell_mean and cell_linear need plane strain (plane stress has no volumetric constraint to relax)");
  }
  {
    TableReader r(path, "strength_reduction", section("strength_reduction"));
    read_strength_reduction(r, s.strength_reduction);
  }
  auto array_of_tables = [&](const std::string& name) {
    std::vector<const toml::table*> out;
    const toml::node* n = top.node(name);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) top.fail(name, "expected an array of tables [[" + name + "]]");
    for (const toml::node& e : *a) {
      if (!e.is_table()) top.fail(name, "expected an array of tables [[" + name + "]]");
      out.push_back(e.as_table());
    }
    return out;
  };
  // [material] (one material filling the domain), or [[material]] tables and the [[region]]s
  // they fill (docs/scenes.md, Materials by region).
  {
    const toml::node* n = top.node("material");
    if (!n) top.fail("material", "missing (required)");
    const auto regions = array_of_tables("region");
    if (n->is_table()) {
      TableReader r(path, "material", n->as_table());
      read_material(r, s.material, false);
      if (!regions.empty()) top.fail("region", "[[region]] tables need named [[material]] tables, not [material]");
      s.materials = {s.material};
    } else {
      const auto tables = array_of_tables("material");
      if (tables.empty()) top.fail("material", "expected a table [material] or tables [[material]]");
      if (tables.size() > kMaxMaterials)
        top.fail("material", "has " + std::to_string(tables.size()) + " [[material]] tables, more than " +
                                 std::to_string(kMaxMaterials));
      for (size_t i = 0; i < tables.size(); ++i) {
        TableReader r(path, "material[" + std::to_string(i) + "]", tables[i]);
        Material m;
        read_material(r, m, true);
        for (const Material& o : s.materials)
          if (o.name == m.name) r.fail("name", "duplicate material name '" + m.name + "'");
        s.materials.push_back(m);
      }
      s.material = s.materials[0];
      if (regions.empty() && s.materials.size() > 1)
        top.fail("region", "missing: " + std::to_string(s.materials.size()) +
                               " [[material]] tables need [[region]] tables saying where each lies");
      for (size_t i = 0; i < regions.size(); ++i) {
        TableReader r(path, "region[" + std::to_string(i) + "]", regions[i]);
        s.regions.push_back(read_region(r, s.materials, i));
      }
    }
    if (s.regions.empty()) s.regions.push_back(Region{"domain", 0, {}, {}, {}});
  }
  // The element of a dilatant scene that names none (read_fem gave it Q9/P1): with psi > 0 the
  // plastic flow ties the dilatation to the shear rate at every Gauss point, a constraint the
  // projection of the dilatation alone does not relax (Q9/P1 lands 3.7 % above the kinematic
  // bound of the associated vertical cut at h 0.25), and the 8-node element with reduced 2x2
  // integration, with four points a cell, locks least there (docs/fem_reference.md, Volumetric
  // locking).
  {
    const toml::table* f = section("fem");
    const bool named = f && (f->contains("quadratic") || f->contains("volumetric_strain") || f->contains("integration"));
    const bool dilatant = std::any_of(s.materials.begin(), s.materials.end(),
                                      [](const Material& m) { return m.dilatancy_angle > 0.0; });
    if (!named && dilatant && s.fem.degree == 2 && s.plane == PlaneMode::strain) {
      s.fem.quadratic = FemQuadratic::serendipity;
      s.fem.volumetric_strain = FemVolumetricStrain::gauss_point;
      s.fem.integration = FemIntegration::reduced;
    }
  }
  {
    auto cracks = array_of_tables("crack");
    for (size_t i = 0; i < cracks.size(); ++i) {
      TableReader r(path, "crack[" + std::to_string(i) + "]", cracks[i]);
      Crack c;
      c.name = r.string("name", "crack " + std::to_string(i + 1));
      c.a = r.point("from", {}, true);
      c.b = r.point("to", {}, true);
      c.width = r.number("width", 0.0, true);
      if (!(c.width > 0)) r.fail("width", "must be > 0");
      if (std::hypot(c.b[0] - c.a[0], c.b[1] - c.a[1]) <= 0) r.fail("to", "crack has zero length");
      r.finish();
      s.cracks.push_back(c);
    }
  }
  {
    auto walls = array_of_tables("wall");
    for (size_t i = 0; i < walls.size(); ++i) {
      TableReader r(path, "wall[" + std::to_string(i) + "]", walls[i]);
      Wall w;
      w.name = r.string("name", "wall " + std::to_string(i + 1));
      w.type = r.choice<WallType>("type", WallType::fixed,
                                  {{"fixed", WallType::fixed}, {"free_slip", WallType::free_slip}});
      w.a = r.point("from", {}, true);
      w.b = r.point("to", {}, true);
      const Vec2 ext = r.point("extend", {0.0, 0.0});
      w.extend_a = ext[0];
      w.extend_b = ext[1];
      if (!(w.extend_a >= 0 && w.extend_b >= 0)) r.fail("extend", "lengths must be >= 0");
      r.finish();
      s.walls.push_back(w);
    }
  }
  top.finish();
  validate_geometry(path, s);
  validate_regions(path, s);
  return s;
}

bool point_in_polygon(const std::vector<Vec2>& poly, const Vec2& p) {
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a[1] > p[1]) != (b[1] > p[1])) {
      const double x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
      if (p[0] < x) inside = !inside;
    }
  }
  return inside;
}

namespace {
// y of a polyline (x increasing) at x, held constant beyond its ends.
double polyline_y(const std::vector<Vec2>& line, double x) {
  if (x <= line.front()[0]) return line.front()[1];
  if (x >= line.back()[0]) return line.back()[1];
  const auto it = std::upper_bound(line.begin(), line.end(), x, [](double v, const Vec2& q) { return v < q[0]; });
  const Vec2 &b = *it, &a = *(it - 1);
  return a[1] + (x - a[0]) * (b[1] - a[1]) / (b[0] - a[0]);
}
}  // namespace

bool Region::contains(const Vec2& p) const {
  if (!polygon.empty()) return point_in_polygon(polygon, p);
  if (!top.empty() && !(p[1] < polyline_y(top, p[0]))) return false;
  if (!bottom.empty() && !(p[1] >= polyline_y(bottom, p[0]))) return false;
  return true;
}

double Region::distance(const Vec2& p) const {
  if (contains(p)) return 0.0;
  if (!polygon.empty()) return distance_to_polygon(polygon, p);
  double d = 0.0;  // vertical distance to the limit it violates
  if (!top.empty()) d = std::max(d, p[1] - polyline_y(top, p[0]));
  if (!bottom.empty()) d = std::max(d, polyline_y(bottom, p[0]) - p[1]);
  return d;
}

void fill_single_material(Scene& s) {
  if (!s.materials.empty()) return;
  s.materials = {s.material};
  s.regions = {Region{"domain", 0, {}, {}, {}}};
}

int Scene::material_at(const Vec2& p) const {
  if (regions.size() <= 1) return regions.empty() ? 0 : regions[0].material;
  for (const Region& r : regions)
    if (r.contains(p)) return r.material;
  const Region* nearest = &regions[0];
  double best = INFINITY;
  for (const Region& r : regions) {
    const double d = r.distance(p);
    if (d < best) best = d, nearest = &r;
  }
  return nearest->material;
}

bool point_in_crack(const Crack& c, const Vec2& p) {
  const double ex = c.b[0] - c.a[0], ey = c.b[1] - c.a[1];
  const double len2 = ex * ex + ey * ey;
  const double t = ((p[0] - c.a[0]) * ex + (p[1] - c.a[1]) * ey) / len2;
  if (t < 0.0 || t > 1.0) return false;
  const double dx = c.a[0] + t * ex - p[0], dy = c.a[1] + t * ey - p[1];
  return dx * dx + dy * dy < 0.25 * c.width * c.width;
}

bool point_in_material(const Scene& s, const Vec2& p) {
  if (!point_in_polygon(s.polygon, p)) return false;
  for (const Crack& c : s.cracks)
    if (point_in_crack(c, p)) return false;
  return true;
}

const char* to_string(PlaneMode m) { return m == PlaneMode::strain ? "strain" : "stress"; }
const char* to_string(MaterialModel m) {
  return m == MaterialModel::elastic ? "elastic" : "drucker_prager";
}
const char* to_string(KernelType k) {
  return k == KernelType::cubic_spline ? "cubic_spline" : "wendland_c2";
}
const char* to_string(CrackFaceModel m) { return m == CrackFaceModel::kernel ? "kernel" : "cut"; }
const char* to_string(KernelCorrection k) {
  return k == KernelCorrection::none ? "none" : "bonet_lok";
}
const char* to_string(BoundaryTreatment b) {
  return b == BoundaryTreatment::treated ? "treated" : "untreated";
}
const char* to_string(MohrCoulombFit f) {
  return f == MohrCoulombFit::eq14 ? "eq14" : "plane_strain_psi0";
}

}  // namespace slope
