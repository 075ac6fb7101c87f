// The SPH pair sums of one time step, for the real particles.
//
// Owns the two neighbour passes; both are gathers (particle i sums over its neighbours j and
// writes only its own rates), so they run in parallel with results independent of the number
// of threads, bit for bit.
//
// Pass 1, kinematics (eqs. 9 and 17):
//   L_i = sum_j (m_j / rho_j) (v_j - v_i) (x) grad_i W_ij        (velocity gradient)
//   d rho_i / dt = sum_j f_ij m_j (v_i - v_j) . grad_i W_ij       (continuity)
// Pass 2, momentum (eqs. 8 and 16, tension positive, so the stress sum enters with +):
//   d v_i / dt = sum_j m_j [ f_ij (sigma_i / rho_i^2 + sigma_j / rho_j^2)
//                            + (R_i + R_j) phi_ij^n - Pi_ij I ] . grad_i W_ij
//                + g - zeta v_i + (wall repulsion of untreated dummies)
// with grad_i W_ij = F(r_ij) (x_i - x_j), the plastic factor f_ij = 0 when both particles are
// plastic (Particles::cracked) and the scene switches the factor on (1 otherwise), Monaghan's artificial viscosity
//   Pi_ij = (-alpha c mu_ij + beta mu_ij^2) / rho_ij,  mu_ij = h v_ij . x_ij / (r_ij^2 + 0.01 h^2)
// for approaching pairs (v_ij . x_ij < 0), and the Monaghan/Gray artificial stress R (only
// where a scene asks for it), phi_ij = W(r_ij) / W(dx).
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
// Contact of plastic pairs: with f_ij = 0 two plastic particles would pass through each other
// under compression. A plastic pair whose particles are both in compression (in-plane mean
// stress < 0) therefore still exchanges its stress terms: the faces of a crack pressed
// together carry normal stress and friction, bounded by the (reduced) Drucker-Prager surface
// of the particles; a plastic pair with a particle in tension exchanges nothing: the crack is
// open. The artificial viscosity of approaching pairs stays on in both cases.
#pragma once

#include "cell_list.h"
#include "kernel_correction.h"
#include "parallel.h"
#include "particles.h"

#include <cmath>
#include <vector>

