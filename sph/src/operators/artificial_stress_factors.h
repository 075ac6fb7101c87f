// The per-entry factors of the Monaghan/Gray artificial stress in the momentum pass
// (interactions.h): for every entry e = (i, j) of the Verlet list of a real particle i,
//   f_e = phi_ij^n                    (Gray's form, sph.artificial_stress)
//   f_e = phi_ij^n - phi0_ij^n        (the relative form of the SRF runs; 0 when j is a ghost,
//                                      whose x0 is its source's, not its mirror's)
// with phi_ij = W(r_ij) / W(dx) at the step's positions and phi0_ij = W(|X_i - X_j|) / W(dx) on
// the reference positions X (Particles::x0).
//
// Owns the array f and a cache of phi0^n. The power is the cost of the term (two pow per entry
// and step took two thirds of an SRF run's time at dx 0.0125), so a real pair is evaluated once
// and its mirrored entry (verlet_list.h) copies it, bit for bit what evaluating it would give
// (r_ij^2 and |X_i - X_j|^2 do not depend on the order of the pair); and phi0^n, which depends
// only on the reference positions, once per build of the list instead of once per step. The
// cache belongs to one list: an object serves one VerletList (the solver's), keyed by its
// build count.
#pragma once

#include "parallel.h"
#include "particles.h"
#include "verlet_list.h"

#include <cmath>
#include <cstddef>
#include <vector>

namespace sph {

struct ArtificialStressFactors {
  std::vector<double> f;

  template <typename Kernel>
  void compute(const Particles& p, const VerletList& list, const Kernel& kernel, double dx, double n,
               bool relative) {
    f.resize(list.entries());
    const double inv_w_dx = 1.0 / kernel.W(dx);
    if (relative && (cached_builds_ != list.builds() || phi0n_.size() != list.entries() || cached_n_ != n)) {
      // phi0^n of the first-stored entries of the real rows (the mirrored ones copy f).
      phi0n_.assign(list.entries(), 0.0);
      for_each_first_stored(p, list, [&](size_t i, uint32_t k, uint32_t j) {
        const double rx = p.x0[i] - p.x0[j], ry = p.y0[i] - p.y0[j];
        phi0n_[k] = std::pow(kernel.W(std::sqrt(rx * rx + ry * ry)) * inv_w_dx, n);
      });
      cached_builds_ = list.builds();
      cached_n_ = n;
    }
    const double *x = p.x.data(), *y = p.y.data();
    for_each_first_stored(p, list, [&](size_t i, uint32_t k, uint32_t j) {
      const double rx = x[i] - x[j], ry = y[i] - y[j];
      const double fn = std::pow(kernel.W(std::sqrt(rx * rx + ry * ry)) * inv_w_dx, n);
      f[k] = !relative ? fn : (p.kind[j] == Kind::ghost ? 0.0 : fn - phi0n_[k]);
    });
    const uint32_t* partner = list.partners();
    for_each_block(list.step_work(), p.size(), [&](size_t first, size_t last) {
      for (size_t i = first; i < last; ++i)
        for (uint32_t k = list.mirror_begin(i), e = list.end(i); k < e; ++k) f[k] = f[partner[k]];
    });
  }

private:
  // fn(i, k, j) for the entries k of the real rows i that are not mirrors (neighbour j).
  template <typename F>
  static void for_each_first_stored(const Particles& p, const VerletList& list, F&& fn) {
    const uint32_t* nb = list.neighbours();
    for_each_block(list.step_work(), p.size(), [&](size_t first, size_t last) {
      for (size_t i = first; i < last; ++i) {
        if (p.kind[i] != Kind::real) continue;
        for (uint32_t k = list.begin(i), e = list.mirror_begin(i); k < e; ++k) fn(i, k, nb[k]);
      }
    });
  }

  std::vector<double> phi0n_;
  size_t cached_builds_ = static_cast<size_t>(-1);
  double cached_n_ = 0.0;
};

}  // namespace sph
