// Particle storage: structure of arrays for real, dummy (fixed-wall) and ghost (free-slip
// mirror) particles.
//
// Owns every per-particle field and the operations that keep them consistent: appending,
// removing the ghosts, and reordering all fields by a permutation (the cell sort). Fields are
// recorded by name so that output and reordering cannot forget one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sph {

enum class Kind : uint8_t { real = 0, dummy = 1, ghost = 2 };

struct Particles {
  // Kinematics (m, m/s, m/s^2).
  std::vector<double> x, y, vx, vy, ax, ay;
  // Reference (initial) position, m: displacements and exact solutions use it.
  std::vector<double> x0, y0;
  // Position at the last rebuild of the Verlet list, m (verlet_list.h).
  std::vector<double> xr, yr;
  // Density (kg/m^3), its rate, mass (kg per m of thickness) and volume m / rho (m^2).
  std::vector<double> rho, drho, mass, vol;
  // Cauchy stress, Pa, tension positive; zz is out of plane.
  std::vector<double> sxx, syy, sxy, szz;
  // Velocity gradient L_ab = d v_a / d x_b, 1/s.
  std::vector<double> lxx, lxy, lyx, lyy;
  // Kernel-gradient correction C (sph.kernel_correction = "bonet_lok"; docs/sph_method.md):
  // grad~_i W_ij = C_i grad_i W_ij. Real and dummy particles from their moment matrix, ghosts
  // mirrored from their source; unset (zero) without the correction.
  std::vector<double> cxx, cxy, cyx, cyy;
  // Accumulated equivalent plastic strain, -.
  std::vector<double> eps_p;
  // Outward wall normal of a dummy particle (zero for others).
  std::vector<double> nx, ny;
  std::vector<uint32_t> id;        // persistent identity, survives reordering
  std::vector<int32_t> source;     // ghost: index of the particle it mirrors; -1 otherwise
  std::vector<int16_t> wall;       // ghost: the free-slip wall it mirrors across; dummy: its wall
  std::vector<Kind> kind;
  std::vector<uint8_t> state;      // plastic state (0 elastic, 1 shear, 2 tension)
  std::vector<uint8_t> cracked;    // 1: plastic for the plastic factor (no stress exchange)
  std::vector<uint8_t> material;   // index into the scene's materials (a ghost: its source's)

  size_t size() const { return x.size(); }
  void resize(size_t n);
  void reserve(size_t n);
  // Appends one particle with the given kind, position, mass and density; other fields zero.
  size_t add(Kind k, double px, double py, double m, double density);
  // Reorders every field so that new[i] = old[order[i]]; ghost sources are remapped.
  void permute(const std::vector<uint32_t>& order);
  // Removes all ghost particles, keeping the order of the others.
  void remove_ghosts();

  // Visits the double fields that carry state from step to step, by name.
  template <typename F>
  void for_each_state_field(F&& f) {
    f("x", x); f("y", y); f("vx", vx); f("vy", vy);
    f("x0", x0); f("y0", y0); f("x_ref", xr); f("y_ref", yr); f("rho", rho); f("mass", mass);
    f("sigma_xx", sxx); f("sigma_yy", syy); f("sigma_xy", sxy); f("sigma_zz", szz);
    f("eps_p", eps_p); f("nx", nx); f("ny", ny);
  }
  // Visits the per-step scratch fields (rates), recomputed before use in every step, so a
  // reordering need not move them.
  template <typename F>
  void for_each_scratch_field(F&& f) {
    f("ax", ax); f("ay", ay); f("drho", drho); f("vol", vol);
    f("L_xx", lxx); f("L_xy", lxy); f("L_yx", lyx); f("L_yy", lyy);
    f("C_xx", cxx); f("C_xy", cxy); f("C_yx", cyx); f("C_yy", cyy);
  }
  template <typename F>
  void for_each_double_field(F&& f) {
    for_each_state_field(f);
    for_each_scratch_field(f);
  }
  // Visits the integer and flag fields, by name (f is called with vectors of several types).
  template <typename F>
  void for_each_integer_field(F&& f) {
    f("id", id); f("source", source); f("wall", wall); f("kind", kind); f("state", state);
    f("cracked", cracked); f("material", material);
  }
};

}  // namespace sph
