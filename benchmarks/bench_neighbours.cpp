// Neighbour search micro-benchmarks, one thread, on a jittered 2D lattice (bench_common.h),
// h = 1.2 dx, search radius 2h (about 18 neighbours per particle).
//
//   CellList/Sort          CellList::sort on particles already sorted by cell (the state of a
//                          time step: cell of each particle, counting sort, reordering every
//                          particle field)
//   CellList/Query         for every particle, count the j != i within 2h among the candidates
//                          of for_each_candidate (3 x 3 cells)
//   CellList/SortQuery     both: what a step pays to find its neighbours once
//   BruteForce/Query       the same count by testing every pair (1e3, 1e4 particles only)
//   Verlet/Build           what the solver pays at a rebuild of its Verlet list
//                          (verlet_list.h): CellList::sort, then the rows within support + skin
//                          (skin = SphSolver::kSkinOverSupport x support)
//   Verlet/Step/N/K        what the solver pays per step, rebuilds amortised: every particle
//                          moves by (skin / 2) / K per step (direction reversed every K steps),
//                          the list is checked (needs_rebuild) and rebuilt when a particle has
//                          moved more than half the skin, i.e. every K steps, and the j within
//                          2h are counted from the rows. K = 10 and 50 (the collapse scenes
//                          rebuild every 40-200 steps; the column almost never)
//   Nanoflann/Build        nanoflann k-d tree construction (leaf size 10)
//   Nanoflann/Query        radiusSearch of every particle (unsorted results, reused vector)
//   Nanoflann/BuildQuery   both
// Times are the thread's CPU time (one thread; robust against other processes sharing the
// cores). Counters: items_per_second = particles per second; ns_per_particle; neighbours = mean count
// per particle (the same for every method: a check that they agree); bytes_per_particle of the
// cell list (Sort only). At the end a table prints the cell list's speed-up over nanoflann.
#include "bench_common.h"

#include "sph_solver.h"
#include "verlet_list.h"

#include <nanoflann.hpp>

#include <cstdio>
#include <random>

namespace {

using bench::kSupport;

struct Cloud {
  const sph::Particles* p;
  size_t kdtree_get_point_count() const { return p->size(); }
  double kdtree_get_pt(size_t i, size_t d) const { return d == 0 ? p->x[i] : p->y[i]; }
  template <class B>
  bool kdtree_get_bbox(B&) const { return false; }
};
using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 2>;

// One particle set per size, built (and sorted by cell) once per process.
struct Set {
  sph::Particles p;
  sph::CellList cells;
};
Set& particle_set(size_t n) {
  static std::map<size_t, std::unique_ptr<Set>> sets;
  auto& s = sets[n];
  if (!s) {
    s.reset(new Set{bench::jittered_lattice(n), bench::lattice_cells(n)});
    s->cells.sort(s->p);
  }
  return *s;
}

void set_counters(benchmark::State& st, size_t n, size_t pairs) {
  st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * n));
  st.counters["ns_per_particle"] = benchmark::Counter(
      static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                          benchmark::Counter::kInvert);
  st.counters["neighbours"] = static_cast<double>(pairs) / static_cast<double>(n);
}

size_t cell_list_count(const sph::Particles& p, const sph::CellList& cells) {
  const double r2max = kSupport * kSupport;
  size_t pairs = 0;
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i) {
    const double xi = p.x[i], yi = p.y[i];
    size_t c = 0;
    cells.for_each_candidate(xi, yi, [&](uint32_t j) {
      const double rx = xi - p.x[j], ry = yi - p.y[j];
      c += (rx * rx + ry * ry < r2max) & (j != i);
    });
    pairs += c;
  }
  return pairs;
}

size_t kdtree_count(const sph::Particles& p, const KdTree& tree) {
  std::vector<std::pair<uint32_t, double>> found;
  nanoflann::SearchParams params(32, 0.0f, false);
  size_t pairs = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const double q[2] = {p.x[i], p.y[i]};
    pairs += tree.radiusSearch(q, kSupport * kSupport, found, params) - 1;  // minus itself
  }
  return pairs;
}