namespace sph {

struct InteractionParams {
  double h = 0.0;
  double dx = 0.0;
  double sound_speed = 0.0;
  double alpha = 0.0, beta = 0.0;   // artificial viscosity
  double art_stress_eps = 0.0;      // 0: off
  double art_stress_n = 2.55;
  bool plastic_factor = false;
  double gx = 0.0, gy = 0.0;
  double damping = 0.0;             // zeta, 1/s
  bool wall_repulsion = false;      // untreated dummies
  double repulsion_D = 0.0, repulsion_r0 = 0.0;
  bool kernel_correction = false;   // Bonet-Lok corrected gradients (kernel_correction.h)
};


namespace detail {

template <bool Corrected, typename Kernel>
void compute_kinematics(Particles& p, const CellList& cells, const Kernel& kernel,
                        const InteractionParams& prm) {
  const size_t n = p.size();
  const double support2 = kernel.support() * kernel.support();
  const bool pf = prm.plastic_factor;
  p.vol.resize(n);
  for (size_t i = 0; i < n; ++i) p.vol[i] = p.mass[i] / p.rho[i];
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
  for (size_t i = 0; i < n; ++i) {
    // With the correction the dummies get their C here too (their L is not needed).
    if (Corrected ? p.kind[i] == Kind::ghost : p.kind[i] != Kind::real) continue;
    const double xi = p.x[i], yi = p.y[i], vxi = p.vx[i], vyi = p.vy[i];
    const bool plastic_i = pf && p.cracked[i];
    double lxx = 0, lxy = 0, lyx = 0, lyy = 0, drho = 0;
    // Corrected: the moment matrix M and the density-rate tensor D_ab = sum m_j dv_a g_b.
    double mxx = 0, mxy = 0, myx = 0, myy = 0;
    double dxx = 0, dxy = 0, dyx = 0, dyy = 0;
    cells.for_each_candidate(xi, yi, [&](uint32_t j) {
      const double rx = xi - p.x[j], ry = yi - p.y[j];
      const double r2 = rx * rx + ry * ry;
      if (r2 >= support2 || j == i) return;
      const double F = kernel.F(std::sqrt(r2));
      const double gxw = F * rx, gyw = F * ry;
      const double dvx = p.vx[j] - vxi, dvy = p.vy[j] - vyi;
      const double vol = p.vol[j];
      lxx += vol * dvx * gxw;
      lxy += vol * dvx * gyw;
      lyx += vol * dvy * gxw;
      lyy += vol * dvy * gyw;
      if constexpr (Corrected) {
        mxx -= vol * rx * gxw;  // (x_j - x_i) = -(rx, ry)
        mxy -= vol * rx * gyw;
        myx -= vol * ry * gxw;
        myy -= vol * ry * gyw;
        if (!(plastic_i && p.cracked[j])) {
          const double mj = p.mass[j];
          dxx += mj * dvx * gxw;
          dxy += mj * dvx * gyw;
          dyx += mj * dvy * gxw;
          dyy += mj * dvy * gyw;
        }
      } else {
        if (!(plastic_i && p.cracked[j])) drho -= p.mass[j] * (dvx * gxw + dvy * gyw);
      }
    });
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
}

}  // namespace detail

// Pass 1. With prm.kernel_correction it also sets the correction C of the real and dummy
// particles (ghosts get theirs mirrored by FreeSlipGhosts::refresh).
template <typename Kernel>
void compute_kinematics(Particles& p, const CellList& cells, const Kernel& kernel,
                        const InteractionParams& prm) {
  if (prm.kernel_correction)
    detail::compute_kinematics<true>(p, cells, kernel, prm);
  else
    detail::compute_kinematics<false>(p, cells, kernel, prm);
}

// Scratch arrays of pass 2: sigma / rho^2 and the artificial stress of every particle.
struct StressOverRho2 {
  std::vector<double> xx, yy, xy;
  std::vector<uint8_t> compressed;    // in-plane mean stress < 0
  std::vector<double> rxx, ryy, rxy;  // artificial stress R (empty when off)
  void compute(const Particles& p, double art_stress_eps);
};

namespace detail {

template <bool Corrected, typename Kernel>
void compute_acceleration(Particles& p, const CellList& cells, const Kernel& kernel,
                          const InteractionParams& prm, const StressOverRho2& A) {
  const size_t n = p.size();
  const double support2 = kernel.support() * kernel.support();
  const bool pf = prm.plastic_factor;
  const bool art = !A.rxx.empty();
  const double inv_w_dx = 1.0 / kernel.W(prm.dx);
  const double h = prm.h, eta2 = 0.01 * h * h;
#pragma omp parallel for schedule(static) if (n >= kMinParallelParticles)
  for (size_t i = 0; i < n; ++i) {
    if (p.kind[i] != Kind::real) continue;
    const double xi = p.x[i], yi = p.y[i], vxi = p.vx[i], vyi = p.vy[i], rhoi = p.rho[i];
    const double axx = A.xx[i], ayy = A.yy[i], axy = A.xy[i];
    const bool plastic_i = pf && p.cracked[i];
    double cixx = 1, cixy = 0, ciyx = 0, ciyy = 1;
    if constexpr (Corrected) {
      cixx = p.cxx[i];
      cixy = p.cxy[i];
      ciyx = p.cyx[i];
      ciyy = p.cyy[i];
    }
    double ax = 0, ay = 0;
    cells.for_each_candidate(xi, yi, [&](uint32_t j) {
      const double rx = xi - p.x[j], ry = yi - p.y[j];
      const double r2 = rx * rx + ry * ry;
      if (r2 >= support2 || j == i) return;
      const double r = std::sqrt(r2);
      const double F = kernel.F(r);
      const double gxw = F * rx, gyw = F * ry;
      const bool exchange =
          !(plastic_i && p.cracked[j]) || (A.compressed[i] && A.compressed[j]);
      double txx, tyy, txy;
      // Corrected: the stress term (sigma_i/rho_i^2) C_i g + (sigma_j/rho_j^2) C_j g, kept in
      // (sx, sy); t then holds only the artificial stress and viscosity (plain gradient).
      double sx = 0, sy = 0;
      if constexpr (Corrected) {
        txx = tyy = txy = 0.0;
        if (exchange) {
          const double gix = cixx * gxw + cixy * gyw, giy = ciyx * gxw + ciyy * gyw;
          const double gjx = p.cxx[j] * gxw + p.cxy[j] * gyw;
          const double gjy = p.cyx[j] * gxw + p.cyy[j] * gyw;
          sx = axx * gix + axy * giy + A.xx[j] * gjx + A.xy[j] * gjy;
          sy = axy * gix + ayy * giy + A.xy[j] * gjx + A.yy[j] * gjy;
        }
      } else if (exchange) {
        txx = axx + A.xx[j];
        tyy = ayy + A.yy[j];
        txy = axy + A.xy[j];
      } else {
        txx = tyy = txy = 0.0;
      }
      if (art) {
        const double phi = kernel.W(r) * inv_w_dx;
        const double fn = std::pow(phi, prm.art_stress_n);
        txx += fn * (A.rxx[i] + A.rxx[j]);
        tyy += fn * (A.ryy[i] + A.ryy[j]);
        txy += fn * (A.rxy[i] + A.rxy[j]);
      }
      const double vr = (vxi - p.vx[j]) * rx + (vyi - p.vy[j]) * ry;
      if (vr < 0.0) {
        const double mu = h * vr / (r2 + eta2);
        const double pi = (-prm.alpha * prm.sound_speed * mu + prm.beta * mu * mu) /
                          (0.5 * (rhoi + p.rho[j]));
        txx -= pi;
        tyy -= pi;
      }
      const double mj = p.mass[j];
      if constexpr (Corrected) {
        ax += mj * (sx + txx * gxw + txy * gyw);
        ay += mj * (sy + txy * gxw + tyy * gyw);
      } else {
        ax += mj * (txx * gxw + txy * gyw);
        ay += mj * (txy * gxw + tyy * gyw);
      }
      if (prm.wall_repulsion && p.kind[j] == Kind::dummy && r < prm.repulsion_r0) {
        // Lennard-Jones repulsion (Monaghan 1994): D [(r0/r)^12 - (r0/r)^4] x_ij / r^2.
        const double q = prm.repulsion_r0 / r, q2 = q * q, q4 = q2 * q2;
        const double f = prm.repulsion_D * (q4 * q4 * q4 - q4) / r2;
        ax += f * rx;
        ay += f * ry;
      }
    });
    p.ax[i] = ax + prm.gx - prm.damping * vxi;
    p.ay[i] = ay + prm.gy - prm.damping * vyi;
  }
}

}  // namespace detail

// Pass 2. With prm.kernel_correction the C of every particle must be set (compute_kinematics,
// then FreeSlipGhosts::refresh for the ghosts).
template <typename Kernel>
void compute_acceleration(Particles& p, const CellList& cells, const Kernel& kernel,
                          const InteractionParams& prm, const StressOverRho2& A) {
  if (prm.kernel_correction)
    detail::compute_acceleration<true>(p, cells, kernel, prm, A);
  else
    detail::compute_acceleration<false>(p, cells, kernel, prm, A);
}

}  // namespace sph
