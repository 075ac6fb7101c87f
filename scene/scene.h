// slope-sph scene description, shared by the SPH solver and the FEM reference.
//
// This module owns the in-memory form of a scene file (TOML): geometry (domain polygon and
// pre-cracks), material, loading, walls, the feature point, the strength-reduction plan and the
// per-solver numerical settings. It knows nothing of either solver's data structures.
// Every key, its unit and default are documented in docs/scenes.md.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace slope {

using Vec2 = std::array<double, 2>;

// A bad scene: `file` and `key` say where, `what()` says "FILE: KEY: message".
class SceneError : public std::runtime_error {
public:
  SceneError(const std::string& file, const std::string& key, const std::string& message);
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }

private:
  std::string file_, key_;
};

enum class PlaneMode { strain, stress };
enum class MaterialModel { elastic, drucker_prager };
// Mohr-Coulomb to Drucker-Prager fit: the paper's eq. (14), or the plane-strain fit for psi = 0
// (alpha_phi = sin(phi)/3, k_c = c cos(phi)).
enum class MohrCoulombFit { eq14, plane_strain_psi0 };
enum class WallType { fixed, free_slip };
enum class KernelType { cubic_spline, wendland_c2 };
// Kernel-gradient correction of the SPH passes: none, or Bonet & Lok (1999) (docs/sph_method.md).
enum class KernelCorrection { none, bonet_lok };
enum class BoundaryTreatment { treated, untreated };
// SPH faces of a pre-crack: interacting through the kernel's tail (the paper: only the particles
// inside the slot are removed) or cut (no pair across the crack's centre line).
enum class CrackFaceModel { kernel, cut };
enum class SrfPlan { bisect, paper };
// The measured case of a scene: the gravity column's errors against its exact stress, or the
// deposit of a granular collapse (docs/validation.md).
enum class VerificationCase { none, gravity_column, granular_collapse };
enum class FemIntegration { full, reduced };
// Volumetric part of the strain at a Gauss point: its own (gauss_point), or its projection on
// the cell, onto constants (cell_mean) or linear functions (cell_linear): the B-bar elements,
// docs/fem_reference.md.
enum class FemVolumetricStrain { gauss_point, cell_mean, cell_linear };
// Quadratic quadrilateral (fem.degree = 2): the 8-node serendipity element (centre node
// constrained) or the 9-node Lagrange element (centre node free).
enum class FemQuadratic { serendipity, lagrange };
// The FEM mesh: the structured mesh of fem.element_size (uniform), or that mesh refined where a
// per-cell error indicator is largest, cycle after cycle (adaptive, docs/fem_reference.md).
enum class FemRefinement { uniform, adaptive };
// The field whose gradient jumps the adaptive refinement's Kelly indicator measures: the final
// displacement or the displacement of the last load increment of the largest stable SRF, or the
// last (unconverged) increment of the smallest failed SRF, its collapse mechanism.
enum class FemRefinementIndicator { displacement, load_increment, mechanism };
// Which cells an adaptive step flags (deal.II's GridRefinement): those holding a fixed fraction
// of the estimated error, or a fixed fraction of the cells, largest indicators first.
enum class FemRefinementRule { fixed_fraction, fixed_number };
// How gravity is applied at one SRF: fem.load_steps equal increments of the load factor, each
// solved by Newton's method (load_steps), or arc-length continuation in the load factor, which
// fails at a limit point of the equilibrium path (arc_length; docs/fem_reference.md).
enum class FemPath { load_steps, arc_length };

// A pre-crack: an open, traction-free slot of given width around the segment a-b.
struct Crack {
  Vec2 a{}, b{};
  double width = 0.0;  // m
  std::string name;
};

// A wall on a straight segment of the domain boundary. Material lies on the left of a -> b
// when the polygon is counter-clockwise, so the outward normal is (b - a) rotated clockwise.
struct Wall {
  std::string name;
  WallType type = WallType::fixed;
  Vec2 a{}, b{};
  // Lengths by which the wall runs on beyond a and beyond b (m): a run-out floor that catches
  // the debris of a collapse outside the initial domain.
  double extend_a = 0.0, extend_b = 0.0;
};