void BM_CellListSort(benchmark::State& st) {
  const size_t n = static_cast<size_t>(st.range(0));
  Set& s = particle_set(n);
  for (auto _ : st) {
    s.cells.sort(s.p);
    benchmark::DoNotOptimize(s.p.x.data());
    benchmark::ClobberMemory();
  }
  set_counters(st, n, cell_list_count(s.p, s.cells));
  st.counters["bytes_per_particle"] =
      static_cast<double>(bench::cell_list_bytes(s.cells, n)) / static_cast<double>(n);
}

void BM_CellListQuery(benchmark::State& st) {
  const size_t n = static_cast<size_t>(st.range(0));
  Set& s = particle_set(n);
  size_t pairs = 0;
  for (auto _ : st) {
    pairs = cell_list_count(s.p, s.cells);
    benchmark::DoNotOptimize(pairs);
  }
  set_counters(st, n, pairs);
}

void BM_CellListSortQuery(benchmark::State& st) {
  const size_t n = static_cast<size_t>(st.range(0));
  Set& s = particle_set(n);
  size_t pairs = 0;
  for (auto _ : st) {
    s.cells.sort(s.p);
    pairs = cell_list_count(s.p, s.cells);
    benchmark::DoNotOptimize(pairs);
  }
  set_counters(st, n, pairs);
}

void BM_BruteForceQuery(benchmark::State& st) {
  const size_t n = static_cast<size_t>(st.range(0));
  const sph::Particles& p = particle_set(n).p;
  const double r2max = kSupport * kSupport;
  size_t pairs = 0;
  for (auto _ : st) {
    pairs = 0;
    for (size_t i = 0; i < n; ++i) {
      const double xi = p.x[i], yi = p.y[i];
      size_t c = 0;
      for (size_t j = 0; j < n; ++j) {
        const double rx = xi - p.x[j], ry = yi - p.y[j];
        c += rx * rx + ry * ry < r2max;
      }
      pairs += c - 1;  // minus itself
    }
    benchmark::DoNotOptimize(pairs);
  }
  set_counters(st, n, pairs);
}

// ---- Verlet lists, as the solver uses them ----
constexpr double kSkin = sph::SphSolver::kSkinOverSupport * kSupport;

// The grid of the sort with the list's bins as cells, as in the solver.
sph::CellList lattice_bins(size_t n) {
  const double L = bench::lattice_extent(n);
  return sph::CellList(-bench::kDx, L + bench::kDx, -bench::kDx, L + bench::kDx,
                       0.5 * (kSupport + kSkin), 2);
}

sph::VerletList lattice_list(size_t n) {
  const double L = bench::lattice_extent(n);
  return sph::VerletList(-bench::kDx, L + bench::kDx, -bench::kDx, L + bench::kDx, kSupport, kSkin);
}

void rebuild(sph::Particles& p, sph::CellList& cells, sph::VerletList& list) {
  cells.sort(p);
  p.xr = p.x;
  p.yr = p.y;
  list.build(p, p.xr, p.yr);
}

size_t verlet_count(const sph::Particles& p, const sph::VerletList& list) {
  const double r2max = kSupport * kSupport;
  size_t pairs = 0;
  const uint32_t* nb = list.neighbours();
  for (size_t i = 0; i < p.size(); ++i) {
    const double xi = p.x[i], yi = p.y[i];
    size_t c = 0;
    for (uint32_t k = list.begin(i); k < list.end(i); ++k) {
      const uint32_t j = nb[k];
      const double rx = xi - p.x[j], ry = yi - p.y[j];
      c += rx * rx + ry * ry < r2max;
    }
    pairs += c;
  }
  return pairs;
}

