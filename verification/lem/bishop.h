// Limit-equilibrium cross-check: Bishop's simplified method of slices on circular slip surfaces,
// with a search for the critical circle. A cheap third opinion beside the SPH solver and the FEM
// reference (docs/lem.md).
//
// Per unit thickness, slice i of width b_i, weight W_i and base inclination alpha_i
// (positive where the base descends in the direction of sliding):
//   F = sum[(c_i b_i + W_i tan(phi_i)) / m_alpha,i] / sum[W_i sin(alpha_i)],
//   m_alpha,i = cos(alpha_i) + sin(alpha_i) tan(phi_i) / F,
// solved by fixed-point iteration. It follows from vertical equilibrium of each slice (interslice
// shear neglected), Mohr-Coulomb on the base mobilised by 1/F, and moment equilibrium of the
// sliding mass about the circle's centre (the base normals pass through it).
// Strength reduction by a factor srf: c -> c/srf, tan(phi) -> tan(phi)/srf.
//
// Geometry taken from the scene polygon:
// - ground surface: the top envelope y_top(x) of the polygon (max y over the polygon at x);
// - rigid base: the bottom envelope y_bot(x). A circle whose slip surface goes below y_bot
//   anywhere is rejected, not clipped: a clipped (arc + base) surface is not a circle, and the
//   moment equilibrium about the centre that Bishop's formula rests on would no longer hold
//   (normal forces on the flat part do not pass through the centre). For Griffiths & Lane's
//   depth factor 1 (base at toe level) this restricts the search to circles above the toe.
// - side ends: a slip mass may not leave through the polygon's left or right end (the models
//   put walls there), unless that end is declared free (Options::free_left_end/free_right_end):
//   the slip surface may then end on the vertical end face below the ground, which carries no
//   force (a free face, or a cut whose interslice forces cancel, as in the infinite slope).
// Materials by region (a layered scene): each slice's base takes the strength (c, phi) of the
// material at its midpoint, and its weight is the integral of gamma over its column, by the
// midpoint rule on kColumnSamples points (an interface inside a column is resolved to
// 1/kColumnSamples of the column's height). A circle whose base passes through an elastic
// material is rejected: that material does not yield.
// Pre-cracks (open slots of the scene's width around segment a-b):
// - the slot's area is not weight;
// - on the part of a slice base inside a slot the strength is zero: c_i = c (1 - f_i),
//   tan(phi_i) = tan(phi) (1 - f_i), f_i the fraction of the base chord inside slots (uniform
//   base stress assumed);
// - a crack open at the ground surface is a tension crack: where the circle crosses it, the
//   slip surface may leave through the crack (taken as a vertical, force-free face at the
//   crossing); the mass on the side the slide moves away from the crack is kept. Each circle is
//   evaluated with and without every such exit and the lowest FOS counts.
#pragma once

#include "scene.h"

#include <memory>
#include <string>
#include <vector>

