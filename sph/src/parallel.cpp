#include "parallel.h"

#include <algorithm>
#include <cmath>

namespace sph {

namespace {
int g_team_size = 0;
}

int team_size() { return g_team_size > 0 ? g_team_size : omp_get_max_threads(); }

void set_team_size(int threads) { g_team_size = threads > 0 ? threads : 0; }

double WorkPartition::share(int t, int team) const {
  if (static_cast<int>(share_.size()) == team) return share_[static_cast<std::size_t>(t)];
  return 1.0 / team;
}

std::pair<std::size_t, std::size_t> WorkPartition::block(int t, int team, std::size_t n) const {
  const auto T = static_cast<std::size_t>(std::max(team, 1));
  const auto k = static_cast<std::size_t>(std::clamp(t, 0, static_cast<int>(T) - 1));
  if (size() != n || prefix_.back() == 0) return {n * k / T, n * (k + 1) / T};
  const bool measured = share_.size() == T;
  // The first particle whose prefix of weight reaches the start of share s: P_i >= S_s W.
  const std::uint64_t total = prefix_.back();
  auto start_of = [&](std::size_t s) -> std::size_t {
    if (s == 0) return 0;
    if (s >= T) return n;
    double before = 0.0;
    if (measured)
      for (std::size_t q = 0; q < s; ++q) before += share_[q];
    const std::uint64_t target =
        measured ? static_cast<std::uint64_t>(std::ceil(before * static_cast<double>(total)))
                 : (total * s + T - 1) / T;
    return static_cast<std::size_t>(std::lower_bound(prefix_.begin(), prefix_.end(), target) -
                                    prefix_.begin());
  };
  return {std::min(start_of(k), n), std::min(start_of(k + 1), n)};
}

void WorkPartition::begin_measurement(int team) const {
  const auto T = static_cast<std::size_t>(std::max(team, 1));
  if (seconds_.size() != T) {
    seconds_.assign(T, 0.0);
    work_.assign(T, 0.0);
  }
}

void WorkPartition::record(int t, double seconds, std::size_t first, std::size_t last) const {
  const auto k = static_cast<std::size_t>(t);
  if (k >= seconds_.size()) return;
  seconds_[k] += seconds;
  if (size() >= last && last >= first) work_[k] += static_cast<double>(prefix_[last] - prefix_[first]);
}

void WorkPartition::rebalance() {
  const std::size_t T = seconds_.size();
  bool usable = T > 1;
  double speed_sum = 0.0;
  std::vector<double>& speed = speed_;  // scratch kept between calls
  speed.assign(T, 0.0);
  for (std::size_t t = 0; usable && t < T; ++t) {
    if (!(seconds_[t] > 0.0) || !(work_[t] > 0.0)) usable = false;
    else speed[t] = work_[t] / seconds_[t];
    speed_sum += speed[t];
  }
  if (usable && speed_sum > 0.0) {
    if (share_.size() != T) share_.assign(T, 1.0 / static_cast<double>(T));
    double sum = 0.0;
    for (std::size_t t = 0; t < T; ++t) {
      // At least 1/(4T) of the whole, so that one bad measurement cannot starve a thread.
      const double target = std::max(speed[t] / speed_sum, 0.25 / static_cast<double>(T));
      share_[t] = (1.0 - kGain) * share_[t] + kGain * target;
      sum += share_[t];
    }
    for (double& x : share_) x /= sum;
  }
  std::fill(seconds_.begin(), seconds_.end(), 0.0);
  std::fill(work_.begin(), work_.end(), 0.0);
}

}  // namespace sph
