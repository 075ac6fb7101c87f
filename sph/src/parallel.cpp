#include "parallel.h"

#include <omp.h>

namespace sph {

namespace {
int g_team_size = 0;
}

int team_size() { return g_team_size > 0 ? g_team_size : omp_get_max_threads(); }

void set_team_size(int threads) { g_team_size = threads > 0 ? threads : 0; }

}  // namespace sph