struct Material {
  std::string name = "material";  // [[material]] name; the one-table form [material] is "material"
  MaterialModel model = MaterialModel::elastic;
  double density = 0.0;          // kg/m^3
  double youngs_modulus = 0.0;   // Pa
  double poisson_ratio = 0.0;    // -
  double cohesion = 0.0;         // Pa
  double friction_angle = 0.0;   // degrees
  double dilatancy_angle = 0.0;  // degrees
  MohrCoulombFit fit = MohrCoulombFit::eq14;
};

// The part of the domain one material fills (docs/scenes.md, Materials by region): the inside of
// `polygon`, or the band below the polyline `top` and above the polyline `bottom` (either may be
// absent; the polylines run in increasing x across the whole domain), or, with none of them, the
// whole domain (the one-table form [material]). Bands are half-open, bottom <= y < top, so two
// bands that share a polyline do not overlap on it.
struct Region {
  std::string name;
  int material = 0;                // index into Scene::materials
  std::vector<Vec2> polygon;       // counter-clockwise; empty for a band
  std::vector<Vec2> top, bottom;   // band limits; empty: unbounded on that side
  bool contains(const Vec2& p) const;
  // A distance from p to the region's boundary (0 inside): the tie-break of Scene::material_at.
  double distance(const Vec2& p) const;
};

struct SphSettings {
  double dx = 0.0;                 // m, initial particle spacing
  double h_over_dx = 1.2;          // smoothing length h = h_over_dx * dx
  KernelType kernel = KernelType::cubic_spline;
  KernelCorrection kernel_correction = KernelCorrection::bonet_lok;
  double cfl = 0.3;                // dt = cfl * h / (c_p + max |v|)
  double viscosity_alpha = 0.1;    // Monaghan artificial viscosity, linear term
  double viscosity_beta = 0.0;     // quadratic term
  double wall_viscosity_alpha = 1.0;  // linear term between a real particle and a wall dummy
  double artificial_stress = 0.0;  // Monaghan/Gray epsilon; 0 switches it off
  bool plastic_factor = true;      // eqs. (16)-(17)
  double plastic_factor_strain = 0.0;  // >0: plastic for f_Plastic once eps_p exceeds it
  BoundaryTreatment boundary = BoundaryTreatment::treated;
  CrackFaceModel crack_faces = CrackFaceModel::cut;
  double ghost_range = 2.0;        // ghosts mirror particles within ghost_range * h of a wall
  double end_time = 1.0;           // s, simulated time of the run (after the geostatic stage)
  double geostatic_time = 0.0;     // s, damped gravity loading before the run
  double damping = -1.0;           // 1/s, mass-proportional damping in the geostatic stage; <0: auto
  double output_interval = 0.0;    // s between field snapshots; 0: first and last only
  int progress_every = 0;          // steps between progress lines; 0: about every 2 s of wall time
  double checkpoint_interval = 60.0;  // s of wall time between checkpoints of `run`; 0: never
  double max_particles = 2e7;      // ceiling on the particle count estimated from dx (docs/input_validation.md)
};

struct FemSettings {
  double element_size = 0.0;  // m, 0: taken from sph.dx
  int degree = 2;
  int max_iterations = 1000;
  double tolerance = 1e-6;    // relative residual of the Newton iterations
  int load_steps = 5;
  int load_step_cuts = 0;     // halvings of a load increment that does not converge; 0: none
  FemPath path = FemPath::load_steps;
  double jump_factor = 10.0;  // SRM second failure signal: |u_feature| > jump_factor |u_feature(SRF_0)|
  FemIntegration integration = FemIntegration::full;  // Gauss points per direction: degree+1 (full), degree (reduced)
  double max_cells = 1e6;     // ceiling on the cell count estimated from the element size
  FemVolumetricStrain volumetric_strain = FemVolumetricStrain::gauss_point;
  FemQuadratic quadratic = FemQuadratic::serendipity;  // degree 2: Q8 or Q9
  FemRefinement refinement = FemRefinement::uniform;
  int refinement_cycles = 3;      // adaptive: refinement steps after the search on the structured mesh
  FemRefinementRule refinement_rule = FemRefinementRule::fixed_number;
  double refine_fraction = 0.3;   // adaptive: fraction of the cells (fixed_number) or of the error refined
  double coarsen_fraction = 0.0;  // adaptive: fraction of them (of it) coarsened
  FemRefinementIndicator refinement_indicator = FemRefinementIndicator::load_increment;
};

