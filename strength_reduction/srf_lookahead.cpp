// A serial strength-reduction search on several workers (see srf_lookahead.h).
#include "srf_lookahead.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <iterator>
#include <memory>
#include <optional>
#include <vector>

namespace slope::srm {

namespace {

bool same_srf(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

// Thrown by the replay's solve at the first SRF it does not know.
struct NeedRun {
  double srf;
};

// Replays `search` on the runs `known` (verdicts, in any order): the SRF it needs next, or none
// when it ends with them (its result then in *done).
std::optional<double> next_needed(const SerialSearch& search, const std::vector<SrfRun>& known, SearchResult* done) {
  try {
    SearchResult r = search([&](double srf) -> SrfRun {
      for (const SrfRun& k : known)
        if (same_srf(k.srf, srf)) return k;
      throw NeedRun{srf};
    });
    if (done) *done = std::move(r);
    return std::nullopt;
  } catch (const NeedRun& n) {
    return n.srf;
  }
}

struct Task {
  double srf;
  std::shared_ptr<std::atomic<bool>> cancel;
  std::shared_future<SrfRun> result;
  std::chrono::steady_clock::time_point started;
  bool cancelled = false;
  bool ready() const { return result.wait_for(std::chrono::seconds(0)) == std::future_status::ready; }
  // The finished run's result, or none (not finished, or it threw: the error surfaces only if
  // the search asks for the run).
  std::optional<SrfRun> peek() const {
    if (!ready()) return std::nullopt;
    try {
      return result.get();
    } catch (...) {
      return std::nullopt;
    }
  }
};

}  // namespace

SearchResult search_with_lookahead(const SerialSearch& search, const CancellableSolve& solve, int workers,
                                   const std::function<void(const SrfRun&)>& on_used, LookaheadStats* stats) {
  LookaheadStats local;
  LookaheadStats& st = stats ? *stats : local;
  st = LookaheadStats{};
  st.workers = std::max(1, workers);
  if (st.workers == 1) {  // the serial search itself
    const std::atomic<bool> never{false};
    return search([&](double srf) {
      ++st.runs_started;
      SrfRun r = solve(srf, never);
      ++st.runs_used;
      if (on_used) on_used(r);
      return r;
    });
  }

  using clock = std::chrono::steady_clock;
  std::vector<Task> tasks;    // started and not yet used or reaped
  std::vector<SrfRun> known;  // the runs used, in the search's order
  double longest_stable_s = 0.0;  // the longest stable run used so far (SrfRun::wall_time_s)
  auto find = [&](double srf) {
    return std::find_if(tasks.begin(), tasks.end(), [&](const Task& t) { return same_srf(t.srf, srf); });
  };
  auto start = [&](double srf) {
    Task t{srf, std::make_shared<std::atomic<bool>>(false), {}, clock::now()};
    std::shared_ptr<std::atomic<bool>> flag = t.cancel;
    t.result = std::async(std::launch::async, [&solve, srf, flag]() { return solve(srf, *flag); }).share();
    tasks.push_back(std::move(t));
    ++st.runs_started;
  };
  auto cancel = [&](Task& t) {
    if (t.cancelled) return;
    t.cancelled = true;
    if (t.ready()) {
      ++st.runs_discarded;
    } else {
      t.cancel->store(true);
      ++st.runs_cancelled;
    }
  };
  // Drop the cancelled tasks that have ended (block: wait for them to end).
  auto reap = [&](bool block) {
    for (auto it = tasks.begin(); it != tasks.end();) {
      if (it->cancelled && (block || it->ready())) {
        it->result.wait();
        it = tasks.erase(it);
      } else {
        ++it;
      }
    }
  };
  auto cancel_all = [&]() {
    for (Task& t : tasks) cancel(t);
    reap(true);
  };
  // The verdict assumed of a run not yet finished (see the header): failed once any run before
  // it in the chain has failed, or once it has run for more than twice the longest stable run.
  auto assumed_failed = [&](const std::vector<SrfRun>& before, const Task* t) {
    if (std::any_of(before.begin(), before.end(), [](const SrfRun& r) { return r.failed; })) return true;
    return t && longest_stable_s > 0.0 &&
           std::chrono::duration<double>(clock::now() - t->started).count() > 2.0 * longest_stable_s;
  };
  // The chain from `need`: each SRF the search would ask for after the ones before it, with the
  // verdicts of the finished runs and the assumed ones of the others; runs started for it while
  // workers are free, and every run outside it cancelled.
  auto plan = [&](double need) {
    std::vector<double> chain;
    std::vector<SrfRun> hyp = known;
    int busy = 0;  // workers the chain's unfinished runs take
    std::optional<double> x = need;
    while (x && chain.size() < 64) {
      auto t = find(*x);
      if (t == tasks.end() || t->cancelled) {
        if (busy >= st.workers) break;
        if (t != tasks.end()) {  // cancelled but wanted again: let it end, start afresh
          t->result.wait();
          tasks.erase(t);
        }
        start(*x);
        t = std::prev(tasks.end());
      }
      chain.push_back(*x);
      std::optional<SrfRun> r = t->peek();
      if (!r) {
        ++busy;
        SrfRun a;
        a.srf = *x;
        a.failed = assumed_failed(hyp, &*t);
        r = a;
      }
      hyp.push_back(*r);
      x = next_needed(search, hyp, nullptr);
      if (x && std::any_of(chain.begin(), chain.end(), [&](double c) { return same_srf(c, *x); })) break;
    }
    for (Task& t : tasks)
      if (std::none_of(chain.begin(), chain.end(), [&](double c) { return same_srf(c, t.srf); })) cancel(t);
    reap(false);
  };

  try {
    for (;;) {
      SearchResult done;
      const std::optional<double> need = next_needed(search, known, &done);
      if (!need) {
        cancel_all();
        return done;
      }
      plan(*need);
      while (find(*need)->result.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) plan(*need);
      auto it = find(*need);
      std::shared_future<SrfRun> result = it->result;
      tasks.erase(it);
      SrfRun r = result.get();  // an error in the run goes to the caller, the others cancelled
      if (!r.failed) longest_stable_s = std::max(longest_stable_s, r.wall_time_s);
      known.push_back(r);
      ++st.runs_used;
      if (on_used) on_used(r);
    }
  } catch (...) {
    cancel_all();
    throw;
  }
}

}  // namespace slope::srm
