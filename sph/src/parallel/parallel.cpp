#include "parallel.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace sph {

namespace {
thread_local int g_team_size = 0;  // per thread: concurrent SRF runs choose their own teams
}

int team_size() { return g_team_size > 0 ? g_team_size : omp_get_max_threads(); }

void set_team_size(int threads) { g_team_size = threads > 0 ? threads : 0; }

int WorkPartition::new_loop() {
  static std::atomic<int> next{0};
  return next++;
}

double WorkPartition::share(int t, int team, int loop) const {
  const std::vector<double>& share = shares_of(loop).share;
  if (static_cast<int>(share.size()) == team) return share[static_cast<std::size_t>(t)];
  return 1.0 / team;
}

std::pair<std::size_t, std::size_t> WorkPartition::block(int t, int team, std::size_t n,
                                                         int loop) const {
  const auto T = static_cast<std::size_t>(std::max(team, 1));
  const auto k = static_cast<std::size_t>(std::clamp(t, 0, static_cast<int>(T) - 1));
  if (size() != n || prefix_.back() == 0) return {n * k / T, n * (k + 1) / T};
  const std::vector<double>& share = shares_of(loop).share;
  const bool measured = share.size() == T;
  // The first particle whose prefix of weight reaches the start of share s: P_i >= S_s W.
  const std::uint64_t total = prefix_.back();
  auto start_of = [&](std::size_t s) -> std::size_t {
    if (s == 0) return 0;
    if (s >= T) return n;
    double before = 0.0;
    if (measured)
      for (std::size_t q = 0; q < s; ++q) before += share[q];
    const std::uint64_t target =
        measured ? static_cast<std::uint64_t>(std::ceil(before * static_cast<double>(total)))
                 : (total * s + T - 1) / T;
    return static_cast<std::size_t>(std::lower_bound(prefix_.begin(), prefix_.end(), target) -
                                    prefix_.begin());
  };
  return {std::min(start_of(k), n), std::min(start_of(k + 1), n)};
}

void WorkPartition::Shares::begin(std::size_t team) {
  if (seconds.size() != team) {
    seconds.assign(team, 0.0);
    work.assign(team, 0.0);
  }
}

void WorkPartition::begin_measurement(int team, int loop) const {
  const auto T = static_cast<std::size_t>(std::max(team, 1));
  all_.begin(T);
  if (loop < 0) return;
  if (static_cast<std::size_t>(loop) >= loops_.size()) loops_.resize(static_cast<std::size_t>(loop) + 1);
  loops_[static_cast<std::size_t>(loop)].begin(T);
}

void WorkPartition::record(int t, double seconds, std::size_t first, std::size_t last,
                           int loop) const {
  const auto k = static_cast<std::size_t>(t);
  const double work =
      size() >= last && last >= first ? static_cast<double>(prefix_[last] - prefix_[first]) : 0.0;
  auto add = [&](Shares& s) {
    if (k >= s.seconds.size()) return;
    s.seconds[k] += seconds;
    s.work[k] += work;
  };
  add(all_);
  if (loop >= 0 && static_cast<std::size_t>(loop) < loops_.size())
    add(loops_[static_cast<std::size_t>(loop)]);
}

void WorkPartition::Shares::rebalance(std::vector<double>& speed) {
  const std::size_t T = seconds.size();
  bool usable = T > 1;
  double speed_sum = 0.0;
  speed.assign(T, 0.0);
  for (std::size_t t = 0; usable && t < T; ++t) {
    if (!(seconds[t] > 0.0) || !(work[t] > 0.0)) usable = false;
    else speed[t] = work[t] / seconds[t];
    speed_sum += speed[t];
  }
  if (usable && speed_sum > 0.0) {
    if (share.size() != T) share.assign(T, 1.0 / static_cast<double>(T));
    double sum = 0.0;
    for (std::size_t t = 0; t < T; ++t) {
      // At least 1/(4T) of the whole, so that one bad measurement cannot starve a thread.
      const double target = std::max(speed[t] / speed_sum, 0.25 / static_cast<double>(T));
      share[t] = (1.0 - kGain) * share[t] + kGain * target;
      sum += share[t];
    }
    for (double& x : share) x /= sum;
  }
  std::fill(seconds.begin(), seconds.end(), 0.0);
  std::fill(work.begin(), work.end(), 0.0);
}

void WorkPartition::rebalance() {
  all_.rebalance(speed_);
  for (Shares& s : loops_) s.rebalance(speed_);
}

}  // namespace sph
