#include "parallel.h"

#include <algorithm>

namespace sph {

namespace {
int g_team_size = 0;
}

int team_size() { return g_team_size > 0 ? g_team_size : omp_get_max_threads(); }

void set_team_size(int threads) { g_team_size = threads > 0 ? threads : 0; }

std::pair<std::size_t, std::size_t> WorkPartition::block(int t, int team, std::size_t n) const {
  const auto T = static_cast<std::size_t>(std::max(team, 1));
  const auto k = static_cast<std::size_t>(std::clamp(t, 0, static_cast<int>(T) - 1));
  if (size() != n || prefix_.back() == 0) return {n * k / T, n * (k + 1) / T};
  // The first particle whose block starts at or after the share's start: P_i >= s W / T.
  const std::uint64_t total = prefix_.back();
  auto start_of = [&](std::size_t s) -> std::size_t {
    if (s == 0) return 0;
    if (s >= T) return n;
    const std::uint64_t target = (total * s + T - 1) / T;
    return static_cast<std::size_t>(std::lower_bound(prefix_.begin(), prefix_.end(), target) -
                                    prefix_.begin());
  };
  return {std::min(start_of(k), n), std::min(start_of(k + 1), n)};
}

}  // namespace sph
