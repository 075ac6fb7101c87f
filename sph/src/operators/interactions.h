// The SPH pair sums of one time step, for the real particles.
//
// Owns the two neighbour passes; both are gathers (particle i sums over its neighbours j and
// writes only its own rates), so they run in parallel with results independent of the number
// of threads and of the schedule, bit for bit. The neighbours are the rows of the Verlet list
// (verlet_list.h) and grad_i W_ij the step's stored gradients (pair_gradients.h), evaluated
// once per pair entry and step for both passes; entries beyond the support carry a zero
// gradient and add exact zeros. The entry loops are OpenMP simd reductions (vectorised; the
// order of a particle's sum is fixed by its row, not by the threads).
//
// Pass 1, kinematics (eqs. 9 and 17):
//   L_i = sum_j f_ij (m_j / rho_j) (v_j - v_i) (x) grad_i W_ij   (velocity gradient)
//   d rho_i / dt = sum_j f_ij m_j (v_i - v_j) . grad_i W_ij       (continuity)
// Pass 2, momentum (eqs. 8 and 16, tension positive, so the stress sum enters with +):
//   d v_i / dt = sum_j m_j [ f_ij (sigma_i / rho_i^2 + sigma_j / rho_j^2)
//                            + (R_i + R_j) phi_ij^n - Pi_ij I ] . grad_i W_ij
//                + g - zeta v_i + (wall repulsion of untreated dummies)
// with grad_i W_ij = F(r_ij) (x_i - x_j), the plastic factor f_ij = 0 when both particles are
// plastic (Particles::cracked) and the scene switches the factor on (1 otherwise), Monaghan's artificial viscosity
//   Pi_ij = (-alpha c mu_ij + beta mu_ij^2) / rho_ij,  mu_ij = h v_ij . x_ij / (r_ij^2 + 0.01 h^2)
// for approaching pairs (v_ij . x_ij < 0), dummies included; with a wall dummy j the wall's
// dashpot besides (docs/sph_method.md, Stability at rest), the same linear form on the
// wall-normal components alone, acting along the dummy's wall normal n_j:
//   a_i += - m_j D_ij (grad_i W_ij . n_j) n_j,
//   D_ij = -alpha_wall c mu_n / rho_ij,  mu_n = h (v_i . n_j)(x_ij . n_j) / (r_ij^2 + 0.01 h^2),
// in both directions of the normal motion and only while particle i is elastic in the step:
// sliding along the wall it does nothing (the basal friction of a flow stays the material's),
// and a yielding particle dissipates by its own plastic flow. And the Monaghan/Gray artificial stress R (only
// where a scene asks for it), phi_ij = W(r_ij) / W(dx); in the relative form of the SRF runs
// (slope-sph fos --artificial-stress) phi_ij^n - phi0_ij^n, phi0_ij = W(|X_i - X_j|) / W(dx);
// the step's factors per entry (artificial_stress_factors.h).
//
// Kernel-gradient correction (prm.kernel_correction, scene key sph.kernel_correction =
// "bonet_lok"; kernel_correction.h): pass 1 also forms the moment matrix M_i of every real and
// dummy particle and its regularised inverse C_i (ghosts: mirrored from the source), and uses
// grad~_i W_ij = C_i grad_i W_ij in L and d rho/dt, so L of a linear velocity field is exact:
//   L_i = sum_j V_j (v_j - v_i) (x) C_i grad_i W_ij,  d rho_i/dt = sum_j f_ij m_j (v_i - v_j) . C_i grad_i W_ij
// Pass 2 takes the stress term in Bonet & Lok's (1999) form
//   sum_j m_j f_ij [ (sigma_i / rho_i^2) C_i + (sigma_j / rho_j^2) C_j ] grad_i W_ij
// = sum_j m_j f_ij [ (sigma_i / rho_i^2) grad~_i W_ij - (sigma_j / rho_j^2) grad~_j W_ji ]:
// the pair terms of i and j are equal and opposite (linear momentum conserved), and the
// torque of each particle's own sum vanishes when M C^T = I (angular momentum, for uniform
// density). Artificial stress, viscosity and wall repulsion keep the plain gradient.
//
// Materials of several rest densities (a layered scene, InteractionParams::layered): a pair of
// two rest densities takes the stress term m_j (sigma_i + sigma_j) / (rho_i rho_j), i.e.
// m_i a_i = sum_j V_i V_j (sigma_i + sigma_j) grad_i W_ij (corrected: sigma C for sigma), which is
// independent of the density jump, antisymmetric in the pair (momentum conserved) and
// work-conjugate with L_i = sum_j V_j (v_j - v_i) (x) grad_i W_ij. The usual sigma/rho^2 form
// weighs the two sides of an interface by their densities: a two-layer column of 1000 over
// 2000 kg/m^3 then settled 8.2 % off its exact stress (1.4 % with this form, dx 0.1 m). Pairs of
// one rest density keep sigma_i/rho_i^2 + sigma_j/rho_j^2.
//
// Contact of plastic pairs: with f_ij = 0 two plastic particles would pass through each other
// under compression. A plastic pair whose particles are both in compression (in-plane mean
// stress < 0) therefore still exchanges its stress terms: the faces of a crack pressed
// together carry normal stress and friction, bounded by the (reduced) Drucker-Prager surface
// of the particles; a plastic pair with a particle in tension exchanges nothing: the crack is
// open. The artificial viscosity of approaching pairs stays on in both cases.
//
// The same f_ij enters the velocity gradient, the continuity and the stress terms of the
// momentum (the paper puts it in eqs. 16-17 only): the stress power sum_i V_i sigma_i : L_i is
// then the work the stress terms do on the motion, pair by pair, so an open crack neither
// strains its faces nor lets their stress act. With L over every pair a cracked particle took
// its neighbours' relative motion as strain but passed the stress only to the pairs that
// exchange: the three-crack slope at dx 0.16 m then fed one particle seven times its energy
// and threw it off the floor (docs/collapse.md). Pass 1 takes the cracked flags and the stress
// of the start of the step, pass 2 those the stress update set between them: the two differ
// for a pair whose particle cracks, or whose mean stress changes sign, within the step.
#pragma once

