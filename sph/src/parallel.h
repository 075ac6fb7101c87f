// When the particle loops run in parallel.
//
// Every particle loop is an OpenMP loop with a static schedule whose iterations write only
// their own particle, so results do not depend on the number of threads. Below a few
// thousand particles the fork/join and barrier cost of a parallel region exceeds the work,
// and with another process on a core the spinning threads slow a small run down many times
// (docs/performance.md): such loops run on one thread.
#pragma once

#include <cstddef>

namespace sph {

constexpr std::size_t kMinParallelParticles = 8192;

}  // namespace sph
