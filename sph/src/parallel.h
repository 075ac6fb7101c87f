// When and how the particle loops run in parallel.
//
// Every particle loop is an OpenMP loop whose iterations write only their own particle (a
// gather), so results do not depend on the number of threads nor on the schedule: the loops
// take chunks of kParallelChunk particles dynamically, so that a thread slowed down by another
// process on its core does not hold the others back at the end of the loop. Below
// kMinParallelParticles the fork/join and barrier cost of a parallel region exceeds the work
// and the loops run on one thread. The team size of the loops is team_size(): OpenMP's
// default unless a solver's ThreadGovernor (thread_governor.h) has set it for its step.
#pragma once

#include <cstddef>

namespace sph {

constexpr std::size_t kMinParallelParticles = 2048;
constexpr int kParallelChunk = 128;

// Team size of the particle loops (>= 1).
int team_size();
// Sets it; 0 restores OpenMP's default (omp_get_max_threads()).
void set_team_size(int threads);
// Whether a loop over n particles runs in parallel.
inline bool parallel(std::size_t n) { return n >= kMinParallelParticles; }

}  // namespace sph