void BM_VerletBuild(benchmark::State& st) {
  const size_t n = static_cast<size_t>(st.range(0));
  // A copy sorted on the list's bins, so that the shared set keeps its order.
  sph::Particles p = particle_set(n).p;
  sph::CellList bins = lattice_bins(n);
  bins.sort(p);
  sph::VerletList list = lattice_list(n);
  // One build before the timing: the solver rebuilds into the memory of its last list, and a
  // first build, which maps and faults in all of it, cost 1e6 particles 3.7 times a rebuild.
  rebuild(p, bins, list);
  for (auto _ : st) {
    rebuild(p, bins, list);
    benchmark::DoNotOptimize(list.neighbours());
    benchmark::ClobberMemory();
  }
  set_counters(st, n, verlet_count(p, list));
  st.counters["bytes_per_particle"] =
      static_cast<double>(list.bytes()) / static_cast<double>(n);
  st.counters["entries"] = static_cast<double>(list.entries()) / static_cast<double>(n);
}

void BM_VerletStep(benchmark::State& st) {
  const size_t n = static_cast<size_t>(st.range(0));
  const long K = static_cast<long>(st.range(1));
  // A copy, so that the moves leave the shared set alone.
  sph::Particles p = particle_set(n).p;
  sph::CellList cells = lattice_bins(n);
  sph::VerletList list = lattice_list(n);
  // A fixed random direction per particle, held in its velocity field so that the sort at
  // every rebuild carries it along and the move reads it in particle order (looking it up by
  // id gathered from all over memory: at 1e6 particles that cost the step more than the
  // list's own work).
  {
    std::vector<double> ux(n), uy(n);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
    for (size_t i = 0; i < n; ++i) {
      const double a = angle(rng);
      ux[i] = std::cos(a);
      uy[i] = std::sin(a);
    }
    for (size_t i = 0; i < n; ++i) {
      p.vx[i] = ux[p.id[i]];
      p.vy[i] = uy[p.id[i]];
    }
  }
  rebuild(p, cells, list);
  const double delta = 1.01 * 0.5 * kSkin / static_cast<double>(K);
  const size_t builds_before = list.builds();
  long step = 0;
  size_t pairs = 0;
  for (auto _ : st) {
    const double sign = (step++ / K) % 2 == 0 ? 1.0 : -1.0;
    for (size_t i = 0; i < n; ++i) {
      p.x[i] += sign * delta * p.vx[i];
      p.y[i] += sign * delta * p.vy[i];
    }
    if (list.needs_rebuild(p)) rebuild(p, cells, list);
    pairs = verlet_count(p, list);
    benchmark::DoNotOptimize(pairs);
  }
  set_counters(st, n, pairs);
  st.counters["steps_per_rebuild"] =
      static_cast<double>(st.iterations()) / static_cast<double>(list.builds() - builds_before);
}