namespace lem {

using slope::Vec2;

// A piecewise-linear function of x given by breakpoints, possibly with jumps (two breakpoints
// at the same x). Used for the ground surface and the rigid base.
struct Envelope {
  std::vector<Vec2> points;  // x non-decreasing
  double x_min() const { return points.front()[0]; }
  double x_max() const { return points.back()[0]; }
  // Value at x (clamped into [x_min, x_max]); at a jump, `upper` picks the larger value.
  double operator()(double x, bool upper = true) const;
};

// Top (upper = true) or bottom envelope of a simple polygon.
Envelope polygon_envelope(const std::vector<Vec2>& polygon, bool upper);

struct Slope {
  Envelope surface;             // ground surface y_top(x)
  Envelope base;                // rigid base y_bot(x)
  double unit_weight = 0.0;     // gamma, N/m^3
  double cohesion = 0.0;        // Pa
  double friction_angle = 0.0;  // degrees
  std::vector<slope::Crack> cracks;
  // A layered scene (its materials and regions); null for one material, whose strength and
  // weight are the fields above.
  std::shared_ptr<const slope::Scene> layers;
};
constexpr int kColumnSamples = 64;

// gamma = density * |g|; surface, base and cracks from the scene.
Slope slope_from_scene(const slope::Scene& scene);
// A crack-free slope from a counter-clockwise (or clockwise) polygon.
Slope make_slope(const std::vector<Vec2>& polygon, double unit_weight, double cohesion,
                 double friction_angle_deg);

struct Circle {
  Vec2 centre{};
  double radius = 0.0;
};

struct Options {
  int slices = 50;
  bool free_left_end = false;   // the domain's left end (x = x_min) is a free face
  bool free_right_end = false;  // the domain's right end (x = x_max) is a free face
  bool tension_cracks = true;  // allow exits through surface-open cracks
  int max_iterations = 200;
  double tolerance = 1e-10;    // relative change of F that ends the iteration
  double min_m_alpha = 0.2;    // reject circles with a slice m_alpha below this (near-toe instability)
};

struct Slice {
  double x_left = 0, x_right = 0;
  double y_top = 0, y_base = 0;  // at the slice centre
  double alpha = 0;              // base inclination, radians, positive descending in the slide direction
  double weight = 0;             // N/m
  double cohesion = 0;           // reduced c of the base's material, Pa
  double tan_phi = 0;            // reduced tan(phi) of the base's material
  double crack_fraction = 0;     // f: part of the base chord inside crack slots
  double m_alpha = 0;
};

struct Evaluation {
  bool valid = false;
  std::string reason;            // why not valid
  double fos = 0.0;
  int iterations = 0;
  int direction = 0;             // +1: the mass slides towards +x, -1 towards -x
  Vec2 entry{}, exit{};          // upper and lower ends of the slip surface on the ground
  int tension_crack = -1;        // index of the crack the slip surface leaves through, or -1
  std::vector<Slice> slices;
  std::vector<Vec2> slip_surface;  // entry -> exit
};

// Bishop simplified FOS of a circle whose slip mass lies between the circle and the ground from
// x_from to x_to (both on the ground, usually the circle's intersections with it). With tension
// cracks, the lowest FOS over the full mass and the crack-truncated masses is returned.
Evaluation bishop_fos(const Slope& slope, const Circle& circle, double x_from, double x_to,
                      const Options& options = {}, double srf = 1.0);

// The circle through two ground points, with sagitta `sag_ratio` * chord below the chord.
// Returns false when not possible (coincident points, sag_ratio <= 0).
bool circle_through(const Vec2& p, const Vec2& q, double sag_ratio, Circle* out);

struct SearchOptions {
  Options evaluation;
  int surface_points = 41;      // coarse grid of entry/exit points along the ground (arc length)
  std::vector<double> sag_ratios = {0.02, 0.05, 0.08, 0.12, 0.16, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5};
  int starts = 4;               // best coarse circles refined by pattern search
  double step_tolerance = 1e-5; // pattern search stops when steps (in arc-length fraction) are below
  double min_sag_ratio = 1e-4;
};

struct SearchResult {
  bool found = false;
  double fos = 0.0;
  Circle circle;
  Evaluation critical;
  int evaluations = 0;
};

// Minimum Bishop FOS over circles through two ground points (coarse grid, then Hooke-Jeeves
// pattern search in (entry, exit, sag ratio)).
SearchResult search(const Slope& slope, const SearchOptions& options = {}, double srf = 1.0);

// Strength-reduction factor: the srf at which the searched minimum FOS equals 1, by bisection in
// [lo, hi] to a bracket narrower than tol. Throws std::runtime_error if [lo, hi] does not bracket.
double strength_reduction_factor(const Slope& slope, const SearchOptions& options, double lo, double hi,
                                 double tol);

// Geometry helpers (exposed for tests).
// Fraction of segment p-q inside the crack slot.
double segment_fraction_in_crack(const slope::Crack& crack, const Vec2& p, const Vec2& q);
// Length of the vertical line at x between y0 and y1 (y0 < y1) that lies inside the crack slot.
double vertical_length_in_crack(const slope::Crack& crack, double x, double y0, double y1);

}  // namespace lem