#include "artificial_stress_factors.h"
#include "cell_list.h"
#include "kernel_correction.h"
#include "pair_gradients.h"
#include "parallel.h"
#include "particles.h"
#include "verlet_list.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace sph {

struct InteractionParams {
  double h = 0.0;
  double dx = 0.0;
  double sound_speed = 0.0;
  double alpha = 0.0, beta = 0.0;   // artificial viscosity
  double alpha_wall = 0.0;          // its linear term in the pairs of a real particle and a dummy
  double art_stress_eps = 0.0;      // 0: off
  double art_stress_n = 2.55;
  // Relative form: the pair's value on the reference lattice is subtracted, phi_ij^n - phi0_ij^n
  // with phi0_ij = W(|X_i - X_j|) / W(dx) (X: Particles::x0), so the term vanishes on the
  // undeformed lattice and resists only the change of pair distances; pairs with a ghost carry
  // none (a ghost's x0 is its source's, not its mirror's).
  bool art_stress_relative = false;
  bool plastic_factor = false;
  double gx = 0.0, gy = 0.0;
  double damping = 0.0;             // zeta, 1/s
  double local_damping = 0.0;       // Cundall's local damping alpha (0: off), see the momentum pass
  bool wall_repulsion = false;      // untreated dummies
  double repulsion_D = 0.0, repulsion_r0 = 0.0;
  bool kernel_correction = false;   // Bonet-Lok corrected gradients (kernel_correction.h)
  // More than one rest density among the materials: the stress term of a pair of two rest
  // densities takes the density-jump form of the header comment. `rest_density` by material
  // (Particles::material).
  bool layered = false;
  std::vector<double> rest_density;
};


// The in-plane mean stress is compressive (a crack's faces are pressed together).
inline bool in_compression(double sxx, double syy) { return sxx + syy < 0.0; }

// The plastic factor with contact (header comment): whether the pair (i, j) exchanges its stress,
// strain and density terms. One rule for both passes, so that the sums stay work-conjugate.
inline bool pair_exchanges(bool plastic_i, bool cracked_j, bool compressed_i, bool compressed_j) {
  return !(plastic_i && cracked_j) || (compressed_i && compressed_j);
}

