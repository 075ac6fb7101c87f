// The SPH solver of one scene: particles, walls, neighbour search and the time step.
//
// One time step, in the order of the paper's algorithm (symplectic, stress before force):
//   1. update_neighbours      when a particle has moved more than half the Verlet skin since
//                             the last rebuild: mirror ghosts across free-slip walls, sort
//                             particles by cell, rebuild the Verlet list (verlet_list.h);
//                             otherwise move the ghosts with their sources. Then the step's
//                             kernel gradients of the list (pair_gradients.h)
//   2. compute_kinematics     velocity gradient L and density rate (eqs. 9, 17)
//   3. update_stress          Jaumann elastic trial + Drucker-Prager return (eqs. 10-15)
//   4. update_boundaries      dummy stress by kernel interpolation, ghost state mirrored
//   5. compute_acceleration   momentum with plastic factor, viscosity, gravity (eq. 16),
//                             plus the body force b(X) where one is set (set_body_force)
//   6. integrate              v += dt a, x += dt v, then the wall contact (wall_contact.h)
// The time step follows the CFL condition on the elastic wave speed. The team size of each
// step is chosen by a ThreadGovernor (thread_governor.h). The Verlet list is rebuilt from the
// reference positions Particles::xr, yr of a restored state, so a restored run continues bit
// for bit.
#pragma once