struct StrengthReduction {
  double srf = 1.0;           // factor applied by `run`
  SrfPlan plan = SrfPlan::bisect;
  double min = 0.5;           // bracket search range
  double max = 3.0;
  double step = 0.1;          // SRF step of the paper's plan / initial bracketing step
  double tolerance = 0.02;    // bisection stops when the bracket is narrower
};

struct Scene {
  std::string file;           // the path it was read from
  std::string name;
  std::string description;
  VerificationCase verification = VerificationCase::none;

  std::vector<Vec2> polygon;  // counter-clockwise domain boundary, m
  std::vector<Crack> cracks;
  std::vector<Wall> walls;
  Vec2 gravity{0.0, -9.81};   // m/s^2
  Vec2 initial_velocity{0.0, 0.0};  // m/s, of every real particle at t = 0 (SPH; the FEM is quasi-static)
  PlaneMode plane = PlaneMode::strain;
  // The scene's materials and the regions they fill. The one-table form [material] gives one
  // material and one region covering the domain; [[material]] and [[region]] give several. The
  // regions cover the domain without overlap (checked by read_scene).
  std::vector<Material> materials;
  std::vector<Region> regions;
  // The first material: the reference of normalised results (u E / (gamma H^2)) and the only one
  // of a one-material scene. Equal to materials[0].
  Material material;
  Vec2 feature_point{};
  bool has_feature_point = false;
  SphSettings sph;
  FemSettings fem;
  StrengthReduction strength_reduction;

  // Height of the domain (max y - min y of the polygon), m.
  double height() const;
  // More than one material.
  bool layered() const { return materials.size() > 1; }
  // Index into `materials` of the material at p: the region that contains p, or, for a point on
  // no region (outside the domain: a wall's dummy particle; or exactly on a polygon's edge), the
  // nearest region. A one-material scene returns 0 without a test.
  int material_at(const Vec2& p) const;
};

// Reads and validates a scene file. `overrides` are TOML assignments ("sph.dx = 0.08") applied
// on top of the file before validation. Throws SceneError naming the file and key.
Scene read_scene(const std::string& path, const std::vector<std::string>& overrides = {});
// The same from the file's text (`path` names it in messages): the entry of the fuzz target.
Scene read_scene_text(const std::string& text, const std::string& path,
                      const std::vector<std::string>& overrides = {});

// A scene built in code that sets `material` alone (tests, benchmarks): gives it the one
// material and the one region over the domain that read_scene gives the table [material].
// Leaves a scene that has its materials as it is.
void fill_single_material(Scene& scene);

// Geometry queries shared by both solvers.
struct BoundingBox {
  double xmin, xmax, ymin, ymax;
};
BoundingBox bounding_box(const std::vector<Vec2>& polygon);
// Distance from p to the segment a-b; `t_out`, if given, receives the foot point's parameter
// along a-b, clamped to [0, 1].
double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b, double* t_out = nullptr);
bool point_in_polygon(const std::vector<Vec2>& polygon, const Vec2& p);
bool point_in_crack(const Crack& crack, const Vec2& p);
// Inside the polygon and outside every crack.
bool point_in_material(const Scene& scene, const Vec2& p);

const char* to_string(PlaneMode m);
const char* to_string(MaterialModel m);
const char* to_string(KernelType k);
const char* to_string(KernelCorrection k);
const char* to_string(CrackFaceModel m);
const char* to_string(BoundaryTreatment b);
const char* to_string(MohrCoulombFit f);

}  // namespace slope
