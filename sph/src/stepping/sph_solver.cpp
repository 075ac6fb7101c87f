#include "sph_solver.h"

#include "drucker_prager.h"
#include "kernel.h"
#include "parallel.h"
#include "particle_generator.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sph {

SphSolver::SphSolver(const slope::Scene& scene)
    : scene_(scene),
      dx_(scene.sph.dx),
      h_(scene.sph.h_over_dx * scene.sph.dx) {
  slope::fill_single_material(scene_);
  // The sound speed of the time step and the artificial viscosity: the fastest material's
  // P-wave speed sqrt(M / rho0).
  sound_speed_ = 0.0;
  for (const slope::Material& mat : scene_.materials) {
    moduli_.push_back(ElasticModuli::from(mat.youngs_modulus, mat.poisson_ratio, scene.plane));
    sound_speed_ = std::max(sound_speed_, std::sqrt(moduli_.back().p_wave_modulus() / mat.density));
  }
  set_strength_reduction(scene.strength_reduction.srf);
  params_.h = h_;
  params_.dx = dx_;
  params_.sound_speed = sound_speed_;
  params_.alpha = scene.sph.viscosity_alpha;
  params_.beta = scene.sph.viscosity_beta;
  params_.alpha_wall = scene.sph.wall_viscosity_alpha;
  params_.art_stress_eps = scene.sph.artificial_stress;
  params_.plastic_factor = scene.sph.plastic_factor && plastic();
  params_.kernel_correction = scene.sph.kernel_correction == slope::KernelCorrection::bonet_lok;
  for (const slope::Material& mat : scene_.materials) {
    params_.rest_density.push_back(mat.density);
    params_.layered = params_.layered || mat.density != scene_.materials[0].density;
  }
  params_.gx = scene.gravity[0];
  params_.gy = scene.gravity[1];
}

SphSolver::~SphSolver() = default;

// Every Drucker-Prager material's strength divided by the same factor (c / SRF, tan phi / SRF).
void SphSolver::set_strength_reduction(double srf) {
  dp_.clear();
  plastic_ = false;
  for (size_t k = 0; k < scene_.materials.size(); ++k) {
    const slope::Material& mat = scene_.materials[k];
    if (mat.model == slope::MaterialModel::drucker_prager) {
      dp_.push_back(std::make_unique<DruckerPrager>(slope::drucker_prager_constants(mat, srf), moduli_[k]));
      plastic_ = true;
    } else {
      dp_.push_back(nullptr);
    }
  }
}

void SphSolver::set_body_force(BodyForce b) {
  body_force_ = std::move(b);
  evaluate_body_force();
}

void SphSolver::evaluate_body_force() {
  body_x_.clear();
  body_y_.clear();
  if (!body_force_ || p_.size() == 0) return;
  // Real and dummy particles have the ids 0 .. n_real + n_dummy - 1 (Particles::add at setup);
  // ghosts repeat their source's.
  body_x_.assign(n_real_ + n_dummy_, 0.0);
  body_y_.assign(n_real_ + n_dummy_, 0.0);
  for (size_t i = 0; i < p_.size(); ++i) {
    if (p_.kind[i] != Kind::real) continue;
    const slope::Vec2 b = body_force_(p_.x0[i], p_.y0[i]);
    body_x_[p_.id[i]] = b[0];
    body_y_[p_.id[i]] = b[1];
  }
}

void SphSolver::add_body_force() {
  const size_t n = p_.size();
  for_each_block(verlet_->step_work(), n, [&](size_t first, size_t last) {
    for (size_t i = first; i < last; ++i) {
      if (p_.kind[i] != Kind::real) continue;
      p_.ax[i] += body_x_[p_.id[i]];
      p_.ay[i] += body_y_[p_.id[i]];
    }
  });
}

double SphSolver::critical_damping() const {
  return 2.0 * M_PI * sound_speed_ / (2.0 * scene_.height());
}

