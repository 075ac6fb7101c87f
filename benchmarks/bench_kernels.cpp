// Per-particle kernels of the SPH step, measured in isolation.
//
//   DruckerPrager/<state>/N    DruckerPrager::update (drucker_prager.h) over N trial stresses
//                              that all fall in one branch (elastic, shear or tension), reading
//                              the trial from and writing stress, plastic strain and state back
//                              to SoA arrays as the solver's stress pass does; one thread, CPU
//                              time. Material: the gravity column's E, nu with c = 1 kPa,
//                              phi = 20 deg.
//   Gradients/N/threads        PairGradients::compute<CubicSpline> (pair_gradients.h): the
//                              step's kernel gradient of every Verlet-list entry, on a jittered
//                              lattice sorted by cell, h = 1.2 dx, the solver's skin; wall
//                              time, 1 or 2 OpenMP threads. The list is built once, outside.
//   Kinematics/N/threads       compute_kinematics (velocity gradient and density rate,
//                              interactions.h) over the list and its gradients.
//   Acceleration/N/threads     compute_acceleration<CubicSpline> (momentum pass, artificial
//                              viscosity on, artificial stress off) on the same set.
//   AccelerationArtStress/N/threads
//                              the same pass with the relative artificial stress (epsilon 0.3,
//                              slope-sph fos --artificial-stress) and its step's factors
//                              (ArtificialStressFactors::compute, artificial_stress_factors.h),
//                              phi0^n cached from the first iteration on, as between two
//                              builds of a run's list.
//   AccelerationArtStressCold/N/threads
//                              the same with phi0^n computed afresh every time (a fresh
//                              factor object): what the cache saves.
// A step runs Gradients once, then both passes.
// Counters: items_per_second = particles per second, ns_per_particle.
#include "bench_common.h"

#include "drucker_prager.h"
#include "elasticity.h"
#include "interactions.h"
#include "kernel.h"
#include "sph_solver.h"
#include "strength.h"
#include "verlet_list.h"

namespace {

void set_counters(benchmark::State& st, size_t n) {
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * n));
  st.counters["ns_per_particle"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                          benchmark::Counter::kInvert);
}

// ---- Drucker-Prager ----

struct StressArrays {
  std::vector<double> xx, yy, xy, zz, eps_p;
  std::vector<uint8_t> state;
};

sph::DruckerPrager column_material() {
  slope::Material m;
  m.model = slope::MaterialModel::drucker_prager;
  m.density = 1850.0;
  m.youngs_modulus = 1.8e6;
  m.poisson_ratio = 0.3;
  m.cohesion = 1.0e3;
  m.friction_angle = 20.0;
  return sph::DruckerPrager(slope::drucker_prager_constants(m, 1.0),
                            sph::ElasticModuli::from(m.youngs_modulus, m.poisson_ratio,
                                                     slope::PlaneMode::strain));
}

// Trial stresses around a base state, +-5 % per component; which branch they take is checked.
StressArrays trial_stresses(size_t n, sph::PlasticState want) {
  sph::Stress base;
  switch (want) {
    case sph::PlasticState::elastic: base = {-10e3, -12e3, 0.5e3, -11e3}; break;  // near hydrostatic
    case sph::PlasticState::shear: base = {-5e3, -30e3, 5e3, -10e3}; break;      // large deviator
    case sph::PlasticState::tension: base = {20e3, 18e3, 1e3, 19e3}; break;      // beyond the apex
  }
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.95, 1.05);
  StressArrays a;
  a.xx.resize(n);
  a.yy.resize(n);
  a.xy.resize(n);
  a.zz.resize(n);
  a.eps_p.assign(n, 0.0);
  a.state.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    a.xx[i] = base.xx * u(rng);
    a.yy[i] = base.yy * u(rng);
    a.xy[i] = base.xy * u(rng);
    a.zz[i] = base.zz * u(rng);
  }
  return a;
}

