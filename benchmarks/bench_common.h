// Shared pieces of the slope-sph micro-benchmarks: particle sets, scenes, memory accounting,
// the `--quick` flag and a console reporter that keeps the results for summary tables.
//
// What each binary measures is stated at its top. One-thread benchmarks report the thread's CPU
// time (robust against other processes on the cores); benchmarks that run OpenMP threads
// report wall-clock time (UseRealTime), which the main thread's CPU clock would not cover.
// Counters named ns_per_* are in nanoseconds (the console prints them with a stray "s").
#pragma once

#include "cell_list.h"
#include "particles.h"
#include "scene.h"
#include "column_verification.h"
#include "sph_solver.h"

#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

namespace bench {

// Lattice spacing and smoothing length of the synthetic particle sets: h = 1.2 dx, support 2h.
constexpr double kDx = 1.0;
constexpr double kH = 1.2 * kDx;
constexpr double kSupport = 2.0 * kH;

// About n real particles on a square 2D lattice of spacing kDx, each moved by a uniform jitter
// of +-0.2 dx per coordinate, stored row by row. Velocities and stresses are small random
// values, density 1000, mass rho dx^2.
inline sph::Particles jittered_lattice(size_t n, unsigned seed = 1) {
  const size_t side = static_cast<size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2 * kDx, 0.2 * kDx), u(-1.0, 1.0);
  sph::Particles p;
  p.reserve(n);
  for (size_t k = 0; k < n; ++k) {
    const size_t i = k % side, j = k / side;
    const double x = (static_cast<double>(i) + 0.5) * kDx + jitter(rng);
    const double y = (static_cast<double>(j) + 0.5) * kDx + jitter(rng);
    const size_t q = p.add(sph::Kind::real, x, y, 1000.0 * kDx * kDx, 1000.0);
    p.vx[q] = 1e-3 * u(rng);
    p.vy[q] = 1e-3 * u(rng);
    p.sxx[q] = 1e3 * u(rng);
    p.syy[q] = 1e3 * u(rng);
    p.sxy[q] = 1e2 * u(rng);
  }
  return p;
}

// Side of the lattice of jittered_lattice(n), for a grid that covers it.
inline double lattice_extent(size_t n) {
  return std::ceil(std::sqrt(static_cast<double>(n))) * kDx;
}

// The solver's grid: cells of side h = support / 2, neighbours within two cells.
inline sph::CellList lattice_cells(size_t n) {
  const double L = lattice_extent(n);
  return sph::CellList(-kDx, L + kDx, -kDx, L + kDx, 0.5 * kSupport, 2);
}

// Bytes held by the particle arrays (capacity, not size: what the process really holds).
inline size_t particle_bytes(sph::Particles& p) {
  size_t b = 0;
  p.for_each_double_field([&](const char*, std::vector<double>& v) { b += v.capacity() * 8; });
  b += p.id.capacity() * sizeof(uint32_t) + p.source.capacity() * sizeof(int32_t);
  b += p.wall.capacity() * sizeof(int16_t) + p.kind.capacity() * sizeof(sph::Kind);
  b += p.state.capacity() * sizeof(uint8_t);
  return b;
}

// Bytes held by a CellList over n particles, from its layout (cell_list.h): the cell ranges
// and the counting array (one uint32 per cell each), the cell index and the sort order (one
// uint32 per particle each). Its private arrays are not visible, so this is the layout's sum.
inline size_t cell_list_bytes(const sph::CellList& c, size_t n) {
  return 2 * c.starts().size() * sizeof(uint32_t) + 2 * n * sizeof(uint32_t);
}

// The gravity column scene (verification/scenes/gravity_column.toml) at spacing dx; `yielding`
// switches to Drucker-Prager with c = 1 kPa, phi = 20 deg.
inline slope::Scene column_scene(double dx, bool yielding, bool corrected = false) {
  std::vector<std::string> ov = {"sph.dx = " + std::to_string(dx)};
  if (corrected) ov.push_back("sph.kernel_correction = \"bonet_lok\"");
  if (yielding) {
    ov.push_back("material.model = \"drucker_prager\"");
    ov.push_back("material.cohesion = 1.0e3");
    ov.push_back("material.friction_angle = 20.0");
  }
  return slope::read_scene(std::string(SLOPE_SCENES) + "/gravity_column.toml", ov);
}

// Sets the exact K0 geostatic stress of the gravity column (reference_solutions.h:
// sigma_yy = -rho |g| (y_top - y0), sigma_xx = K0 sigma_yy, sigma_zz = nu (sigma_xx + sigma_yy) in
// plane strain) on the real particles, so that a few steps see a loaded column (with c = 1 kPa,
// phi = 20 deg about 3/4 of it is beyond yield) instead of the stress-free start. Dummies and
// ghosts get theirs in the next step.
inline void set_geostatic_stress(sph::SphSolver& s) { sph::set_exact_column_stress(s.particles(), s.scene()); }