void SphSolver::setup() {
  p_ = Particles{};
  n_real_ = generate_real_particles(scene_, dx_, p_);
  n_dummy_ = generate_dummy_particles(scene_, dx_, p_);
  if (n_real_ == 0) throw Diverged("the scene's material holds no particle at dx = " +
                                   std::to_string(dx_));

  // The grid covers the polygon, the walls with their run-outs, and a margin of kernel
  // supports and dummy layers; a particle leaving it has left the domain.
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  for (size_t i = 0; i < p_.size(); ++i) {
    xmin = std::min(xmin, p_.x[i]);
    xmax = std::max(xmax, p_.x[i]);
    ymin = std::min(ymin, p_.y[i]);
    ymax = std::max(ymax, p_.y[i]);
  }
  const double support = 2.0 * h_;
  const int layers = dummy_layers(scene_.sph.h_over_dx);
  const double margin = scene_.sph.ghost_range * h_ + layers * dx_ + 2.0 * support;
  // The sort's cells are the Verlet list's bins (side (support + skin) / 2), so that the
  // candidates of a row lie in a few contiguous runs of memory.
  const double skin = kSkinOverSupport * support;
  cells_.emplace(xmin - margin, xmax + margin, ymin - margin,
                 ymax + margin + 0.5 * scene_.height(), 0.5 * (support + skin), 2);
  dummies_.emplace(scene_.sph.boundary, scene_.gravity, dx_, scene_.height());
  params_.wall_repulsion = !dummies_->treated();
  params_.repulsion_D = dummies_->repulsion_strength();
  params_.repulsion_r0 = dummies_->repulsion_range();
  ghosts_.emplace(scene_, scene_.sph.ghost_range * h_, layers * dx_ + support);
  contact_.emplace(scene_, dx_, layers);
  verlet_.emplace(xmin - margin, xmax + margin, ymin - margin,
                  ymax + margin + 0.5 * scene_.height(), support, skin);
  if (scene_.sph.crack_faces == slope::CrackFaceModel::cut)
    verlet_->set_crack_faces(CrackFaces(scene_.cracks, verlet_->radius()));

  // The feature particle: the real particle nearest the scene's feature point.
  double best = INFINITY;
  for (size_t i = 0; i < p_.size(); ++i) {
    if (p_.kind[i] != Kind::real) continue;
    const double d = std::hypot(p_.x[i] - scene_.feature_point[0], p_.y[i] - scene_.feature_point[1]);
    if (d < best) {
      best = d;
      feature_id_ = p_.id[i];
    }
  }
  // The release velocity (loading.initial_velocity); the first step's CFL condition sees it.
  for (size_t i = 0; i < p_.size(); ++i)
    if (p_.kind[i] == Kind::real) {
      p_.vx[i] = scene_.initial_velocity[0];
      p_.vy[i] = scene_.initial_velocity[1];
    }
  time_ = 0.0;
  steps_ = 0;
  last_ = {};
  last_.vmax = std::hypot(scene_.initial_velocity[0], scene_.initial_velocity[1]);
  rebuild_neighbours();
  evaluate_body_force();
  dt_initial_ = next_time_step();
}

void SphSolver::restore_state(const State& s) {
  p_ = s.particles;
  time_ = s.time;
  steps_ = s.steps;
  last_ = s.last;
  geometry_frozen_ = false;
  // The list of the state's last rebuild, from the positions it was built from (the
  // particles are still in the order of that rebuild's sort), so the run goes on bit for bit.
  if (verlet_) verlet_->build(p_, p_.xr, p_.yr, all_dummies_);
}

void SphSolver::set_small_strain(bool on) {
  small_strain_ = on;
  geometry_frozen_ = false;
  ux_.assign(on ? n_real_ + n_dummy_ : 0, 0.0);
  uy_.assign(on ? n_real_ + n_dummy_ : 0, 0.0);
}

std::array<double, 2> SphSolver::feature_position() const {
  const size_t i = feature_index();
  if (!small_strain_) return {p_.x[i], p_.y[i]};
  return {p_.x[i] + ux_[feature_id_], p_.y[i] + uy_[feature_id_]};
}

size_t SphSolver::feature_index() const {
  for (size_t i = 0; i < p_.size(); ++i)
    if (p_.kind[i] == Kind::real && p_.id[i] == feature_id_) return i;
  return 0;
}