void BM_NanoflannBuild(benchmark::State& st) {
  const size_t n = static_cast<size_t>(st.range(0));
  const Set& s = particle_set(n);
  Cloud cloud{&s.p};
  for (auto _ : st) {
    KdTree tree(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    benchmark::DoNotOptimize(&tree);
  }
  KdTree tree(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  set_counters(st, n, kdtree_count(s.p, tree));
}

void BM_NanoflannQuery(benchmark::State& st) {
  const size_t n = static_cast<size_t>(st.range(0));
  const Set& s = particle_set(n);
  Cloud cloud{&s.p};
  KdTree tree(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  size_t pairs = 0;
  for (auto _ : st) {
    pairs = kdtree_count(s.p, tree);
    benchmark::DoNotOptimize(pairs);
  }
  set_counters(st, n, pairs);
}

void BM_NanoflannBuildQuery(benchmark::State& st) {
  const size_t n = static_cast<size_t>(st.range(0));
  const Set& s = particle_set(n);
  Cloud cloud{&s.p};
  size_t pairs = 0;
  for (auto _ : st) {
    KdTree tree(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    pairs = kdtree_count(s.p, tree);
    benchmark::DoNotOptimize(pairs);
  }
  set_counters(st, n, pairs);
}

void register_all(bool quick) {
  const std::vector<int64_t> sizes =
      quick ? std::vector<int64_t>{1000, 10000} : std::vector<int64_t>{1000, 10000, 100000, 1000000};
  const int reps = quick ? 2 : 3;
  auto reg = [&](const char* name, void (*fn)(benchmark::State&), bool small_only) {
    for (int64_t n : sizes) {
      if (small_only && n > 10000) continue;
      benchmark::RegisterBenchmark(name, fn)
          ->Arg(n)
          ->Unit(benchmark::kMicrosecond)
          ->Repetitions(reps)
          ->DisplayAggregatesOnly(true);
    }
  };
  reg("CellList/Sort", BM_CellListSort, false);
  reg("CellList/Query", BM_CellListQuery, false);
  reg("CellList/SortQuery", BM_CellListSortQuery, false);
  reg("BruteForce/Query", BM_BruteForceQuery, true);
  reg("Verlet/Build", BM_VerletBuild, false);
  for (int64_t n : sizes)
    for (int64_t k : {10, 50})
      benchmark::RegisterBenchmark("Verlet/Step", BM_VerletStep)
          ->Args({n, k})
          ->Iterations(n >= 1000000 ? 4 * k : std::max<int64_t>(4 * k, 2000000 / n))
          ->Unit(benchmark::kMicrosecond)
          ->Repetitions(reps)
          ->DisplayAggregatesOnly(true);
  reg("Nanoflann/Build", BM_NanoflannBuild, false);
  reg("Nanoflann/Query", BM_NanoflannQuery, false);
  reg("Nanoflann/BuildQuery", BM_NanoflannBuildQuery, false);
}

void print_ratios(const bench::KeepingReporter& rep) {
  std::printf("\nCell list against nanoflann (ns per particle, CPU time, mean of repetitions, one thread)\n");
  std::printf("%10s %12s %12s %8s %14s %14s %8s\n", "particles", "cells query", "kd query",
              "ratio", "cells sort+q", "kd build+q", "ratio");
  for (const auto& [name, r] : rep.results) {
    const std::string prefix = "CellList/Query/";
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string n = name.substr(prefix.size());
    const auto* cq = rep.find("CellList/Query/" + n);
    const auto* kq = rep.find("Nanoflann/Query/" + n);
    const auto* cb = rep.find("CellList/SortQuery/" + n);
    const auto* kb = rep.find("Nanoflann/BuildQuery/" + n);
    if (!cq || !kq || !cb || !kb) continue;
    const double a = cq->counters.at("ns_per_particle"), b = kq->counters.at("ns_per_particle");
    const double c = cb->counters.at("ns_per_particle"), d = kb->counters.at("ns_per_particle");
    const std::string label = n.substr(0, n.find('/'));
    std::printf("%10s %12.1f %12.1f %7.1fx %14.1f %14.1f %7.1fx\n", label.c_str(), a, b, b / a, c,
                d, d / c);
  }
  std::printf("\nVerlet list per step, rebuild every K steps amortised, against nanoflann's query\n"
              "and its build + query (ns per particle, CPU time, one thread)\n");
  std::printf("%10s %4s %12s %12s %8s %14s %8s %12s\n", "particles", "K", "verlet step",
              "kd query", "ratio", "kd build+q", "ratio", "verlet build");
  for (const auto& [name, r] : rep.results) {
    const std::string prefix = "Verlet/Step/";
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const std::string n = rest.substr(0, rest.find('/'));
    const std::string tail = rest.substr(rest.find('/') + 1);
    const std::string k = tail.substr(0, tail.find('/'));
    const auto* kq = rep.find_prefix("Nanoflann/Query/" + n + "/");
    const auto* kb = rep.find_prefix("Nanoflann/BuildQuery/" + n + "/");
    const auto* vb = rep.find_prefix("Verlet/Build/" + n + "/");
    if (!kq || !kb || !vb) continue;
    const double a = r.counters.at("ns_per_particle");
    const double b = kq->counters.at("ns_per_particle"), d = kb->counters.at("ns_per_particle");
    std::printf("%10s %4s %12.1f %12.1f %7.1fx %14.1f %7.1fx %12.1f\n", n.c_str(), k.c_str(), a,
                b, b / a, d, d / a, vb->counters.at("ns_per_particle"));
  }
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = bench::take_flag(argc, argv, "--quick");
  omp_set_num_threads(1);
  register_all(quick);
  bench::KeepingReporter rep;
  const int rc = bench::run_main(argc, argv, rep, quick);
  if (rc == 0) print_ratios(rep);
  return rc;
}
