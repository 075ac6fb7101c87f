// When and how the particle loops run in parallel.
//
// Every particle loop is an OpenMP loop whose iterations write only their own particle (a
// gather), so results do not depend on the number of threads nor on how the particles are
// split between them. Below kMinParallelParticles the fork/join and barrier cost of a parallel
// region exceeds the work and the loops run on one thread. The team size of the loops is
// team_size(): OpenMP's default unless a solver's ThreadGovernor (thread_governor.h) has set
// it for its step.
//
// The split: a WorkPartition cuts the particle range [0, n) into one contiguous block per
// thread, of equal work by a weight per particle (the Verlet list sets them at every build:
// verlet_list.h). Thread t of a team of T takes the block
//   [ lower_bound(P, S_t W), lower_bound(P, S_{t+1} W) ),  P_i = w_0 + ... + w_{i-1},
// W = P_n, S_t = t / T corrected step by step by the threads' measured speed (rebalance), so
// that the blocks take equal time where the weights do not predict the cost exactly. Each loop
// of for_each_block has shares of its own, measured on that loop alone: every loop ends at a
// barrier, so shares that equalise only the step's total left each loop unequal (on the
// yielding column at 1e5 particles the return mapping of the plastic zone made thread 0 the
// slower one in the stress update and the threads swapped roles in the pair passes: 5.6 % of
// the loops' time spent waiting, 0.6 % with shares per loop). The loops outside
// for_each_block (the time integration, the Verlet list's check) take the shares of all the
// measured loops together. The split points of the loops differ only by what evens out each
// loop's times, so the loops of a step still find most of the particles they read in the
// cache of the core that wrote them in the loop before (the particles are sorted by cell, so a
// block is a strip of the domain, and only the pairs across its edge read the other core's
// data). Chunks handed out dynamically move most particles between the cores
// from one loop to the next; on a 2-core machine that tripled the time of the light loops
// (the stress update, the mirrored gradients) and cost a third of the speed-up.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <omp.h>

namespace sph {

constexpr std::size_t kMinParallelParticles = 2048;

// Team size of the particle loops (>= 1), of the calling thread: the SRF runs of a factor-of-
// safety batch step side by side in threads of their own, each with its own governor's team.
// (Called only outside parallel regions, by the thread that opens them.)
int team_size();
// Sets it for the calling thread; 0 restores OpenMP's default (omp_get_max_threads()).
void set_team_size(int threads);
// Whether a loop over n particles runs in parallel.
inline bool parallel(std::size_t n) { return n >= kMinParallelParticles; }

// Contiguous blocks of equal work over the particles, one per thread of a team, the shares
// corrected by the threads' measured speed.
class WorkPartition {
public:
  // Weights w_i >= 0 of the particles 0 .. n - 1 (weight(i) returns w_i). Keeps the shares.
  template <typename Weight>
  void assign(std::size_t n, Weight&& weight) {
    prefix_.resize(n + 1);
    prefix_[0] = 0;
    for (std::size_t i = 0; i < n; ++i) prefix_[i + 1] = prefix_[i] + weight(i);
  }
  std::size_t size() const { return prefix_.empty() ? 0 : prefix_.size() - 1; }
  // Block [first, second) of thread t (0 <= t < team) over n particles: the particles whose
  // prefix of weight lies in [S_t W, S_{t+1} W), S_t the sum of the shares of threads before t
  // (t / team until rebalance() has measured a team of this size). Where the partition was
  // assigned for another n (or all weights are zero), the blocks are of equal length.
  // `loop` >= 0: the shares of that loop (new_loop()); kAllLoops: of all loops together.
  static constexpr int kAllLoops = -1;
  std::pair<std::size_t, std::size_t> block(int t, int team, std::size_t n,
                                            int loop = kAllLoops) const;

  // A loop number of its own (for_each_block draws one per loop of the program, once).
  static int new_loop();
  // Measurement (for_each_block): thread t of `team` spent `seconds` on its block of loop
  // `loop`; it counts for that loop and for all loops together. Each thread writes only its
  // own slots; begin_measurement(team, loop) sizes them before the region.
  void begin_measurement(int team, int loop = kAllLoops) const;
  void record(int t, double seconds, std::size_t first, std::size_t last,
              int loop = kAllLoops) const;
  // Moves the shares of each measured team towards equal times, for every loop and for all
  // together: thread t's speed is v_t = (work done) / (time taken) over the calls measured
  // since the last rebalance, the new share v_t / sum v, of which kGain is taken (the rest
  // keeps the old share: one step's times carry the operating system's noise). Then clears
  // the measurements.
  void rebalance();
  // The share of thread t of a team of `team` (t / team where not measured; a loop not yet
  // measured has the shares of all loops).
  double share(int t, int team, int loop = kAllLoops) const;
  static constexpr double kGain = 0.25;

private:
  // The shares of one loop (or of all) and their measurements since the last rebalance.
  struct Shares {
    std::vector<double> share;  // of a team of share.size() threads; empty: not measured
    std::vector<double> seconds, work;
    void begin(std::size_t team);
    void rebalance(std::vector<double>& speed);
  };
  // Those of a loop once it has been measured on a team, before that those of all loops.
  const Shares& shares_of(int loop) const {
    return loop >= 0 && static_cast<std::size_t>(loop) < loops_.size() &&
                   !loops_[static_cast<std::size_t>(loop)].share.empty()
               ? loops_[static_cast<std::size_t>(loop)]
               : all_;
  }
  std::vector<std::uint64_t> prefix_;
  mutable Shares all_;
  mutable std::vector<Shares> loops_;  // by loop number, grown by begin_measurement
  std::vector<double> speed_;          // scratch of rebalance()
};

// Calls body(first, last) once per thread of the team, over its block of [0, n), in parallel
// when parallel(n) (else once, over all of it), and records each thread's time in `part`.
// Each loop (each Body type: a lambda is a type of its own) has its own shares in `part`.
template <typename Body>
void for_each_block(const WorkPartition& part, std::size_t n, Body&& body) {
  static const int loop = WorkPartition::new_loop();
  const int team = parallel(n) ? team_size() : 1;
  part.begin_measurement(team, loop);
#pragma omp parallel num_threads(team) if (team > 1)
  {
    const int t = omp_get_thread_num();
    const auto [first, last] = part.block(t, omp_get_num_threads(), n, loop);
    const double start = omp_get_wtime();
    body(first, last);
    part.record(t, omp_get_wtime() - start, first, last, loop);
  }
}

}  // namespace sph