double SphSolver::kinetic_energy() const {
  double e = 0.0;
  for (size_t i = 0; i < p_.size(); ++i)
    if (p_.kind[i] == Kind::real) e += 0.5 * p_.mass[i] * (p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i]);
  return e;
}

void SphSolver::rebuild_neighbours() {
  if (!ghosts_->empty()) ghosts_->generate(p_, verlet_->skin());
  try {
    cells_->sort(p_);
  } catch (const ParticleEscaped& e) {
    std::ostringstream msg;
    msg << "diverged at t = " << time_ << " s (step " << steps_ << "): " << e.what();
    throw Diverged(msg.str());
  }
  p_.xr = p_.x;
  p_.yr = p_.y;
  verlet_->build(p_, p_.xr, p_.yr, all_dummies_);
  geometry_frozen_ = false;
}

void SphSolver::update_neighbours() {
  if (verlet_->rows() != p_.size() || verlet_->needs_rebuild(p_))
    rebuild_neighbours();
  else if (!ghosts_->empty())
    ghosts_->refresh(p_, verlet_->step_work());
}

double SphSolver::next_time_step() const {
  // CFL on the elastic wave speed plus the particle speed, and the force criterion.
  const double cfl = scene_.sph.cfl;
  double dt = cfl * h_ / (sound_speed_ + last_.vmax);
  if (last_.amax > 0) dt = std::min(dt, cfl * std::sqrt(h_ / last_.amax));
  return dt;
}

void SphSolver::update_stress(double dt) {
  const size_t n = p_.size();
  const double crack_strain = scene_.sph.plastic_factor_strain;
  for_each_block(verlet_->step_work(), n, [&](size_t first, size_t last) {
    for (size_t i = first; i < last; ++i) {
      if (p_.kind[i] != Kind::real) continue;
      const ElasticModuli& m = moduli_[p_.material[i]];
      const DruckerPrager* dp = dp_[p_.material[i]].get();
      const Stress s{p_.sxx[i], p_.syy[i], p_.sxy[i], p_.szz[i]};
      const VelocityGradient L{p_.lxx[i], p_.lxy[i], p_.lyx[i], p_.lyy[i]};
      Stress out = jaumann_elastic_update(s, L, dt, m);
      double opening = 0.0;
      if (dp) {
        const DruckerPragerResult r = dp->update(out);
        out = r.stress;
        p_.eps_p[i] += r.d_eq_plastic_strain;
        opening = r.d_opening_strain;
        p_.state[i] = static_cast<uint8_t>(r.state);
        // Plastic for the plastic factor: yielding in this step (the paper), or, when the scene
        // sets sph.plastic_factor_strain, accumulated plastic strain beyond it (a crack, once
        // opened, stays open).
        p_.cracked[i] = crack_strain > 0 ? (p_.eps_p[i] >= crack_strain) : (r.state != PlasticState::elastic);
      }
      p_.sxx[i] = out.xx;
      p_.syy[i] = out.yy;
      p_.sxy[i] = out.xy;
      p_.szz[i] = out.zz;
      // Continuity, less the opening: a particle whose dilation went beyond the apex of the
      // yield surface this step (tension branch) separates from its neighbours; the volume
      // of that opening is void, not material, so it does not lower the density
      // (rho (1 - d_eps_open) -> rho, to first order in the step's strain). Under small
      // strain the density is that of the reference configuration.
      if (!small_strain_) p_.rho[i] += dt * p_.drho[i] + p_.rho[i] * opening;
    }
  });
}

