// One whole SphSolver::step() of the gravity column (verification/scenes/gravity_column.toml):
// neighbour update (ghost mirroring + cell sort), kinematics, stress update, boundaries,
// momentum, integration.
//
//   Step/elastic/N/threads     the elastic column
//   Step/yielding/N/threads    the same with Drucker-Prager, c = 1 kPa, phi = 20 deg
//   Step/corrected/N/threads   the yielding column with the Bonet-Lok kernel-gradient correction
//                              (sph.kernel_correction = "bonet_lok")
//   Step/small_strain/N/threads  the corrected column stepped in small strain (the strength-
//                              reduction runs' kinematics, SphSolver::set_small_strain: the list
//                              and kernel gradients of the first step kept)
//   ThreeCracks/{skip,all}/threads  one step of the three-crack slope at the paper's dx = 0.04
//                              (verification/scenes/slope_three_cracks.toml: 4345 real, 2250
//                              dummy particles) from its stress-free start, settling under
//                              gravity; skip: the solver as it runs (dummies out of the
//                              material's reach get no stress interpolation), all: every dummy
//                              interpolated (SphSolver::set_interpolate_all_dummies), the
//                              measure of what the skip saves
//   RodColumn/threads          one step of the a = 1 aluminium-rod column of the validation
//                              (verification/validation/scenes/rod_column_a1.toml, dx 0.002:
//                              2500 real particles, a fixed floor and a free-slip back wall)
//                              in full flow: stepped 3000 steps (0.1 s) from its release first,
//                              then timed on as it collapses (neighbour-list rebuilds included)
// N is the target number of real particles (sph.dx = sqrt(4 m x 2 m / N)). Setup is outside the
// timed loop. Every row (variant, N, thread count) builds its own solver from the same start,
// the K0 geostatic stress (bench_common.h; in the yielding variant about 3/4 of the particles
// are then beyond yield), so the 1- and 2-thread rows time the same steps of the same state
// (the results do not depend on the thread count); its repetitions step on from where the last
// one ended. The repetitions of all rows run interleaved in a random order
// (--benchmark_enable_random_interleaving, on unless the command line sets it): this machine's
// speed drifts by tens of percent over minutes, and rows timed minutes apart would carry it
// into their ratio. Wall time; 1 or 2 OpenMP threads; a fixed number of steps per repetition. Untimed
// steps come first (settle_steps): the solver's thread governor (thread_governor.h) spends its
// first 2 x 3 steps measuring both teams (the first of them on one thread) and probes again
// after 50 steps, and the first steps on a team move the particle data into the cores' caches;
// a run of thousands of steps pays that once, the 6 timed steps of a 1e5 repetition would be
// half of it. Up to 1e5 particles the settling runs past the governor's first re-probe, so
// that one unlucky first measurement (seen once in four runs at 1e5: 1.01x where the others
// gave 1.77-1.94x) does not decide the repetitions. (Before, the rows of one column shared a
// solver, so the 2-thread row stepped a later, differently yielded state than the 1-thread
// row.)
// Options: --quick (the sizes 1e3 and 1e4, 2 repetitions), --repetitions N (N repetitions of
// every Step row instead of its own number).
// Counters:
//   ns_per_particle      wall ns per real particle per step (SPHinXsys' unit: per soil particle)
//   ns_per_any_particle  the same per particle of any kind (real, dummy, ghost)
//   items_per_second     real particles times steps per second
//   real, all            particle counts; plastic = fraction of real particles not elastic
//   bytes_per_particle   heap bytes the solver holds after setup and one step, per particle of
//                        any kind (operator new/delete are counted in this binary)
//   peak_bytes_per_particle  the heap's peak during one step, per particle
//   soa_bytes_per_particle   the Particles arrays alone (capacity), per particle
//   rebuilds             neighbour-list rebuilds in the timed steps of a repetition
//   full_team            fraction of the timed steps that the thread governor ran on the full
//                        team (0 on one thread)
// At the end a table prints ns per particle-step against size and the 2-thread speed-up.
#include "bench_common.h"
#include "omp_environment.h"

#include <atomic>
#include <cstdlib>
#include <malloc.h>
#include <new>
#include <tuple>

// ---- heap accounting: live and peak bytes of everything allocated through operator new ----
namespace {
std::atomic<size_t> g_live{0}, g_peak{0};
void note_alloc(void* p) {
  const size_t now = g_live.fetch_add(malloc_usable_size(p)) + malloc_usable_size(p);
  size_t peak = g_peak.load();
  while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {
  }
}
}  // namespace