namespace detail {

template <bool Corrected>
void compute_kinematics(Particles& p, const VerletList& list, const PairGradients& g,
                        const InteractionParams& prm) {
  const size_t n = p.size();
  const bool pf = prm.plastic_factor;
  p.vol.resize(n);
  for_each_block(list.step_work(), n, [&](size_t first, size_t last) {
    for (size_t i = first; i < last; ++i) p.vol[i] = p.mass[i] / p.rho[i];
  });
  const uint32_t* nb = list.neighbours();
  const double *gx = g.gx.data(), *gy = g.gy.data();
  const double *x = p.x.data(), *y = p.y.data(), *vx = p.vx.data(), *vy = p.vy.data();
  const double *vl = p.vol.data(), *ms = p.mass.data();
  const uint8_t* cr = p.cracked.data();
  const double *sxx = p.sxx.data(), *syy = p.syy.data();
  for_each_block(list.step_work(), n, [&](size_t first, size_t last) {
    for (size_t i = first; i < last; ++i) {
      // With the correction the dummies get their C here too (their L is not needed); an
      // unreachable dummy has an empty row, hence C = I (never read).
      if (Corrected ? p.kind[i] == Kind::ghost : p.kind[i] != Kind::real) continue;
      const double xi = x[i], yi = y[i], vxi = vx[i], vyi = vy[i];
      const bool plastic_i = pf && cr[i];
      const bool comp_i = in_compression(sxx[i], syy[i]);
      double lxx = 0, lxy = 0, lyx = 0, lyy = 0, drho = 0;
      // Corrected: the moment matrix M and the density-rate tensor D_ab = sum m_j dv_a g_b.
      double mxx = 0, mxy = 0, myx = 0, myy = 0;
      double dxx = 0, dxy = 0, dyx = 0, dyy = 0;
      const uint32_t b = list.begin(i), e = list.end(i);
#pragma omp simd reduction(+ : lxx, lxy, lyx, lyy, drho, mxx, mxy, myx, myy, dxx, dxy, dyx, dyy)
      for (uint32_t k = b; k < e; ++k) {
        const uint32_t j = nb[k];
        const double gxw = gx[k], gyw = gy[k];
        const double dvx = vx[j] - vxi, dvy = vy[j] - vyi;
        // Plastic factor: the pairs that exchange stress in the momentum pass (an open crack
        // exchanges none) are the pairs that strain the particle (work-conjugate sums).
        const double ex = pair_exchanges(plastic_i, cr[j], comp_i, in_compression(sxx[j], syy[j])) ? 1.0 : 0.0;
        const double vol = ex * vl[j];
        lxx += vol * dvx * gxw;
        lxy += vol * dvx * gyw;
        lyx += vol * dvy * gxw;
        lyy += vol * dvy * gyw;
        const double mj = ex * ms[j];
        if constexpr (Corrected) {
          const double rx = xi - x[j], ry = yi - y[j], vg = vl[j];
          mxx -= vg * rx * gxw;  // (x_j - x_i) = -(rx, ry)
          mxy -= vg * rx * gyw;
          myx -= vg * ry * gxw;
          myy -= vg * ry * gyw;
          dxx += mj * dvx * gxw;
          dxy += mj * dvx * gyw;
          dyx += mj * dvy * gxw;
          dyy += mj * dvy * gyw;
        } else {
          drho -= mj * (dvx * gxw + dvy * gyw);
        }
      }
      if constexpr (Corrected) {
        const Matrix2 c = correction_matrix(Matrix2{mxx, mxy, myx, myy});
        p.cxx[i] = c.xx;
        p.cxy[i] = c.xy;
        p.cyx[i] = c.yx;
        p.cyy[i] = c.yy;
        if (p.kind[i] != Kind::real) continue;
        // L = L_raw C^T (sum_j V_j dv (x) C g), d rho/dt = -C : D.
        p.lxx[i] = lxx * c.xx + lxy * c.xy;
        p.lxy[i] = lxx * c.yx + lxy * c.yy;
        p.lyx[i] = lyx * c.xx + lyy * c.xy;
        p.lyy[i] = lyx * c.yx + lyy * c.yy;
        p.drho[i] = -(c.xx * dxx + c.xy * dxy + c.yx * dyx + c.yy * dyy);
      } else {
        p.lxx[i] = lxx;
        p.lxy[i] = lxy;
        p.lyx[i] = lyx;
        p.lyy[i] = lyy;
        p.drho[i] = drho;
      }
    }
  });
}

}  // namespace detail

// Pass 1, over the rows of `list` with the step's gradients `g` (computed with the dummies'
// rows when prm.kernel_correction). With prm.kernel_correction it also sets the correction C
// of the real and dummy particles (ghosts get theirs mirrored by FreeSlipGhosts::refresh).
inline void compute_kinematics(Particles& p, const VerletList& list, const PairGradients& g,
                               const InteractionParams& prm) {
  if (prm.kernel_correction)
    detail::compute_kinematics<true>(p, list, g, prm);
  else
    detail::compute_kinematics<false>(p, list, g, prm);
}