void BM_DruckerPrager(benchmark::State& st, sph::PlasticState want) {
  const size_t n = static_cast<size_t>(st.range(0));
  const sph::DruckerPrager dp = column_material();
  const StressArrays trial = trial_stresses(n, want);
  for (size_t i = 0; i < n; ++i)
    if (dp.update({trial.xx[i], trial.yy[i], trial.xy[i], trial.zz[i]}).state != want) {
      st.SkipWithError("a trial stress is not in the intended branch");
      return;
    }
  StressArrays out = trial;
  for (auto _ : st) {
    for (size_t i = 0; i < n; ++i) {
      // Each iteration returns the same trial stresses (a return of a returned stress would be
      // elastic): read from `trial`, write to `out`.
      const sph::DruckerPragerResult r = dp.update({trial.xx[i], trial.yy[i], trial.xy[i], trial.zz[i]});
      out.xx[i] = r.stress.xx;
      out.yy[i] = r.stress.yy;
      out.xy[i] = r.stress.xy;
      out.zz[i] = r.stress.zz;
      out.eps_p[i] += r.d_eq_plastic_strain;
      out.state[i] = static_cast<uint8_t>(r.state);
    }
    benchmark::DoNotOptimize(out.xx.data());
    benchmark::ClobberMemory();
  }
  set_counters(st, n);
}

// ---- neighbour passes ----

struct PassSet {
  sph::Particles p;
  sph::CellList cells;
  sph::InteractionParams prm;
  sph::StressOverRho2 a;
  std::unique_ptr<sph::VerletList> list;
  sph::PairGradients g;
};

PassSet& pass_set(size_t n) {
  static std::map<size_t, std::unique_ptr<PassSet>> sets;
  auto& s = sets[n];
  if (!s) {
    s.reset(new PassSet{bench::jittered_lattice(n), bench::lattice_cells(n), {}, {}, {}, {}});
    s->cells.sort(s->p);
    const double L = bench::lattice_extent(n);
    s->list.reset(new sph::VerletList(-bench::kDx, L + bench::kDx, -bench::kDx, L + bench::kDx,
                                      bench::kSupport,
                                      sph::SphSolver::kSkinOverSupport * bench::kSupport));
    s->list->build(s->p, s->p.x, s->p.y);
    s->g.compute(s->p, *s->list, sph::CubicSpline(bench::kH), false);
    s->prm.h = bench::kH;
    s->prm.dx = bench::kDx;
    s->prm.sound_speed = 36.0;
    s->prm.alpha = 0.1;
    s->prm.gy = -9.81;
    s->a.compute(s->p, 0.0);
  }
  return *s;
}

void BM_Gradients(benchmark::State& st) {
  const size_t n = static_cast<size_t>(st.range(0));
  omp_set_num_threads(static_cast<int>(st.range(1)));
  PassSet& s = pass_set(n);
  const sph::CubicSpline kernel(bench::kH);
  for (auto _ : st) {
    s.g.compute(s.p, *s.list, kernel, false);
    benchmark::DoNotOptimize(s.g.gx.data());
    benchmark::ClobberMemory();
  }
  set_counters(st, n);
}

void BM_Kinematics(benchmark::State& st) {
  const size_t n = static_cast<size_t>(st.range(0));
  omp_set_num_threads(static_cast<int>(st.range(1)));
  PassSet& s = pass_set(n);
  for (auto _ : st) {
    sph::compute_kinematics(s.p, *s.list, s.g, s.prm);
    benchmark::DoNotOptimize(s.p.lxx.data());
    benchmark::ClobberMemory();
  }
  set_counters(st, n);
}

void BM_Acceleration(benchmark::State& st) {
  const size_t n = static_cast<size_t>(st.range(0));
  omp_set_num_threads(static_cast<int>(st.range(1)));
  PassSet& s = pass_set(n);
  const sph::CubicSpline kernel(bench::kH);
  for (auto _ : st) {
    sph::compute_acceleration(s.p, *s.list, s.g, kernel, s.prm, s.a);
    benchmark::DoNotOptimize(s.p.ax.data());
    benchmark::ClobberMemory();
  }
  set_counters(st, n);
}