// Removes `flag` from argv; true if it was there.
inline bool take_flag(int& argc, char** argv, const char* flag) {
  bool found = false;
  int out = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], flag) == 0)
      found = true;
    else
      argv[out++] = argv[i];
  }
  argc = out;
  return found;
}

// Removes `flag` N (two arguments) from argv; N, or `otherwise` where absent. Exits with a
// one-line message where N is not a positive integer.
inline int take_count(int& argc, char** argv, const char* flag, int otherwise) {
  int value = otherwise, out = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], flag) != 0) {
      argv[out++] = argv[i];
      continue;
    }
    char* end = nullptr;
    const long v = i + 1 < argc ? std::strtol(argv[i + 1], &end, 10) : 0;
    if (i + 1 >= argc || *end != '\0' || v < 1 || v > 1000) {
      std::fprintf(stderr, "%s: %s needs a count from 1 to 1000\n", argv[0], flag);
      std::exit(2);
    }
    value = static_cast<int>(v);
    ++i;
  }
  argc = out;
  return value;
}

// Console reporter that also keeps the mean real time per iteration and the counters of each
// benchmark (the mean aggregate where there are repetitions, else the single run).
class KeepingReporter : public benchmark::ConsoleReporter {
public:
  // Colour only on a terminal (this reporter replaces the one --benchmark_color would set up).
  KeepingReporter()
      : ConsoleReporter(isatty(fileno(stdout)) ? OO_Defaults : OO_Tabular) {}
  struct Result {
    double real_time_ns = 0;  // per iteration
    double cpu_time_ns = 0;   // per iteration, CPU time of the benchmark's (main) thread
    std::map<std::string, double> counters;
  };
  std::map<std::string, Result> results;

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      const bool mean = r.run_type == Run::RT_Aggregate && r.aggregate_name == "mean";
      if (r.run_type == Run::RT_Aggregate && !mean) continue;
      if (r.error_occurred) continue;
      const std::string name = r.run_name.str();
      if (!mean && results.count(name)) {
        // a repetition: keep the first until the mean arrives
        continue;
      }
      Result res;
      const double to_ns = r.time_unit == benchmark::kNanosecond    ? 1.0
                           : r.time_unit == benchmark::kMicrosecond ? 1e3
                           : r.time_unit == benchmark::kMillisecond ? 1e6
                                                                    : 1e9;
      res.real_time_ns = r.GetAdjustedRealTime() * to_ns;
      res.cpu_time_ns = r.GetAdjustedCPUTime() * to_ns;
      for (const auto& [k, c] : r.counters) res.counters[k] = c.value;
      results[name] = res;
    }
    ConsoleReporter::ReportRuns(runs);
  }

  const Result* find(const std::string& name) const {
    auto it = results.find(name);
    return it == results.end() ? nullptr : &it->second;
  }
  // The first result whose name starts with `prefix` (names carry /repeats:N and the like).
  const Result* find_prefix(const std::string& prefix) const {
    for (const auto& [name, r] : results)
      if (name.rfind(prefix, 0) == 0) return &r;
    return nullptr;
  }
};

// Runs the registered benchmarks with `reporter` as the display; the JSON file reporter comes
// from --benchmark_out as usual.
// `quick` shortens the minimum time per benchmark to 0.05 s unless --benchmark_min_time is given.
// interleave: the repetitions of all benchmarks in a random order (Google Benchmark's
// --benchmark_enable_random_interleaving) unless the command line says otherwise, so that a
// machine whose speed drifts over minutes weighs on the rows compared alike.
inline int run_main(int argc, char** argv, KeepingReporter& reporter, bool quick,
                    bool interleave = false) {
  std::vector<char*> args(argv, argv + argc);
  static char min_time[] = "--benchmark_min_time=0.05";
  static char interleaving[] = "--benchmark_enable_random_interleaving=true";
  bool has_min_time = false, has_interleaving = false;
  for (char* a : args) {
    has_min_time |= std::strncmp(a, "--benchmark_min_time", 20) == 0;
    has_interleaving |= std::strncmp(a, "--benchmark_enable_random_interleaving", 38) == 0;
  }
  if (quick && !has_min_time) args.insert(args.begin() + 1, min_time);
  if (interleave && !has_interleaving) args.insert(args.begin() + 1, interleaving);
  argc = static_cast<int>(args.size());
  args.push_back(nullptr);
  argv = args.data();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}

}  // namespace bench