// Scratch arrays of pass 2: sigma / rho^2 and the artificial stress of every particle, and
// with the kernel-gradient correction the product S = (sigma / rho^2) C, so that the stress
// term (sigma_i/rho_i^2) C_i g + (sigma_j/rho_j^2) C_j g = (S_i + S_j) g reads four numbers of
// the neighbour instead of seven.
struct StressOverRho2 {
  std::vector<double> xx, yy, xy;
  std::vector<uint8_t> compressed;    // in-plane mean stress < 0
  std::vector<double> rxx, ryy, rxy;  // artificial stress R (empty when off)
  std::vector<double> sxx, sxy, syx, syy;  // S = (sigma / rho^2) C (empty without the correction)
  // Over the blocks of `part` (the step's: VerletList::step_work()), or over equal blocks.
  void compute(const Particles& p, double art_stress_eps, bool corrected, const WorkPartition& part);
  void compute(const Particles& p, double art_stress_eps, bool corrected = false) {
    compute(p, art_stress_eps, corrected, WorkPartition{});
  }
};

namespace detail {

// Art: artificial stress on; Repel: Lennard-Jones repulsion of untreated dummies; Layered: pairs
// of two materials take the density-jump form of the stress term (header comment).
template <bool Corrected, bool Art, bool Repel, bool Layered>
void compute_acceleration(Particles& p, const VerletList& list, const PairGradients& g,
                          const ArtificialStressFactors& art, const InteractionParams& prm,
                          const StressOverRho2& A) {
  const size_t n = p.size();
  const bool pf = prm.plastic_factor;
  const double h = prm.h, eta2 = 0.01 * h * h;
  const double alpha_c = -prm.alpha * prm.sound_speed, beta = prm.beta;
  const double alpha_wall_c = -prm.alpha_wall * prm.sound_speed;
  const double* art_f = art.f.data();
  const double rep_D = prm.repulsion_D, rep_r0 = prm.repulsion_r0;
  const uint32_t* nb = list.neighbours();
  const double *gx = g.gx.data(), *gy = g.gy.data();
  const double *x = p.x.data(), *y = p.y.data(), *vx = p.vx.data(), *vy = p.vy.data();
  const double *rho = p.rho.data(), *ms = p.mass.data();
  const double *nx = p.nx.data(), *ny = p.ny.data();
  const double *Axx = A.xx.data(), *Ayy = A.yy.data(), *Axy = A.xy.data();
  const double *Sxx = A.sxx.data(), *Sxy = A.sxy.data(), *Syx = A.syx.data(), *Syy = A.syy.data();
  const double *Rxx = A.rxx.data(), *Ryy = A.ryy.data(), *Rxy = A.rxy.data();
  const uint8_t *cr = p.cracked.data(), *comp = A.compressed.data(), *st = p.state.data();
  const uint8_t* mat = p.material.data();
  const double* rho0 = prm.rest_density.data();
  const Kind* kd = p.kind.data();
  for_each_block(list.step_work(), n, [&](size_t first, size_t last) {
    for (size_t i = first; i < last; ++i) {
      if (kd[i] != Kind::real) continue;
      const double xi = x[i], yi = y[i], vxi = vx[i], vyi = vy[i], rhoi = rho[i];
      const double axx = Axx[i], ayy = Ayy[i], axy = Axy[i];
      const bool plastic_i = pf && cr[i];
      const bool comp_i = comp[i];
      // The wall's dashpot damps the elastic motion of a particle at the wall; a particle that
      // yields this step dissipates by its own plastic flow (see the header comment).
      const double dash_c = st[i] == 0 ? alpha_wall_c : 0.0;
      double sixx = 0, sixy = 0, siyx = 0, siyy = 0;
      if constexpr (Corrected) {
        sixx = Sxx[i];
        sixy = Sxy[i];
        siyx = Syx[i];
        siyy = Syy[i];
      }
      double rixx = 0, riyy = 0, rixy = 0;
      if constexpr (Art) {
        rixx = Rxx[i];
        riyy = Ryy[i];
        rixy = Rxy[i];
      }
      double ax = 0, ay = 0;
      const uint32_t b = list.begin(i), e = list.end(i);
#pragma omp simd reduction(+ : ax, ay)
      for (uint32_t k = b; k < e; ++k) {
        const uint32_t j = nb[k];
        const double gxw = gx[k], gyw = gy[k];
        const double rx = xi - x[j], ry = yi - y[j];
        const double r2 = rx * rx + ry * ry;
        // Plastic factor and contact: see the header comment.
        const double ex = pair_exchanges(plastic_i, cr[j], comp_i, comp[j]) ? 1.0 : 0.0;
        double txx, tyy, txy;
        // Corrected: the stress term (S_i + S_j) g, S = (sigma/rho^2) C, kept in (sx, sy); t
        // then holds only the artificial stress and viscosity (plain gradient).
        double sx = 0, sy = 0;
        // Density jump (Layered): sigma_i/rho_i^2 + sigma_j/rho_j^2 -> (sigma_i + sigma_j)/(rho_i rho_j)
        // for a pair of two rest densities, i.e. each side scaled by q = rho_i/rho_j (1/q); q = 1
        // exactly for a pair of one rest density, so those pairs add what they add without it.
        double qi = 1.0, qj = 1.0;
        if constexpr (Layered) {
          if (rho0[mat[i]] != rho0[mat[j]]) {
            qi = rhoi / rho[j];
            qj = rho[j] / rhoi;
          }
        }
        if constexpr (Corrected) {
          txx = tyy = txy = 0.0;
          if constexpr (Layered) {
            sx = ex * ((sixx * qi + Sxx[j] * qj) * gxw + (sixy * qi + Sxy[j] * qj) * gyw);
            sy = ex * ((siyx * qi + Syx[j] * qj) * gxw + (siyy * qi + Syy[j] * qj) * gyw);
          } else {
            sx = ex * ((sixx + Sxx[j]) * gxw + (sixy + Sxy[j]) * gyw);
            sy = ex * ((siyx + Syx[j]) * gxw + (siyy + Syy[j]) * gyw);
          }
        } else if constexpr (Layered) {
          txx = ex * (axx * qi + Axx[j] * qj);
          tyy = ex * (ayy * qi + Ayy[j] * qj);
          txy = ex * (axy * qi + Axy[j] * qj);
        } else {
          txx = ex * (axx + Axx[j]);
          tyy = ex * (ayy + Ayy[j]);
          txy = ex * (axy + Axy[j]);
        }
        if constexpr (Art) {
          const double fn = art_f[k];
          txx += fn * (rixx + Rxx[j]);
          tyy += fn * (riyy + Ryy[j]);
          txy += fn * (rixy + Rxy[j]);
        }
        // Monaghan's viscosity, approaching pairs only (every pair, dummies included).
        const double vr = (vxi - vx[j]) * rx + (vyi - vy[j]) * ry;
        const double rho_ij = 0.5 * (rhoi + rho[j]);
        const double mu = h * vr / (r2 + eta2);
        const double pi_ij = (alpha_c * mu + beta * mu * mu) / rho_ij;
        const double pi = vr < 0.0 ? pi_ij : 0.0;
        txx -= pi;
        tyy -= pi;
        // The wall's dashpot (dummy j, wall normal n_j): the same linear form on the normal
        // components alone, acting along n_j, for a particle moving into the wall; motion along
        // the wall is left to the material's own stress (see the header comment).
        const double nxj = nx[j], nyj = ny[j];  // zero unless j is a dummy
        const double vn = vxi * nxj + vyi * nyj, rn = rx * nxj + ry * nyj;
        const double mu_n = h * vn * rn / (r2 + eta2);
        const double dash = dash_c * mu_n / rho_ij;
        const double dash_g = dash * (gxw * nxj + gyw * nyj);
        const double mj = ms[j];
        if constexpr (Corrected) {
          ax += mj * (sx + txx * gxw + txy * gyw - dash_g * nxj);
          ay += mj * (sy + txy * gxw + tyy * gyw - dash_g * nyj);
        } else {
          ax += mj * (txx * gxw + txy * gyw - dash_g * nxj);
          ay += mj * (txy * gxw + tyy * gyw - dash_g * nyj);
        }
        if constexpr (Repel) {
          // Lennard-Jones repulsion (Monaghan 1994): D [(r0/r)^12 - (r0/r)^4] x_ij / r^2.
          const double r = std::sqrt(r2);
          if (kd[j] == Kind::dummy && r < rep_r0) {
            const double q = rep_r0 / r, q2 = q * q, q4 = q2 * q2;
            const double f = rep_D * (q4 * q4 * q4 - q4) / r2;
            ax += f * rx;
            ay += f * ry;
          }
        }
      }
      // The unbalanced force per unit mass f = (pair sums) + g, less the mass-proportional
      // damping zeta v and Cundall's local damping alpha |f| sign(v) (per component: it
      // takes a fraction alpha of the force away while the particle moves with it and adds it
      // while it moves against it, so oscillations lose energy, while a steadily driven motion
      // is not braked to a terminal velocity as zeta v brakes it).
      const double fx = ax + prm.gx, fy = ay + prm.gy;
      double lx = 0.0, ly = 0.0;
      if (prm.local_damping > 0.0) {
        lx = prm.local_damping * std::abs(fx) * static_cast<double>((vxi > 0.0) - (vxi < 0.0));
        ly = prm.local_damping * std::abs(fy) * static_cast<double>((vyi > 0.0) - (vyi < 0.0));
      }
      p.ax[i] = fx - prm.damping * vxi - lx;
      p.ay[i] = fy - prm.damping * vyi - ly;
    }
  });
}

template <bool Corrected, bool Art>
void compute_acceleration_repel(Particles& p, const VerletList& list, const PairGradients& g,
                                const ArtificialStressFactors& art, const InteractionParams& prm,
                                const StressOverRho2& A) {
  if (prm.wall_repulsion)
    prm.layered ? compute_acceleration<Corrected, Art, true, true>(p, list, g, art, prm, A)
                : compute_acceleration<Corrected, Art, true, false>(p, list, g, art, prm, A);
  else
    prm.layered ? compute_acceleration<Corrected, Art, false, true>(p, list, g, art, prm, A)
                : compute_acceleration<Corrected, Art, false, false>(p, list, g, art, prm, A);
}

template <bool Corrected>
void compute_acceleration_art(Particles& p, const VerletList& list, const PairGradients& g,
                              const ArtificialStressFactors& art, const InteractionParams& prm,
                              const StressOverRho2& A) {
  if (!A.rxx.empty())
    compute_acceleration_repel<Corrected, true>(p, list, g, art, prm, A);
  else
    compute_acceleration_repel<Corrected, false>(p, list, g, art, prm, A);
}

}  // namespace detail

