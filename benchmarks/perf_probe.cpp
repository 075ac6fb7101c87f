// A fixed, small SPH run whose instruction count is the regression check of the ctest label
// `perf` (perf_check.py runs it under valgrind --tool=callgrind and compares the count with
// benchmarks/perf_baseline.json).
//
// What is counted: the function perf_probe_region() only (callgrind --toggle-collect), which
// builds the solver of the gravity column (verification/scenes/gravity_column.toml) at
// sph.dx = 0.1, sets it up and runs 50 steps, on one OpenMP thread. Reading the scene file is
// outside it. The run is deterministic, so the count changes only when the code (or the
// compiler) does.
//
//   perf_probe [SCENES_DIR]
// Environment: SLOPE_PERF_PROBE_EXTRA_STEPS=k runs k more steps (2 % more work each), a
// deliberate slowdown to show that the check fails (docs/performance.md); unset in normal use.
#include "scene.h"
#include "sph_solver.h"

#include <omp.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace {
constexpr int kSteps = 50;
}

extern "C" __attribute__((noinline)) double perf_probe_region(const slope::Scene* scene,
                                                              int steps, size_t* real,
                                                              size_t* all) {
  sph::SphSolver solver(*scene);
  solver.setup();
  for (int i = 0; i < steps; ++i) solver.step();
  // A result that depends on every step, so that nothing can be left out.
  double sum = 0.0;
  const sph::Particles& p = solver.particles();
  for (size_t i = 0; i < p.size(); ++i) sum += p.syy[i] + p.y[i];
  *real = solver.real_count();
  *all = p.size();
  return sum + static_cast<double>(p.size());
}

int main(int argc, char** argv) {
  try {
    const std::string scenes = argc > 1 ? argv[1] : SLOPE_SCENES;
    omp_set_num_threads(1);
    const slope::Scene scene = slope::read_scene(scenes + "/gravity_column.toml", {"sph.dx = 0.1"});
    int steps = kSteps;
    if (const char* extra = std::getenv("SLOPE_PERF_PROBE_EXTRA_STEPS")) steps += std::atoi(extra);
    size_t real = 0, all = 0;
    const double result = perf_probe_region(&scene, steps, &real, &all);
    std::printf("perf_probe: gravity column, dx = 0.1, %zu real of %zu particles, %d steps, "
                "checksum %.9g\n", real, all, steps, result);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "perf_probe: %s\n", e.what());
    return 1;
  }
}
