// The kernel gradients of one step: for every entry e = (i, j) of the Verlet list,
//   g_e = grad_i W_ij = F(r_ij) (x_i - x_j)   where r_ij < support,   0 beyond it
// (the list holds pairs up to support + skin; an entry beyond the support adds exact zeros to
// the pair sums, as if it were left out). Evaluated once per step at the step's positions and
// read by the kinematics and the momentum pass (interactions.h), which see the same positions:
// each kernel gradient is computed once per step instead of once in each pass.
//
// A pair of real particles is evaluated once: its mirrored entry (verlet_list.h) gets the
// negated gradient of its partner, bit for bit what evaluating it would give.
//
// Owns the per-entry arrays gx, gy. The entry loop is a map (no reduction), vectorised; each
// row is written by one thread, so the values do not depend on the number of threads.
#pragma once

#include "parallel.h"
#include "particles.h"
#include "verlet_list.h"

#include <cmath>
#include <vector>

namespace sph {

struct PairGradients {
  std::vector<double> gx, gy;

  // rows_of_dummies: also the rows of the (reachable) dummies, needed by the kernel-gradient
  // correction (their moment matrix); the plain passes read only the real particles' rows.
  template <typename Kernel>
  void compute(const Particles& p, const VerletList& list, const Kernel& kernel,
               bool rows_of_dummies) {
    const size_t n = p.size();
    gx.resize(list.entries());
    gy.resize(list.entries());
    const double support2 = kernel.support() * kernel.support();
    const uint32_t* nb = list.neighbours();
    const double* x = p.x.data();
    const double* y = p.y.data();
    double* gxe = gx.data();
    double* gye = gy.data();
    for_each_block(list.step_work(), n, [&](size_t first, size_t last) {
      for (size_t i = first; i < last; ++i) {
        if (p.kind[i] != Kind::real && !(rows_of_dummies && p.kind[i] == Kind::dummy)) continue;
        const double xi = x[i], yi = y[i];
        const uint32_t b = list.begin(i), e = list.mirror_begin(i);
#pragma omp simd
        for (uint32_t k = b; k < e; ++k) {
          const uint32_t j = nb[k];
          const double rx = xi - x[j], ry = yi - y[j];
          const double r2 = rx * rx + ry * ry;
          const double fr = kernel.F(std::sqrt(r2));
          const double f = r2 < support2 ? fr : 0.0;
          gxe[k] = f * rx;
          gye[k] = f * ry;
        }
      }
    });
    // The mirrored entries (real pairs only, whose rows were all evaluated above).
    const uint32_t* partner = list.partners();
    for_each_block(list.step_work(), n, [&](size_t first, size_t last) {
      for (size_t i = first; i < last; ++i) {
        const uint32_t b = list.mirror_begin(i), e = list.end(i);
#pragma omp simd
        for (uint32_t k = b; k < e; ++k) {
          gxe[k] = -gxe[partner[k]];
          gye[k] = -gye[partner[k]];
        }
      }
    });
  }
  size_t bytes() const { return 8 * (gx.capacity() + gy.capacity()); }
};

}  // namespace sph