#include "boundary.h"
#include "cell_list.h"
#include "elasticity.h"
#include "interactions.h"
#include "particles.h"
#include "scene.h"
#include "strength.h"
#include "thread_governor.h"
#include "verlet_list.h"
#include "wall_contact.h"

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace sph {

class DruckerPrager;

// A run that can no longer be trusted: NaN, an escaped particle, a collapsed time step.
struct Diverged : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct StepDiagnostics {
  double dt = 0.0;
  double vmax = 0.0;  // m/s, over real particles
  double amax = 0.0;  // m/s^2
  long contacts = 0;          // wall contacts of the step (wall_contact.h)
  double contact_depth = 0.0;  // the deepest of them, m (how far inside the contact distance)
};

class SphSolver {
public:
  explicit SphSolver(const slope::Scene& scene);
  ~SphSolver();

  // Builds the real and dummy particles, the grid, the ghosts and the first neighbour list.
  void setup();
  // Advances by one time step.
  StepDiagnostics step();

  // Mass-proportional damping zeta (1/s) of the quasi-static geostatic stage; 0 switches it off.
  void set_damping(double zeta) { params_.damping = zeta; }
  // Cundall's local (non-viscous) damping alpha in [0, 1) of the SRF runs: alpha |f| sign(v)
  // taken from the unbalanced force f of every real particle, per component; 0 switches it off.
  void set_local_damping(double alpha) { params_.local_damping = alpha; }
  // Monaghan's linear artificial viscosity alpha of real-real pairs (sph.viscosity_alpha at
  // setup); the SRF runs raise it to slow the 2 dx tensile-instability mode (docs/fos.md).
  void set_viscosity_alpha(double alpha) { params_.alpha = alpha; }
  // Monaghan/Gray artificial stress epsilon (sph.artificial_stress at setup), here in the
  // relative form (interactions.h) when `relative`: the SRF runs' restoring term against the
  // 2 dx mode (docs/fos.md, The tensile instability of the rest state).
  void set_artificial_stress(double eps, bool relative) {
    geometry_frozen_ = false;
    params_.art_stress_eps = eps;
    params_.art_stress_relative = relative;
  }
  // Small-strain stepping (the strength-reduction runs' `--kinematics small_strain`, docs/fos.md):
  // the configuration stays that of the state the run starts from, as in the small-strain
  // theory of the limit analysis and of the FEM reference: positions, density, neighbours and
  // kernel gradients are frozen; velocities and stresses evolve (v += dt a, the Jaumann stress
  // update with L of the velocities), and the feature particle's displacement is integrated,
  // u += dt v. A slope past its collapse load then flows without end instead of sliding to a
  // new, flatter shape that stands. Off (large strain, the paper's) by default.
  void set_small_strain(bool on);
  bool small_strain() const { return small_strain_; }
  // The feature particle's position: its particle's position, plus under small strain the
  // displacement integrated since set_small_strain(true).
  std::array<double, 2> feature_position() const;
  // Under small strain, each real particle's displacement integrated since set_small_strain(true),
  // by particle id (Particles::id); empty in large strain.
  const std::vector<double>& small_strain_ux() const { return ux_; }
  const std::vector<double>& small_strain_uy() const { return uy_; }
  // Critical damping of the fundamental vertical mode, 2 omega_1, omega_1 = pi c_p / (2 H).
  double critical_damping() const;
  // Strength reduction: c / srf, tan(phi) / srf (no effect on an elastic scene).
  void set_strength_reduction(double srf);
  // A body force per unit mass b(X) (m/s^2), a function of the reference position
  // X = (x0, y0), added to the scene's gravity in the momentum equation of the real particles:
  //   d v_i / dt = (pair sums) + g + b(X_i) - zeta v_i.
  // For loads that no scene key describes (the manufactured-solution tests,
  // docs/verification.md). Evaluated once per real particle, at setup() and at this call if
  // the solver is set up, into arrays indexed by the persistent id (the cell sort reorders the
  // particles, not the ids); without it the step is unchanged. The weight term of the dummy
  // stress takes the local load g + b too (boundary.h). Not part of State nor of
  // checkpoints: a new solver restored from either needs it set again.
  using BodyForce = std::function<slope::Vec2(double x0, double y0)>;
  void set_body_force(BodyForce b);

  double time() const { return time_; }
  long steps() const { return steps_; }
  // The team-size rule of the steps, with its counts of steps on one thread and on the full team.
  const ThreadGovernor& governor() const { return governor_; }
  double sound_speed() const { return sound_speed_; }
  double smoothing_length() const { return h_; }
  const slope::Scene& scene() const { return scene_; }
  const Particles& particles() const { return p_; }
  Particles& particles() { return p_; }
  size_t real_count() const { return n_real_; }
  size_t dummy_count() const { return n_dummy_; }
  size_t ghost_count() const { return p_.size() - n_real_ - n_dummy_; }
  // Some material is Drucker-Prager (the others, if any, elastic).
  bool plastic() const { return plastic_; }
  // Elastic moduli by material (index Particles::material, Scene::materials).
  const std::vector<ElasticModuli>& moduli() const { return moduli_; }
  // The Verlet list (after setup): rebuild count, rows, reachable dummies.
  const VerletList& neighbour_list() const { return *verlet_; }
  // The walls' contact lines and distance (after setup).
  const WallContact& wall_contact() const { return *contact_; }
  // Skin of the Verlet list as a fraction of the kernel support.
  static constexpr double kSkinOverSupport = 0.1;
  // Gives every dummy a row (and so a stress interpolation), reachable or not: the measure of
  // what skipping the unreachable ones saves. Takes effect at the next rebuild.
  void set_interpolate_all_dummies(bool all) { all_dummies_ = all; }
  // Current index of the real particle nearest the scene's feature point at the start.
  size_t feature_index() const;
  // Kinetic energy of the real particles, J per m of thickness.
  double kinetic_energy() const;

  // The state needed to restart (strength-reduction runs from one geostatic state). Under small
  // strain also the particles' displacements by id (ux, uy): what a snapshot of the state
  // draws (write_state_snapshot); a restart does not read them, since a run's small-strain
  // displacement counts from its own start.
  struct State {
    Particles particles;
    double time = 0.0;
    long steps = 0;
    StepDiagnostics last;
    std::vector<double> ux, uy;
  };
  State save_state() const { return {p_, time_, steps_, last_, ux_, uy_}; }
  void restore_state(const State& s);

private:
  template <typename Kernel>
  StepDiagnostics step_with(const Kernel& kernel);
  void update_neighbours();
  void rebuild_neighbours();
  void update_stress(double dt);
  void evaluate_body_force();
  void add_body_force();
  double next_time_step() const;

  slope::Scene scene_;
  double dx_, h_, sound_speed_;
  std::vector<ElasticModuli> moduli_;               // by material
  std::vector<std::unique_ptr<DruckerPrager>> dp_;  // by material; null for an elastic one
  bool plastic_ = false;
  Particles p_;
  std::optional<CellList> cells_;
  std::optional<DummyWallBoundary> dummies_;
  std::optional<FreeSlipGhosts> ghosts_;
  std::optional<VerletList> verlet_;
  std::optional<WallContact> contact_;
  PairGradients gradients_;
  ArtificialStressFactors art_factors_;  // the artificial stress's per-entry factors (when on)
  ThreadGovernor governor_;
  bool all_dummies_ = false;
  InteractionParams params_;
  StressOverRho2 stress_over_rho2_;
  BodyForce body_force_;
  std::vector<double> body_x_, body_y_;  // b(X) by particle id; empty without a body force
  size_t n_real_ = 0, n_dummy_ = 0;
  uint32_t feature_id_ = 0;
  bool small_strain_ = false;
  bool geometry_frozen_ = false;  // under small strain: the gradients and factors of the run's first step hold
  std::vector<double> ux_, uy_;  // under small strain: each real particle's integrated displacement, by id
  double time_ = 0.0;
  long steps_ = 0;
  double dt_initial_ = 0.0;
  StepDiagnostics last_;
};

}  // namespace sph