void* operator new(size_t n) {
  void* p = std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  note_alloc(p);
  return p;
}
void* operator new[](size_t n) { return operator new(n); }
void operator delete(void* p) noexcept {
  if (!p) return;
  g_live.fetch_sub(malloc_usable_size(p));
  std::free(p);
}
void operator delete[](void* p) noexcept { operator delete(p); }
void operator delete(void* p, size_t) noexcept { operator delete(p); }
void operator delete[](void* p, size_t) noexcept { operator delete(p); }

namespace {

int settle_steps(size_t n_target) { return n_target <= 100000 ? 60 : 10; }

struct Column {
  std::unique_ptr<sph::SphSolver> solver;
  double bytes_per_particle = 0, peak_bytes_per_particle = 0, soa_bytes_per_particle = 0;
};

double dx_for(size_t n_real) { return std::sqrt(8.0 / static_cast<double>(n_real)); }

// The solver of one row, built and settled at its first repetition and kept: the
// repetitions run interleaved in a random order (main), each stepping on from where the row's
// last one ended.
Column& column(bool yielding, bool corrected, bool small_strain, size_t n_target, int threads) {
  static std::map<std::tuple<bool, bool, bool, size_t, int>, std::unique_ptr<Column>> cache;
  auto& c = cache[{yielding, corrected, small_strain, n_target, threads}];
  if (c) return *c;
  c.reset(new Column);
  const slope::Scene scene = bench::column_scene(dx_for(n_target), yielding, corrected);
  const size_t before = g_live.load();
  c->solver.reset(new sph::SphSolver(scene));
  c->solver->setup();
  bench::set_geostatic_stress(*c->solver);
  c->solver->set_small_strain(small_strain);
  c->solver->step();
  const size_t held = g_live.load() - before;
  g_peak.store(g_live.load());
  const size_t base = g_live.load();
  c->solver->step();
  const double n_all = static_cast<double>(c->solver->particles().size());
  c->bytes_per_particle = static_cast<double>(held) / n_all;
  c->peak_bytes_per_particle = static_cast<double>(held + (g_peak.load() - base)) / n_all;
  c->soa_bytes_per_particle =
      static_cast<double>(bench::particle_bytes(c->solver->particles())) / n_all;
  for (int k = 0; k < settle_steps(n_target); ++k) c->solver->step();
  return *c;
}

void BM_Step(benchmark::State& st, bool yielding, bool corrected, bool small_strain) {
  const size_t n_target = static_cast<size_t>(st.range(0));
  const int threads = static_cast<int>(st.range(1));
  omp_set_num_threads(threads);
  Column* column_of_row = nullptr;
  try {
    column_of_row = &column(yielding, corrected, small_strain, n_target, threads);
    sph::SphSolver& s = *column_of_row->solver;
    const long full_before = s.governor().steps_on_full(), one_before = s.governor().steps_on_one();
    const size_t builds_before = s.neighbour_list().builds();
    for (auto _ : st) benchmark::DoNotOptimize(s.step());
    st.counters["rebuilds"] = static_cast<double>(s.neighbour_list().builds() - builds_before);
    const double full = static_cast<double>(s.governor().steps_on_full() - full_before);
    const double one = static_cast<double>(s.governor().steps_on_one() - one_before);
    st.counters["full_team"] = full + one > 0 ? full / (full + one) : 0.0;
  } catch (const std::exception& e) {
    st.SkipWithError(e.what());
    return;
  }
  const Column& c = *column_of_row;
  const sph::SphSolver& s = *c.solver;
  const double n_real = static_cast<double>(s.real_count());
  const double n_all = static_cast<double>(s.particles().size());
  const auto inv_rate = benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert;
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations()) * static_cast<int64_t>(n_real));
  st.counters["ns_per_particle"] = benchmark::Counter(n_real * 1e-9, inv_rate);
  st.counters["ns_per_any_particle"] = benchmark::Counter(n_all * 1e-9, inv_rate);
  st.counters["real"] = n_real;
  st.counters["all"] = n_all;
  size_t plastic = 0;
  const sph::Particles& p = s.particles();
  for (size_t i = 0; i < p.size(); ++i) plastic += p.kind[i] == sph::Kind::real && p.state[i] != 0;
  st.counters["plastic"] = static_cast<double>(plastic) / n_real;
  st.counters["bytes_per_particle"] = c.bytes_per_particle;
  st.counters["peak_bytes_per_particle"] = c.peak_bytes_per_particle;
  st.counters["soa_bytes_per_particle"] = c.soa_bytes_per_particle;
}