// The pass with the relative artificial stress; `cold`: the factors' cache rebuilt every time.
void acceleration_art_stress(benchmark::State& st, bool cold) {
  const size_t n = static_cast<size_t>(st.range(0));
  omp_set_num_threads(static_cast<int>(st.range(1)));
  PassSet& s = pass_set(n);
  const sph::CubicSpline kernel(bench::kH);
  sph::InteractionParams prm = s.prm;
  prm.art_stress_eps = 0.3;
  prm.art_stress_relative = true;
  sph::StressOverRho2 a;
  a.compute(s.p, prm.art_stress_eps);
  sph::ArtificialStressFactors warm;
  for (auto _ : st) {
    sph::ArtificialStressFactors fresh;
    sph::ArtificialStressFactors& art = cold ? fresh : warm;
    art.compute(s.p, *s.list, kernel, prm.dx, prm.art_stress_n, true);
    sph::compute_acceleration(s.p, *s.list, s.g, art, prm, a);
    benchmark::DoNotOptimize(s.p.ax.data());
    benchmark::ClobberMemory();
  }
  set_counters(st, n);
}
void BM_AccelerationArtStress(benchmark::State& st) { acceleration_art_stress(st, false); }
void BM_AccelerationArtStressCold(benchmark::State& st) { acceleration_art_stress(st, true); }

void register_all(bool quick) {
  const int reps = quick ? 2 : 3;
  const std::vector<int64_t> dp_sizes = quick ? std::vector<int64_t>{10000}
                                              : std::vector<int64_t>{10000, 1000000};
  const std::pair<const char*, sph::PlasticState> states[] = {
      {"DruckerPrager/elastic", sph::PlasticState::elastic},
      {"DruckerPrager/shear", sph::PlasticState::shear},
      {"DruckerPrager/tension", sph::PlasticState::tension}};
  for (const auto& [name, state] : states)
    for (int64_t n : dp_sizes)
      benchmark::RegisterBenchmark(name, BM_DruckerPrager, state)
          ->Arg(n)
          ->Unit(benchmark::kMicrosecond)
          ->Repetitions(reps)
          ->DisplayAggregatesOnly(true);
  const std::vector<int64_t> sizes =
      quick ? std::vector<int64_t>{1000, 10000} : std::vector<int64_t>{1000, 10000, 100000, 1000000};
  for (auto [name, fn] : {std::pair{"Gradients", BM_Gradients}, std::pair{"Kinematics", BM_Kinematics},
                          std::pair{"Acceleration", BM_Acceleration},
                          std::pair{"AccelerationArtStress", BM_AccelerationArtStress},
                          std::pair{"AccelerationArtStressCold", BM_AccelerationArtStressCold}})
    for (int64_t n : sizes)
      for (int64_t t : {1, 2})
        benchmark::RegisterBenchmark(name, fn)
            ->Args({n, t})
            ->ArgNames({"", "threads"})
            ->UseRealTime()
            ->Unit(benchmark::kMicrosecond)
            ->Repetitions(reps)
            ->DisplayAggregatesOnly(true);
}

void print_table(const bench::KeepingReporter& rep) {
  std::printf("\nNeighbour passes, wall ns per particle (mean of repetitions)\n");
  std::printf("%-25s %9s %10s %10s %8s\n", "pass", "particles", "1 thread", "2 threads", "speedup");
  for (const auto& [name, r] : rep.results) {
    const size_t at = name.find("/threads:1");
    if (at == std::string::npos) continue;
    std::string two = name;
    two.replace(at, 10, "/threads:2");
    const auto* r2 = rep.find(two);
    const std::string pass = name.substr(0, name.find('/'));
    const std::string n = name.substr(pass.size() + 1, at - pass.size() - 1);
    const double a = r.counters.at("ns_per_particle");
    const double b = r2 ? r2->counters.at("ns_per_particle") : NAN;
    std::printf("%-25s %9s %10.0f %10.0f %7.2fx\n", pass.c_str(), n.c_str(), a, b, a / b);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = bench::take_flag(argc, argv, "--quick");
  register_all(quick);
  bench::KeepingReporter rep;
  const int rc = bench::run_main(argc, argv, rep, quick);
  if (rc == 0) print_table(rep);
  return rc;
}