template <typename Kernel>
StepDiagnostics SphSolver::step_with(const Kernel& kernel) {
  const double dt = next_time_step();
  if (!(dt > 1e-6 * dt_initial_)) {
    std::ostringstream msg;
    msg << "diverged at t = " << time_ << " s (step " << steps_ << "): time step collapsed to "
        << dt << " s (CFL condition cannot be met: max velocity " << last_.vmax
        << " m/s, max acceleration " << last_.amax << " m/s^2)";
    throw Diverged(msg.str());
  }
  // 1. neighbours. Under small strain no particle moves: the list, the kernel gradients and the
  // artificial stress factors of the first step hold for the run, and only the ghosts' mirrored
  // state is refreshed.
  if (small_strain_ && geometry_frozen_) {
    if (!ghosts_->empty()) ghosts_->refresh(p_, verlet_->step_work());
  } else {
    update_neighbours();
    gradients_.compute(p_, *verlet_, kernel, params_.kernel_correction);
  }
  // 2. kinematics
  compute_kinematics(p_, *verlet_, gradients_, params_);
  // 3. stress
  update_stress(dt);
  // 4. boundaries
  if (body_x_.empty())
    dummies_->update_stress(p_, *verlet_, kernel);
  else
    dummies_->update_stress(p_, *verlet_, kernel, body_x_.data(), body_y_.data());
  if (!ghosts_->empty()) ghosts_->refresh(p_, verlet_->step_work());
  // 5. momentum
  stress_over_rho2_.compute(p_, params_.art_stress_eps, params_.kernel_correction,
                            verlet_->step_work());
  if (!stress_over_rho2_.rxx.empty() && !(small_strain_ && geometry_frozen_))
    art_factors_.compute(p_, *verlet_, kernel, params_.dx, params_.art_stress_n, params_.art_stress_relative);
  geometry_frozen_ = small_strain_;
  compute_acceleration(p_, *verlet_, gradients_, art_factors_, params_, stress_over_rho2_);
  if (!body_x_.empty()) add_body_force();
  // 6. integrate (symplectic Euler: kick with the new stress, then drift)
  const size_t n = p_.size();
  double vmax2 = 0.0, amax2 = 0.0, depth = 0.0;
  long bad = -1, contacts = 0;
  const WallContact& contact = *contact_;
#pragma omp parallel reduction(max : vmax2, amax2, bad, depth) reduction(+ : contacts) \
    num_threads(team_size()) if (parallel(n))
  {
    const auto [first, last] =
        verlet_->step_work().block(omp_get_thread_num(), omp_get_num_threads(), n);
    for (size_t i = first; i < last; ++i) {
      if (p_.kind[i] != Kind::real) continue;
      p_.vx[i] += dt * p_.ax[i];
      p_.vy[i] += dt * p_.ay[i];
      if (!small_strain_) {
        p_.x[i] += dt * p_.vx[i];
        p_.y[i] += dt * p_.vy[i];
        contacts += contact.apply(p_, i, depth);
      } else {
        ux_[p_.id[i]] += dt * p_.vx[i];
        uy_[p_.id[i]] += dt * p_.vy[i];
      }
      const double v2 = p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i];
      const double a2 = p_.ax[i] * p_.ax[i] + p_.ay[i] * p_.ay[i];
      if (!std::isfinite(v2) || !std::isfinite(p_.sxx[i] + p_.syy[i] + p_.sxy[i])) bad = static_cast<long>(i);
      vmax2 = std::max(vmax2, v2);
      amax2 = std::max(amax2, a2);
    }
  }
  if (bad >= 0) {
    const size_t i = static_cast<size_t>(bad);
    std::ostringstream msg;
    msg << "diverged at t = " << time_ << " s (step " << steps_ << "): particle " << p_.id[i]
        << " at (" << p_.x[i] << ", " << p_.y[i] << ") has a non-finite velocity or stress";
    throw Diverged(msg.str());
  }
  verlet_->rebalance_work();
  time_ += dt;
  ++steps_;
  last_ = {dt, std::sqrt(vmax2), std::sqrt(amax2), contacts, depth};
  return last_;
}

StepDiagnostics SphSolver::step() {
  // The governor's team size for this step, reset on the way out (also by an exception).
  struct Team {
    explicit Team(int t) { set_team_size(t); }
    ~Team() { set_team_size(0); }
  } team(governor_.begin_step());
  const double start = omp_get_wtime();
  const size_t builds = verlet_->builds();
  const StepDiagnostics d = scene_.sph.kernel == slope::KernelType::cubic_spline
                                ? step_with(CubicSpline(h_))
                                : step_with(WendlandC2(h_));
  governor_.end_step(omp_get_wtime() - start, verlet_->builds() == builds);
  return d;
}

}  // namespace sph