// Times the repetition's steps of a scene's solver, stepped on from where the last repetition
// ended: ns per real particle per step, the real count and the neighbour-list rebuilds.
void time_steps(benchmark::State& st, sph::SphSolver& s) {
  const size_t builds = s.neighbour_list().builds();
  for (auto _ : st) benchmark::DoNotOptimize(s.step());
  const double n_real = static_cast<double>(s.real_count());
  const auto inv_rate = benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert;
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations()) * static_cast<int64_t>(n_real));
  st.counters["ns_per_particle"] = benchmark::Counter(n_real * 1e-9, inv_rate);
  st.counters["real"] = n_real;
  st.counters["rebuilds"] = static_cast<double>(s.neighbour_list().builds() - builds);
}

// The solver of one row (key), read from `scene` and stepped `settle` steps on first use: one
// solver per row, as in BM_Step, so the 1- and 2-thread rows step the same states.
template <typename Key, typename Prepare>
sph::SphSolver& row_solver(std::map<Key, std::unique_ptr<sph::SphSolver>>& solvers, const Key& key,
                           const std::string& scene, int settle, Prepare prepare) {
  auto& s = solvers[key];
  if (!s) {
    s.reset(new sph::SphSolver(slope::read_scene(scene, {})));
    prepare(*s);
    s->setup();
    for (int i = 0; i < settle; ++i) s->step();
  }
  return *s;
}

void BM_ThreeCracks(benchmark::State& st, bool all_dummies) {
  const int threads = static_cast<int>(st.range(0));
  omp_set_num_threads(threads);
  static std::map<std::pair<bool, int>, std::unique_ptr<sph::SphSolver>> solvers;
  sph::SphSolver& s = row_solver(solvers, std::pair{all_dummies, threads},
                                 std::string(SLOPE_SCENES) + "/slope_three_cracks.toml", 20,
                                 [&](sph::SphSolver& x) { x.set_interpolate_all_dummies(all_dummies); });
  time_steps(st, s);
  st.counters["dummies_interpolated"] = static_cast<double>(s.neighbour_list().reachable_dummies());
  st.counters["dummies_skipped"] = static_cast<double>(s.neighbour_list().unreachable_dummies());
}

void BM_RodColumn(benchmark::State& st) {
  const int threads = static_cast<int>(st.range(0));
  omp_set_num_threads(threads);
  static std::map<int, std::unique_ptr<sph::SphSolver>> solvers;
  time_steps(st, row_solver(solvers, threads, std::string(SLOPE_VALIDATION_SCENES) + "/rod_column_a1.toml", 3000,
                            [](sph::SphSolver&) {}));
}

// repetitions > 0: that many repetitions of every Step row instead of the sizes' own.
void register_all(bool quick, int repetitions) {
  // (target real particles, steps per repetition, repetitions): about 0.2-2 s per repetition.
  struct Size {
    int64_t n, steps;
    int reps;
  };
  const std::vector<Size> sizes =
      quick ? std::vector<Size>{{1000, 50, 2}, {10000, 10, 2}}
            : std::vector<Size>{{1000, 200, 3}, {10000, 40, 3}, {100000, 6, 3}, {1000000, 2, 2}};
  struct Variant {
    const char* name;
    bool yielding, corrected, small_strain;
  };
  for (const Variant& v : {Variant{"Step/elastic", false, false, false}, Variant{"Step/yielding", true, false, false},
                           Variant{"Step/corrected", true, true, false},
                           Variant{"Step/small_strain", true, true, true}})
    for (const Size& sz : sizes)
      for (int64_t t : {1, 2})
        benchmark::RegisterBenchmark(v.name, BM_Step, v.yielding, v.corrected, v.small_strain)
            ->Args({sz.n, t})
            ->ArgNames({"", "threads"})
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond)
            ->Iterations(sz.steps)
            ->Repetitions(repetitions > 0 ? repetitions : sz.reps)
            ->DisplayAggregatesOnly(true);
  for (const auto& [name, all] : {std::pair{"ThreeCracks/skip", false}, std::pair{"ThreeCracks/all", true}})
    for (int64_t t : {1, 2})
      benchmark::RegisterBenchmark(name, BM_ThreeCracks, all)
          ->Arg(t)
          ->ArgNames({"threads"})
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond)
          ->Iterations(quick ? 20 : 100)
          ->Repetitions(quick ? 2 : 3)
          ->DisplayAggregatesOnly(true);
  for (int64_t t : {1, 2})
    benchmark::RegisterBenchmark("RodColumn", BM_RodColumn)
        ->Arg(t)
        ->ArgNames({"threads"})
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond)
        ->Iterations(quick ? 100 : 500)
        ->Repetitions(quick ? 2 : 3)
        ->DisplayAggregatesOnly(true);
}