// Pass 2, over the rows of `list` with the step's gradients `g` and, where A carries an
// artificial stress, the step's factors `art` (computed for prm's form). With
// prm.kernel_correction the C of every particle must be set (compute_kinematics, then
// FreeSlipGhosts::refresh for the ghosts) before A is computed with `corrected`.
inline void compute_acceleration(Particles& p, const VerletList& list, const PairGradients& g,
                                 const ArtificialStressFactors& art, const InteractionParams& prm,
                                 const StressOverRho2& A) {
  if (prm.kernel_correction && A.sxx.size() != p.size())
    throw std::logic_error("compute_acceleration: StressOverRho2 computed without the correction");
  if (!A.rxx.empty() && art.f.size() != list.entries())
    throw std::logic_error("compute_acceleration: artificial stress without its factors");
  if (prm.kernel_correction)
    detail::compute_acceleration_art<true>(p, list, g, art, prm, A);
  else
    detail::compute_acceleration_art<false>(p, list, g, art, prm, A);
}

// The same with the factors computed here (tests, benchmarks: no cache across steps).
template <typename Kernel>
void compute_acceleration(Particles& p, const VerletList& list, const PairGradients& g,
                          const Kernel& kernel, const InteractionParams& prm,
                          const StressOverRho2& A) {
  ArtificialStressFactors art;
  if (!A.rxx.empty()) art.compute(p, list, kernel, prm.dx, prm.art_stress_n, prm.art_stress_relative);
  compute_acceleration(p, list, g, art, prm, A);
}

// The same passes with the neighbours found on a cell list (tests, one-pass benchmarks): a
// list without skin over the current positions, every dummy with a row, and its gradients.
template <typename Kernel>
void compute_kinematics(Particles& p, const CellList& cells, const Kernel& kernel,
                        const InteractionParams& prm) {
  const VerletList list = list_within_support(p, cells, kernel.support());
  PairGradients g;
  g.compute(p, list, kernel, prm.kernel_correction);
  compute_kinematics(p, list, g, prm);
}

template <typename Kernel>
void compute_acceleration(Particles& p, const CellList& cells, const Kernel& kernel,
                          const InteractionParams& prm, const StressOverRho2& A) {
  const VerletList list = list_within_support(p, cells, kernel.support());
  PairGradients g;
  g.compute(p, list, kernel, false);
  compute_acceleration(p, list, g, kernel, prm, A);
}

}  // namespace sph