void print_table(const bench::KeepingReporter& rep) {
  std::printf("\nWhole step, ns per real particle per step (mean of repetitions): wall time on\n"
              "1 and 2 threads, their ratio, and the CPU time of the 1-thread run (what one core\n"
              "spent, less sensitive to other processes); heap bytes per particle of any kind\n");
  std::printf("%-10s %9s %9s %10s %10s %10s %8s %8s %9s\n", "variant", "target", "real",
              "1 thr CPU", "1 thread", "2 threads", "speedup", "B/part", "peak B/p");
  for (const auto& [name, r] : rep.results) {
    if (name.rfind("Step/", 0) != 0 || name.find("threads:1") == std::string::npos) continue;
    std::string two = name;
    two.replace(two.find("threads:1"), 9, "threads:2");
    const auto* r2 = rep.find(two);
    const std::string rest = name.substr(5);  // variant/N/threads:1/...
    const std::string variant = rest.substr(0, rest.find('/'));
    const std::string tail = rest.substr(rest.find('/') + 1);
    const std::string n = tail.substr(0, tail.find('/'));
    const double a = r.counters.at("ns_per_particle");
    const double b = r2 ? r2->counters.at("ns_per_particle") : NAN;
    const double cpu = r.cpu_time_ns / r.counters.at("real");
    std::printf("%-10s %9s %9.0f %10.0f %10.0f %10.0f %7.2fx %8.0f %9.0f\n", variant.c_str(),
                n.c_str(), r.counters.at("real"), cpu, a, b, a / b,
                r.counters.at("bytes_per_particle"), r.counters.at("peak_bytes_per_particle"));
  }
  std::printf("\nThree-crack slope (dx = 0.04), ns per real particle per step, wall time\n");
  std::printf("%-22s %10s %10s %8s %10s\n", "dummies", "1 thread", "2 threads", "speedup",
              "1-thr CPU");
  for (const char* v : {"skip", "all"}) {
    const auto* one = rep.find_prefix(std::string("ThreeCracks/") + v + "/threads:1/");
    const auto* two = rep.find_prefix(std::string("ThreeCracks/") + v + "/threads:2/");
    if (!one || !two) continue;
    const double a = one->counters.at("ns_per_particle"), b = two->counters.at("ns_per_particle");
    std::printf("%-22s %10.0f %10.0f %7.2fx %10.0f\n",
                (std::string(v) + " (" + std::to_string(static_cast<int>(one->counters.at("dummies_interpolated"))) +
                 " interp.)").c_str(), a, b, a / b, one->cpu_time_ns / one->counters.at("real"));
  }
  const auto* one = rep.find_prefix("RodColumn/threads:1/");
  const auto* two = rep.find_prefix("RodColumn/threads:2/");
  if (one && two) {
    const double a = one->counters.at("ns_per_particle"), b = two->counters.at("ns_per_particle");
    std::printf("\nRod column a = 1 in flow (dx 0.002, %.0f real), ns per real particle per step, wall time\n",
                one->counters.at("real"));
    std::printf("%-22s %10.0f %10.0f %7.2fx %10.0f\n", "rod column", a, b, a / b,
                one->cpu_time_ns / one->counters.at("real"));
  }
}

}  // namespace

int main(int argc, char** argv) {
  sph::limit_omp_spin(argv);  // as slope-sph does (omp_environment.h)
  const bool quick = bench::take_flag(argc, argv, "--quick");
  // --repetitions N: N repetitions of every Step row (benchmarks/thread_contention.sh: its
  // ratios are taken from medians of many short repetitions, the machine's speed drifting).
  const int repetitions = bench::take_count(argc, argv, "--repetitions", 0);
  register_all(quick, repetitions);
  bench::KeepingReporter rep;
  const int rc = bench::run_main(argc, argv, rep, quick, /*interleave=*/true);
  if (rc == 0) print_table(rep);
  return rc;
}
